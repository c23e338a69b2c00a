#!/usr/bin/env bash
# Tool tests of deposit: a small run writes a complete packing.h5 (+ .xmf), an interrupted run
# resumes to the same bits, --from continues a packing, and each bad input is one clear line with
# its exit code and no output.
source "$(dirname "$0")/common.bash"
D=$BIN/deposit
SMALL=(--n 20 --footprint 8 --ad 12 --r0 2e-6 --feed-fraction 0.2 --insertion-gap 2 --gravity 1000 --dt 5e-9
       --check-every 500 --max-steps 6000 --threads 1 --bulk-margin 0.5 -q)  # a 3 r_p0 bed: a thin slab, or no bulk (exit 3)

check run_writes_packing "$D" "${SMALL[@]}" -o run.h5
check packing_has_contacts_and_parameters bash -c "h5ls -r run.h5 | grep -q '/connectivity/contacts' && h5ls -r run.h5 | grep -q '/observables/kinetic_energy' && [ \"\$(h5attr run.h5 /parameters/ad)\" = 12 ] && near \"\$(h5attr run.h5 /parameters/u0)\" 0.5 1e-12 && [ \"\$(h5attr run.h5 /parameters/n)\" = 20 ] && h5ls run.h5/particles/all/position | grep -q 'Dataset {20, 3}'"
check xdmf_sidecar_written test -s run.xmf
check provenance_recorded bash -c "h5ls -r run.h5 | grep -q provenance"
check summary_on_stderr bash -c "'$D' ${SMALL[*]/-q/} --progress none -o s.h5 2>&1 >/dev/null | grep -q 'phi = '"

# Interrupt (as a signal would) after 2500 steps, resume, compare with the uninterrupted run.
"$D" "${SMALL[@]}" -o cut.h5 --checkpoint cut.ckpt.h5 --stop-after-step 2500 2> cut.err; rc=$?
if [ "$rc" -eq 5 ] && [ -s cut.ckpt.h5 ] && [ ! -e cut.h5 ]; then echo "PASS interrupted_exits_5_with_checkpoint"; else echo "FAIL interrupted_exits_5_with_checkpoint: rc=$rc $(cat cut.err)"; fi
check resume_runs "$D" --resume cut.ckpt.h5 -o resumed.h5 -q
check resume_bitwise_identical bash -c "h5diff run.h5 resumed.h5 /particles/all/position && h5diff run.h5 resumed.h5 /particles/all/velocity && h5diff run.h5 resumed.h5 /connectivity/normal_force"

check from_continues_packing "$D" --from run.h5 --steps 2000 --r0 2e-6 --ad 12 --gravity 1000 --dt 5e-9 --threads 1 --bulk-margin 0.5 -q -o cont.h5
check from_keeps_particles bash -c "[ \"\$(h5attr cont.h5 /parameters/mode)\" = continue ] && [ \"\$(h5attr cont.h5 /parameters/steps)\" = 2000 ]"

expect_fail n_zero 2 "n must be > 0" "$D" --n 0 -o bad.h5
expect_fail sigma_negative 2 "sigma" "$D" --n 10 --distribution gaussian --sigma -0.1 -o bad.h5
expect_fail sigma_truncation 2 "keeps only" "$D" --n 10 --distribution gaussian --sigma 0.4 --r-min 1.9 -o bad.h5
expect_fail inconsistent_ad 2 "inconsistent --ad" "$D" --n 10 --ad 12 --r0 2e-6 --u0 1 -o bad.h5
expect_fail dt_above_stability 2 "stability bound" "$D" --n 10 --r0 2e-6 --u0 0.5 --dt 1e-6 -o bad.h5
expect_fail unwritable_output 4 "nodir" "$D" --n 10 -o nodir/x.h5
echo "garbage" > corrupt.ckpt.h5
expect_fail corrupt_checkpoint 3 "corrupt.ckpt.h5" "$D" --resume corrupt.ckpt.h5 -o bad.h5
expect_fail packing_is_not_checkpoint 3 "not a deposit checkpoint" "$D" --resume run.h5 -o bad.h5
expect_fail from_needs_steps 2 "needs --steps" "$D" --from run.h5 -o bad.h5
if ls bad.h5* >/dev/null 2>&1; then echo "FAIL no_partial_output: bad.h5 exists"; else echo "PASS no_partial_output"; fi

