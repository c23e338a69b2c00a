# granocentric-mc end to end: outputs and their columns, thread independence, --params rows,
# hist: gap files, presets, pipes, and rejection of bad parameters.
source "$(dirname "$0")/common.bash"
MC=$BIN/granocentric-mc
data() { grep -v "^#" "$@"; }   # CSV without the provenance lines
export -f data

check "ad12 summary has the documented columns" bash -c "$MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 20000 --summary s.csv -q &&
  data s.csv | head -1 | grep -q '^n_cells,nb_mean,nb_sem,z_mean,z_sem,phi_local_mean,phi_local_sem,phi_global,omega_tot_mean_over_pi,flagged_fraction'"
check "profiles have localstats' columns" bash -c "$MC --preset non-adhesive --distribution gaussian --sigma 0.2 --cells 20000 --profiles p.csv -q &&
  data p.csv | head -1 | grep -q '^r_over_r0,count,phi_mean,phi_sem,z_mean,z_sem,nb_mean,nb_sem,omega_tot_mean,omega_tot_sem'"
check "identical output for 1 and 2 threads" bash -c "
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 30000 --seed 7 --threads 1 --profiles t1.csv --summary u1.csv -q &&
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 30000 --seed 7 --threads 2 --profiles t2.csv --summary u2.csv -q &&
  diff <(data t1.csv) <(data t2.csv) && diff <(data u1.csv) <(data u2.csv)"
check "another seed gives other numbers" bash -c "
  $MC --preset ad12 --cells 30000 --seed 8 --summary u3.csv -q && $MC --preset ad12 --cells 30000 --seed 9 --summary u4.csv -q &&
  ! diff -q <(data u3.csv) <(data u4.csv)"
check "mc.h5 holds parameters, provenance, PDFs and profiles" bash -c "
  $MC --preset ad12 --distribution gaussian --sigma 0.3 --cells 20000 -o mc.h5 -q &&
  for d in /pdf/n_b/probability /pdf/z/count /pdf/phi_local/density /pdf/omega_tot/edges /pdf/v_c/count /profiles/phi_mean; do
    h5ls mc.h5\$d > /dev/null || exit 1; done &&
  h5dump -a /parameters/p_c mc.h5 | grep -q 0.3 && h5dump -a /summary/phi_global mc.h5 > /dev/null &&
  h5dump -g /parameters/provenance mc.h5 | grep -q granocentric-mc && ! h5ls mc.h5/cells > /dev/null 2>&1"
check "per-cell samples on request" bash -c "
  $MC --preset ad12 --cells 5000 --per-cell -o cells.h5 -q && h5ls cells.h5/cells/phi_local | grep -q '{5000}'"
check "an option given twice takes its last value (VARIANT_OPTS after MC_OPTS)" bash -c "
  $MC --preset ad12 --cells 5000 --redistribute equal --redistribute occlusion -o twice.h5 -q &&
  h5dump -a /parameters/redistribute twice.h5 | grep -q '\"occlusion\"'"
check "mc.h5 to stdout is a valid HDF5 file" bash -c "$MC --preset ad12 --cells 5000 -o - -q > pipe.h5 && h5ls pipe.h5/pdf > /dev/null"
check "profiles to stdout" bash -c "$MC --preset ad12 --cells 5000 --profiles - -q | grep -q '^r_over_r0,'"
check "omega-star in steradians equals units of pi" bash -c "
  $MC --omega-star 2.2 --pc 0.3 --gap rayleigh:1.28 --cells 20000 --summary a.csv -q &&
  $MC --omega-star 6.911503837897545sr --pc 0.3 --gap rayleigh:1.28 --cells 20000 --summary b.csv -q &&
  diff <(data a.csv) <(data b.csv)"
check "ad12 preset equals its explicit parameters" bash -c "
  $MC --preset ad12 --cells 20000 --summary a.csv -q &&
  $MC --omega-star 2.2 --pc 0.3 --zmin 2 --gap rayleigh:1.28 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv)"

cat > params.csv <<'X'
# provenance.00.tool=fitparams
ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,p_c,ds_model,ds_scale
12,0.4,lognormal,3,15000,6.911503837897545,0.01,0.3,rayleigh,1.28
non-adhesive,0.2,gaussian,3,15000,10.053096491487338,0.01,0.41,uniform,1
0.48,0.4,lognormal,3,15000,9.0,0.01,abc,uniform,1
X
check "--params row by key equals explicit options" bash -c "
  $MC --params params.csv --row ad=12,sigma=0.4,distribution=lognormal --cells 20000 --summary a.csv -q &&
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv)"
check "--params row by number; non-adhesive row gets z_min 0" bash -c "
  $MC --params params.csv --row 1 --cells 20000 --summary a.csv -q &&
  $MC --preset non-adhesive --distribution gaussian --sigma 0.2 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv) &&
  grep -q 'param.z_min=0' a.csv && grep -q 'input.*params.csv' a.csv"
