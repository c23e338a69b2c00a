# Guards of issue 20: nothing wrong passes silently (unfinished packings, duplicate runs, ...).
# Each check fails on the behaviour before the guard.
source "$(dirname "$0")/common.bash"
D=$BIN/deposit T=$BIN/tessellate LS=$BIN/localstats FP=$BIN/fitparams CMP=$BIN/compare

# --- unfinished packings ---------------------------------------------------------------------------
# Stopped by --max-steps with nothing in the bulk slab: a warning that it is not at rest, and an
# error (exit 3) instead of "phi = 0 over 0 particles"; the packing is still written.
expect_fail max_steps_empty_bulk 3 'no bulk: the slab' \
  "$D" --n 10 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --max-steps 2000 --quiet -o tiny.h5
check max_steps_warns_when_quiet grep -q 'tiny.h5 is not at rest (at_rest = false)' "$WORK/.err"
check max_steps_packing_kept test -s tiny.h5
"$D" --n 10 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --max-steps 2000 --progress log -o tiny.h5 2> tiny.err
check summary_no_phi_zero bash -c "grep -q 'no bulk: the slab' tiny.err && ! grep -q 'phi = 0,' tiny.err"
check progress_line_not_garbled bash -c "grep -q '^deposit: done in [0-9]*s; ' tiny.err && ! grep -q 'done in [0-9]*s steps' tiny.err"
# A bed with a bulk, stopped by --max-steps (about a second).
"$D" --n 60 --distribution gaussian --sigma 0.3 --ad 2.4 --footprint 8 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 \
  --gravity 1000 --check-every 500 --max-steps 150000 --threads 1 --bulk-margin 1 -o bed.h5 2> bed.err
check unfinished_deposit_exit0 test -s bed.h5
check unfinished_deposit_warns grep -q 'bed.h5 is not at rest' bed.err
"$T" bed.h5 -o bed_tess.h5 2> tess.err
check tessellate_warns grep -q 'not at rest' tess.err
"$LS" bed.h5 bed_tess.h5 -o bed_local.h5 --margin 1 --profiles bed_profiles.csv 2> local.err
check localstats_warns grep -q 'bed.h5: the packing is not at rest' local.err
check localstats_carries_flag grep -q '^# at_rest=false' bed_profiles.csv
expect_fail fitparams_refuses_unfinished 3 'bed_local.h5: the packing is not at rest.*--allow-unfinished' "$FP" bed_local.h5 -o p.csv
check fitparams_refused_no_output test ! -e p.csv
check fitparams_allow_unfinished "$FP" bed_local.h5 -o p.csv --allow-unfinished
check fitparams_marks_unfinished grep -q '^# unfinished_runs=1 of 1 .*pipeline check' p.csv
expect_fail compare_refuses_unfinished 3 'bed_local.h5: the packing is not at rest' "$CMP" --dem bed_local.h5 --model none.h5 -o a.csv

# --- duplicate runs -----------------------------------------------------------------------------------
cp bed_local.h5 copy_local.h5
expect_fail fitparams_refuses_same_file 3 'bed_local.h5: measured on the same packing .* as bed_local.h5' \
  "$FP" bed_local.h5 bed_local.h5 -o p2.csv --allow-unfinished
expect_fail fitparams_refuses_copy 3 'copy_local.h5: measured on the same packing .* as bed_local.h5' \
  "$FP" bed_local.h5 copy_local.h5 -o p2.csv --allow-unfinished
check fitparams_allow_duplicates "$FP" bed_local.h5 copy_local.h5 -o p2.csv --allow-unfinished --allow-duplicates
expect_fail compare_refuses_copy 3 'copy_local.h5: measured on the same packing' \
  "$CMP" --dem bed_local.h5 copy_local.h5 --model none.h5 -o a.csv --allow-unfinished

# --- fits that cannot be trusted ----------------------------------------------------------------------
# A failing --laws fit (one Ad value) no longer takes params.csv with it.
expect_fail laws_failure_reported 3 'needs at least 3 distinct Ad.*p3.csv written; no l3.csv' \
  "$FP" bed_local.h5 -o p3.csv --laws l3.csv --allow-unfinished
