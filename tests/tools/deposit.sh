#!/usr/bin/env bash
# Tool tests of deposit: a small run writes a complete packing.h5 (+ .xmf), an interrupted run
# resumes to the same bits, --from continues a packing, and each bad input is one clear line with
# its exit code and no output.
source "$(dirname "$0")/common.bash"
D=$BIN/deposit
SMALL=(--n 20 --footprint 8 --ad 12 --r0 2e-6 --feed-fraction 0.2 --insertion-gap 2 --gravity 1000 --dt 5e-9
       --check-every 500 --max-steps 6000 --threads 1 -q)

check run_writes_packing "$D" "${SMALL[@]}" -o run.h5
check packing_has_contacts_and_parameters bash -c "h5ls -r run.h5 | grep -q '/connectivity/contacts' && h5ls -r run.h5 | grep -q '/observables/kinetic_energy' && h5dump -a /parameters/ad run.h5 | grep -q '12' && h5dump -a /parameters/u0 run.h5 | grep -q 'DATA'"
check xdmf_sidecar_written test -s run.xmf
check provenance_recorded bash -c "h5ls -r run.h5 | grep -q provenance"
check summary_on_stderr bash -c "'$D' ${SMALL[*]/-q/} --progress none -o s.h5 2>&1 >/dev/null | grep -q 'phi = '"

# Interrupt (as a signal would) after 2500 steps, resume, compare with the uninterrupted run.
"$D" "${SMALL[@]}" -o cut.h5 --checkpoint cut.ckpt.h5 --stop-after-step 2500 2> cut.err; rc=$?
if [ "$rc" -eq 5 ] && [ -s cut.ckpt.h5 ] && [ ! -e cut.h5 ]; then echo "PASS interrupted_exits_5_with_checkpoint"; else echo "FAIL interrupted_exits_5_with_checkpoint: rc=$rc $(cat cut.err)"; fi
check resume_runs "$D" --resume cut.ckpt.h5 -o resumed.h5 -q
check resume_bitwise_identical bash -c "h5diff run.h5 resumed.h5 /particles/all/position && h5diff run.h5 resumed.h5 /particles/all/velocity && h5diff run.h5 resumed.h5 /connectivity/normal_force"

check from_continues_packing "$D" --from run.h5 --steps 2000 --r0 2e-6 --ad 12 --gravity 1000 --dt 5e-9 --threads 1 -q -o cont.h5
check from_keeps_particles bash -c "h5dump -a /parameters/mode cont.h5 | grep -q continue && h5dump -a /parameters/steps cont.h5 | grep -q 2000"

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