# Trajectory: frames every 1000 steps plus the final one, H5MD layout, XDMF sidecar, provenance.
check trajectory_written "$D" "${SMALL[@]}" -o tr.h5 --trajectory traj.h5 --trajectory-every 1000
check trajectory_frames_and_sidecar bash -c "h5ls traj.h5/particles/all/position | grep -q 'value *Dataset {6/Inf, 20, 3}' && [ \$(grep -c '<Grid Name=\"frame_' traj.xmf) -eq 6 ] && ! ls traj.h5.tmp.* 2>/dev/null"
check trajectory_times_increase bash -c "h5dump -y -w 0 -o times.txt -d /particles/all/position/time traj.h5 >/dev/null && [ \$(tr ',' '\n' < times.txt | tr -d ' ' | grep -c .) -eq 6 ] && tr ',' '\n' < times.txt | tr -d ' ' | grep . | sort -g -c -u"
check trajectory_provenance bash -c "[ \"\$(h5attr traj.h5 /parameters/provenance/00_deposit/param.trajectory_every)\" = 1000 ] && [ \"\$(h5attr traj.h5 /parameters/trajectory_frames)\" = 6 ]"
check trajectory_interval_in_seconds "$D" "${SMALL[@]}" -o ti.h5 --trajectory ti.traj.h5 --trajectory-interval 1e-5
check trajectory_interval_is_2000_steps bash -c "[ \"\$(h5attr ti.traj.h5 /parameters/trajectory_every)\" = 2000 ]"
# Interrupted: the trajectory's temporary is kept for --resume, which ends with the same frames.
"$D" "${SMALL[@]}" -o tcut.h5 --trajectory tcut.traj.h5 --trajectory-every 1000 --stop-after-step 2500 2> tcut.err; rc=$?
if [ "$rc" -eq 5 ] && ls tcut.traj.h5.tmp.* >/dev/null 2>&1 && [ ! -e tcut.traj.h5 ] && grep -q "trajectory kept in" tcut.err; then
  echo "PASS trajectory_kept_when_interrupted"; else echo "FAIL trajectory_kept_when_interrupted: rc=$rc $(cat tcut.err)"; fi
check trajectory_resumes "$D" --resume tcut.h5.ckpt.h5 -o tcut.h5 -q
check trajectory_resumed_identical bash -c "! ls tcut.traj.h5.tmp.* 2>/dev/null && for d in position/value velocity/value radius/value id/value position/step position/time; do h5diff traj.h5 tcut.traj.h5 /particles/all/\$d || exit 1; done"
expect_fail trajectory_to_stdout 2 "not stdout" "$D" --n 10 -o bad.h5 --trajectory -
expect_fail trajectory_is_output 2 "same file" "$D" --n 10 -o bad.h5 --trajectory bad.h5
expect_fail trajectory_shares_sidecar 2 "XDMF sidecar" "$D" --n 10 -o bad.h5 --trajectory bad.hdf5
expect_fail trajectory_every_without_file 2 "need --trajectory" "$D" --n 10 -o bad.h5 --trajectory-every 10
expect_fail trajectory_every_zero 2 "must be > 0" "$D" --n 10 -o bad.h5 --trajectory bad.traj.h5 --trajectory-every 0
if ls bad.* >/dev/null 2>&1; then echo "FAIL no_partial_trajectory: $(ls bad.*)"; else echo "PASS no_partial_trajectory"; fi
check from_steps_zero_measures "$D" --from run.h5 --steps 0 --r0 2e-6 --ad 12 --threads 1 --bulk-margin 0.5 -q -o measured.h5
check from_steps_zero_keeps_positions h5diff run.h5 measured.h5 /particles/all/position
check contact_precision_single_writes_float32 bash -c "'$D' --from run.h5 --steps 0 --r0 2e-6 --ad 12 --threads 1 --bulk-margin 0.5 -q --contact-precision single -o single.h5 &&
  h5ls -v single.h5/connectivity/normal_force | grep -q 'native float' && h5diff measured.h5 single.h5 /particles/all/position && h5diff -p 6e-8 measured.h5 single.h5 /connectivity/normal_force"

# --help lists every option once (the common options were once listed twice).
check help_lists_each_option_once bash -c "[ -z \"\$('$D' --help | grep -oE '^ +-[-a-zA-Z]+(,--[-a-zA-Z]+)?' | sort | uniq -d)\" ]"