check params_written_without_laws bash -c "test -s p3.csv && test ! -e l3.csv && diff <(grep -v '^#' p3.csv) <(grep -v '^#' p.csv)"

# --- interrupts and checkpoints -----------------------------------------------------------------------
# timeout signals the process and then its group: the request often arrives twice. Each try must
# leave a checkpoint and say so (before, about half the tries lost it without a word).
ok=1
for k in 1 2 3; do
  rm -f int.h5 int.h5.ckpt.h5
  timeout --preserve-status -s INT 1 "$D" --n 300 --footprint 10 --ad 12 --r0 2e-6 --threads 1 -o int.h5 --quiet 2> int.err; rc=$?
  if [ "$rc" -ne 5 ] || [ ! -s int.h5.ckpt.h5 ] || ! grep -q 'checkpoint int.h5.ckpt.h5 (continue with --resume' int.err; then
    ok=0; echo "FAIL interrupt_keeps_checkpoint: try $k: rc=$rc, $(ls int.h5* 2>/dev/null | tr '\n' ' ') $(head -2 int.err | tr '\n' ' ')"; break
  fi
done
[ $ok = 1 ] && echo "PASS interrupt_keeps_checkpoint"
# After a successful --resume the checkpoint is removed, and deposit says so.
BED=(--n 60 --distribution gaussian --sigma 0.3 --ad 2.4 --footprint 8 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2
     --gravity 1000 --check-every 500 --max-steps 150000 --threads 1 --bulk-margin 1)
"$D" "${BED[@]}" -o cut.h5 --stop-after-step 50000 2> /dev/null
check stopped_run_has_checkpoint test -s cut.h5.ckpt.h5
"$D" --resume cut.h5.ckpt.h5 -o cut.h5 2> resume.err
check resume_removes_checkpoint bash -c "test -s cut.h5 && test ! -e cut.h5.ckpt.h5 && grep -q 'removed the checkpoint cut.h5.ckpt.h5' resume.err"
"$D" "${BED[@]}" -o keep.h5 --stop-after-step 50000 2> /dev/null
check keep_checkpoint bash -c "'$D' --resume keep.h5.ckpt.h5 -o keep.h5 --keep-checkpoint -q && test -s keep.h5.ckpt.h5"

# --- units and provenance through text files ------------------------------------------------------
CV=$BIN/convert
"$CV" "$ROOT/data/sample/fcc_lattice.xyzr" -o fcc.h5 2> /dev/null
radius0() { h5dump -d /particles/all/radius -c 1 "$1" | sed -n 's/^ *(0): \([^,]*\).*/\1/p' | head -1; }
for ext in csv xyzr xyz; do
  "$CV" fcc.h5 --length-unit um -o fcc_um.$ext
  "$CV" fcc_um.$ext -o back_$ext.h5 2> back_$ext.err
  check "unit_round_trip_$ext" test "$(radius0 back_$ext.h5)" = "1e-05"
done
check csv_records_unit grep -q '^# length_unit=um$' fcc_um.csv
check csv_records_provenance bash -c "grep -q '^# provenance.00.tool=convert' fcc_um.csv && grep -q '^# provenance.01.command_line=.*-o fcc_um.csv' fcc_um.csv"
check xyzr_records_provenance grep -q '^# provenance.01.tool=convert' fcc_um.xyzr
check text_chain_carried_into_h5 bash -c "h5ls -r back_csv.h5 | grep -q '/parameters/provenance/02_convert'"
expect_fail unit_conflict 3 'records length_unit=um but --length-unit nm' "$CV" fcc_um.csv --length-unit nm -o x.h5
grep -v '^# length_unit' fcc_um.csv > nounit.csv
"$CV" nounit.csv -o nounit.h5 2> nounit.err
check implausible_size_warns grep -q 'nounit.csv: median radius 10 m, read in metres' nounit.err
check plausible_size_silent bash -c "'$CV' '$ROOT/data/sample/fcc_lattice.xyzr' -o quiet.h5 2> q.err && test ! -s q.err"