# --paper-values: the row's case at the paper's own values of its Ad (the presets), whatever the row's fitted ones.
sed -e 's/^12,0.4,lognormal,3,15000,6.911503837897545,0.01,0.3,rayleigh,1.28/12,0.4,lognormal,3,15000,6.5,0.01,0.06,rayleigh,1.1/' \
    -e 's/^non-adhesive,0.2,gaussian,3,15000,10.053096491487338,0.01,0.41,uniform,1/non-adhesive,0.2,gaussian,3,15000,10.1,0.01,0.35,rayleigh,0.36/' \
    params.csv > fitted.csv
printf 'ad,sigma,distribution,omega_tot_mean,p_c,ds_model,ds_scale\n2.4,0.4,gaussian,8.0,0.11,rayleigh,0.85\n' > ad24.csv
check "--paper-values at Ad = 12 and non-adhesive equal the presets, whatever the rows' fitted values" bash -c "
  [ \$(diff params.csv fitted.csv | grep -c '^>') = 2 ] &&
  $MC --params fitted.csv --row 0 --paper-values --cells 20000 --summary a.csv -q &&
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv) &&
  grep -q 'ingredients=the paper.s values (preset ad12)$' a.csv && grep -q 'param.case_ad=12$' a.csv &&
  $MC --params fitted.csv --row 1 --paper-values --cells 20000 --summary a.csv -q &&
  $MC --preset non-adhesive --distribution gaussian --sigma 0.2 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv)"
expect_fail "--paper-values at an Ad the paper gives no values for" 3 "ad24.csv.*column ad.*not at '2.4'" $MC --params ad24.csv --row 0 --paper-values --cells 10
expect_fail "--paper-values without a row" 2 "paper-values" $MC --paper-values --cells 10
check "explicit options override the row" bash -c "
  $MC --params params.csv --row 0 --pc 0.5 --cells 5000 --summary a.csv -q && grep -q 'param.p_c=0.5' a.csv"

# A z_min column (fitparams writes one) sets z_min; --zmin still wins; a bad value is rejected.
cat > params_zmin.csv <<'X'
# provenance.00.tool=fitparams
ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,z_min,p_c,ds_model,ds_scale
12,0.4,lognormal,3,15000,6.911503837897545,0.01,0,0.3,rayleigh,1.28
0.015,0.2,gaussian,3,15000,10.053096491487338,0.01,2,0.41,uniform,1
12,0.3,lognormal,3,15000,6.911503837897545,0.01,1.5,0.3,rayleigh,1.28
X
check "--params takes z_min from the row's z_min column" bash -c "
  $MC --params params_zmin.csv --row ad=12,sigma=0.4 --cells 20000 --summary a.csv -q &&
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --zmin 0 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv) &&
  grep -q 'param.z_min=0' a.csv && grep -q 'param.z_min_source=column z_min' a.csv &&
  $MC --params params_zmin.csv --row 1 --cells 20000 --summary c.csv -q && grep -q 'param.z_min=2' c.csv"
check "explicit --zmin overrides the z_min column" bash -c "
  $MC --params params_zmin.csv --row ad=12,sigma=0.4 --zmin 2 --cells 20000 --summary a.csv -q &&
  $MC --preset ad12 --distribution lognormal --sigma 0.4 --cells 20000 --summary b.csv -q && diff <(data a.csv) <(data b.csv)"
expect_fail "non-integer z_min column rejected" 3 "params_zmin.csv.*z_min" $MC --params params_zmin.csv --row ad=12,sigma=0.3 --cells 10

# An empirical gap histogram equal to uniform on [0, 1] must reproduce uniform:1 statistically.
{ echo "ds_over_r0,pdf"; for i in $(seq 0 19); do echo "$(echo "0.025 + $i*0.05" | bc -l),1"; done; } > ds_pdf.csv
check "hist: gap law reproduces the equivalent uniform law" bash -c "
  $MC --preset non-adhesive --gap hist:ds_pdf.csv --cells 100000 --seed 3 --summary h.csv -q &&
  $MC --preset non-adhesive --cells 100000 --seed 4 --summary u.csv -q &&
  paste -d, <(data h.csv | tail -1) <(data u.csv | tail -1) | awk -F, '{
    n = NF / 2; ok = 1
    for (c = 2; c <= 6; c += 2) { d = \$c - \$(c+n); s = sqrt(\$(c+1)^2 + \$(c+1+n)^2); if (d > 4*s || -d > 4*s) ok = 0 }
    exit !ok }'"

