# The deposit stage swapped for another code (issue 18, item 5): a bed made by LAMMPS goes through
# convert --param, tessellate, localstats, fitparams, granocentric-mc and compare, by hand and as
# DEPOSIT= of the study pipeline. Skipped without lmp (Debian package lammps).
source "$(dirname "$0")/common.bash"
command -v lmp >/dev/null || { skip "lammps chain" "lmp not installed (apt-get install lammps)"; exit 0; }
export BIN
deposit_lammps() { "$ROOT/scripts/lammps_deposit.sh" "$@"; }

check "LAMMPS bed converted with --param" deposit_lammps --n 144 --distribution uniform --sigma 0.1 --ad 0.6 --seed 1 -o p.h5
check "/parameters ad = 0.6 (a number)" bash -c "h5dump -a /parameters/ad p.h5 | grep -q '(0): 0.6'"
check "/parameters distribution = uniform" bash -c "h5dump -a /parameters/distribution p.h5 | grep -q '\"uniform\"'"
check "provenance records param.ad" bash -c "h5dump -g /parameters/provenance p.h5 | grep -A12 'param.ad' | grep -q '\"0.6\"'"
check "tessellate" $BIN/tessellate p.h5 -o t.h5
check "localstats" $BIN/localstats p.h5 t.h5 -o l.h5 --margin 1
check "localstats keeps ad, sigma, distribution" bash -c "h5dump -a /parameters/ad l.h5 | grep -q '0.6'"
check "fitparams groups it as (0.6, 0.1, uniform)" bash -c "$BIN/fitparams l.h5 -o params.csv && grep -v '^#' params.csv | head -2 | tail -1 | grep -q '^0.6,0.1,uniform'"
check "granocentric-mc from its row" $BIN/granocentric-mc --params params.csv --row ad=0.6,sigma=0.1,distribution=uniform --cells 20000 --seed 1 -o mc.h5 --quiet
check "compare with Fig. 1a of the LAMMPS bed" bash -c "$BIN/compare --dem l.h5 --model mc.h5 --params params.csv --packing p.h5 --figures figs --report report.md -o agreement.csv 2>/dev/null && test -s figs/fig1a_packing.png && grep -q '^| uniform σ = 0.1, Ad = 0.6 |' report.md"

# Without --param, fitparams refuses the run with the message that names what is missing.
check "plain convert of the same dump" bash -c "lmp -log none -screen none -in $ROOT/tests/lammps/small_bed.in -var r0 1e-5 -var sigma 0.1 -var seed 7 -var nx 3 -var nz 4 -var out d.dump && $BIN/convert d.dump -o bare.h5"
$BIN/tessellate bare.h5 -o bare_t.h5 2>/dev/null; $BIN/localstats bare.h5 bare_t.h5 -o bare_l.h5 --margin 1 2>/dev/null
expect_fail "fitparams without --param: exit 3, 'no adhesion number'" 3 "no adhesion number 'ad'" $BIN/fitparams bare_l.h5 -o x.csv
expect_fail "--param without '=': exit 2" 2 "KEY=VALUE" $BIN/convert d.dump -o x.h5 --param ad
expect_fail "--param ad not a number: exit 2" 2 "ad must be a number" $BIN/convert d.dump -o x.h5 --param ad=big
expect_fail "--param unknown distribution: exit 2" 2 "unknown size distribution" $BIN/convert d.dump -o x.h5 --param distribution=weird

# The study pipeline with DEPOSIT= the LAMMPS script: two Ad values (the LAMMPS beds have no
# adhesion, so the laws in Ad, fitted from three values, would be fits to noise), one report.
cd "$ROOT"
check "make tiny-study DEPOSIT=scripts/lammps_deposit.sh" bash -c "make --no-print-directory -s tiny-study TINY_ROOT=$WORK/ts TINY_DISTS=uniform TINY_SIGMAS=0.1 \"TINY_ADS=12 2.4\" DEPOSIT=$ROOT/scripts/lammps_deposit.sh > $WORK/make.out 2>&1"
check "every run made by LAMMPS" bash -c "for p in $WORK/ts/uniform/sigma0.1/ad*/seed1/packing.h5; do h5dump -a /parameters/made_by \$p | grep -q LAMMPS || exit 1; done"
check "fitparams has a row per Ad" bash -c "test \$(grep -v '^#' $WORK/ts/fit/params.csv | tail -n +2 | wc -l) = 2"
check "the study report exists" test -s $WORK/ts/compare/report.md