# --- unknown extensions and sidecars ----------------------------------------------------------------
cp fcc.xmf fcc.xmf.orig
expect_fail unknown_extension_refused 2 'fcc.data: unknown extension.*give --to' "$CV" fcc.h5 -o fcc.data
check unknown_extension_writes_nothing bash -c "test ! -e fcc.data && cmp -s fcc.xmf fcc.xmf.orig"
check unknown_extension_with_to "$CV" fcc.h5 -o fcc.data --to h5
check sidecar_of_other_name bash -c "cmp -s fcc.xmf fcc.xmf.orig && grep -q '>fcc.data:' fcc.data.xmf"
# fcc.hdf5 beside fcc.h5: fcc.xmf is fcc.h5's, so fcc.hdf5 gets fcc.hdf5.xmf.
check sidecar_never_replaced bash -c "'$CV' fcc.h5 -o fcc.hdf5 && cmp -s fcc.xmf fcc.xmf.orig && grep -q '>fcc.hdf5:' fcc.hdf5.xmf"

# --- config files -----------------------------------------------------------------------------------
printf '# a deposit run\nn = 10\nfootprnt = 8\n' > typo.toml
expect_fail config_unknown_key 2 "deposit: --config typo.toml: unknown key 'footprnt' \(did you mean 'footprint'\?\)" "$D" --config typo.toml -o c.h5
printf 'n = 10\nfootprint = 8\nr0 = 2e-6\nfeed-fraction = 0.4\ninsertion-gap = 2\ngravity = 1000\nmax-steps = 10\n' > good.toml
check config_known_keys bash -c "'$D' --config good.toml -o c.h5 -q 2> /dev/null; h5dump -a /parameters/footprint_over_r0 c.h5 2>/dev/null | grep -q '(0): 8' || h5dump -A c.h5 | grep -A3 footprint | grep -q ' 8'"

# --- command-line messages ----------------------------------------------------------------------------
expect_fail option_suggestion 2 'unknown option --top-clp \(did you mean --top-clip\?\)' "$T" fcc.h5 -o t.h5 --top-clp 1e-4
check testing_option_hidden bash -c "! '$D' --help | grep -q stop-after-step"
check testing_option_works bash -c "'$D' --n 10 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --stop-after-step 100 -o s.h5 -q 2> /dev/null; test \$? -eq 5"
printf '# Lx=1e-4 Ly=1e-4 Lz=1e-4\n2e-5 5e-5 5e-5 1e-5\n3.25e-5 5e-5 5e-5 1e-5\n7e-5 7e-5 5e-5 1e-5\n' > overlap.xyzr
"$CV" overlap.xyzr -o overlap.h5
"$T" overlap.h5 -o overlap_tess.h5 --top-clip 1e-4 2> overlap.err
check tessellate_warns_on_overlap grep -q 'overlap by more than 10 % of the smaller radius (worst: spheres 0 and 1, 75 %)' overlap.err
check tessellate_silent_on_contacts bash -c "'$T' fcc.h5 -o fcc_tess.h5 --top-clip 8.485281374238571e-05 2> f.err && ! grep -q overlap f.err"
printf 'x,y,z,r\n1e-5,1e-5,1e-5,1e-6\n2e-5,2e-5,2e-5,zz\n' > bad.csv
expect_fail csv_errors_name_lines 3 "bad.csv: line 3, column 'r': 'zz' is not a number" "$CV" bad.csv --box 1e-4,1e-4,1e-4 -o bad.h5
timeout -s INT 1 "$BIN/granocentric-mc" --preset ad12 --distribution lognormal --sigma 0.4 --cells 1000000000 --threads 1 -q -o mc.h5 2> mc.err
check mc_interrupt_message_not_garbled bash -c "grep -qx 'granocentric-mc: interrupted; no output written' mc.err && test ! -e mc.h5"