# localstats --distributions writes the measured d_s PDF that --gap hist: takes as it is: a
# simple cubic lattice with gaps (spacing 2.4, radii 0.8-1 in units of 10 um) through the chain.
if [ -x "$BIN/convert" ] && [ -x "$BIN/tessellate" ] && [ -x "$BIN/localstats" ]; then
  awk 'BEGIN { srand(7); a = 2.4e-5; n = 6; printf "# Lx=%.17g Ly=%.17g Lz=%.17g\n", n*a, n*a, n*a
    for (i = 0; i < n; i++) for (j = 0; j < n; j++) for (k = 0; k < n; k++)
      printf "%.17g %.17g %.17g %.17g\n", (i+0.5)*a, (j+0.5)*a, (k+0.5)*a, 8e-6 + 2e-6*rand() }' > gaps.xyzr
  check "localstats' pdf_ds_over_r0.csv drives --gap hist:" bash -c "
    $BIN/convert gaps.xyzr -o gaps.h5 && $BIN/tessellate gaps.h5 -o - | $BIN/localstats gaps.h5 - -o gaps_local.h5 --margin 0 --distributions pdfs &&
    test \$(data pdfs/pdf_ds_over_r0.csv | wc -l) -gt 10 &&
    $MC --preset ad12 --gap hist:pdfs/pdf_ds_over_r0.csv --cells 20000 --summary h.csv -q &&
    data h.csv | tail -1 | awk -F, '{ exit !(\$1 == 20000 && \$6 > 0 && \$6 < 1) }' &&
    grep -q 'provenance.*tool=localstats' h.csv && grep -q 'input.*pdf_ds_over_r0.csv' h.csv"
  check "a localstats PDF of another quantity is refused" bash -c "
    $MC --preset ad12 --gap hist:pdfs/pdf_phi_local.csv --cells 10 -q 2> err.txt; test \$? -eq 3 && grep -q 'not of the gap ds_over_r0' err.txt"
else
  skip "localstats' pdf_ds_over_r0.csv drives --gap hist:" "convert, tessellate or localstats is not built"
fi

expect_fail "p_c above 1 rejected" 2 "pc.*\[0, 1\]" $MC --pc 1.5 --cells 10
expect_fail "Omega* above 4 pi rejected" 2 "omega-star" $MC --omega-star 4.5 --cells 10
expect_fail "Omega* of zero rejected" 2 "omega-star" $MC --omega-star 0 --cells 10
expect_fail "negative sigma rejected" 2 "sigma" $MC --distribution gaussian --sigma -0.1 --cells 10
expect_fail "negative gap scale rejected" 2 "rayleigh" $MC --gap rayleigh:-1 --cells 10
expect_fail "unknown gap law rejected" 2 "unknown gap law" $MC --gap gamma:1 --cells 10
expect_fail "unknown preset rejected" 2 "unknown preset" $MC --preset ad13 --cells 10
expect_fail "bad cell count rejected" 2 "cells" $MC --cells 0
expect_fail "malformed CSV row rejected" 3 "params.csv.*p_c" $MC --params params.csv --row ad=0.48 --cells 10
expect_fail "row matching nothing rejected" 3 "params.csv.*0 rows match" $MC --params params.csv --row ad=3 --cells 10
expect_fail "row naming a missing column rejected" 3 "params.csv.*foo" $MC --params params.csv --row foo=1 --cells 10
expect_fail "missing params file is an I/O error" 4 "nope.csv" $MC --params nope.csv --row 0 --cells 10
printf 'ds_over_r0,pdf\n0.1,1\n0.2,-1\n' > bad_hist.csv
expect_fail "negative histogram weight rejected" 3 "bad_hist.csv" $MC --gap hist:bad_hist.csv --cells 10
expect_fail "negative --neighbour-bias rejected" 2 "neighbour-bias" $MC --distribution gaussian --sigma 0.3 --neighbour-bias -0.5 --cells 10
# --neighbour-bias K: recorded in mc.h5, fewer (larger) neighbours than K = 0, and 0 is the default bit for bit
check neighbour_bias_recorded_and_lowers_nb bash -c "
  $MC --preset ad12 --distribution gaussian --sigma 0.3 --cells 20000 --neighbour-bias 0.8 -o nb.h5 --summary b1.csv -q &&
  h5dump -a /parameters/neighbour_bias nb.h5 | grep -q 0.8 &&
  $MC --preset ad12 --distribution gaussian --sigma 0.3 --cells 20000 --neighbour-bias 0 --summary b0.csv -q &&
  $MC --preset ad12 --distribution gaussian --sigma 0.3 --cells 20000 --summary bd.csv -q &&
  diff <(data b0.csv) <(data bd.csv) >/dev/null &&
  awk -F, 'NR == FNR { if (FNR == 2) a = \$2; next } FNR == 2 { exit !(\$2 < a - 0.3) }' <(data b0.csv) <(data b1.csv)"
expect_fail "unwritable output rejected before running" 4 "no_such_dir" $MC --cells 10 -o no_such_dir/mc.h5
# One spelling per option across tools: --z-min (as fitparams); the old --zmin stays, hidden.
check z_min_spellings_agree bash -c "
  $MC --preset ad12 --z-min 1 --cells 5000 --summary a.csv -q && $MC --preset ad12 --zmin 1 --cells 5000 --summary b.csv -q &&
  diff <(grep -v '^#' a.csv) <(grep -v '^#' b.csv) && ! diff <(grep -v '^#' a.csv) <($MC --preset ad12 --cells 5000 --summary - -q | grep -v '^#') >/dev/null"
check old_zmin_hidden_from_help bash -c "$MC --help | grep -q -- '--z-min' && ! $MC --help | grep -q -- '--zmin'"
