# Tool tests of fitparams on localstats outputs of synthetic runs with known gap laws and contact
# probabilities: recovery, grouping, order independence, laws, and the documented input errors.
source "$(dirname "$0")/common.bash"
LS=$BIN/localstats FP=$BIN/fitparams
FIX=$WORK/fix
if ! SIZETOPO_FIXTURE_DIR=$FIX "$BIN/../tests/test_stats" --gtest_filter='ToolFixture.*' > "$WORK/fixture.log" 2>&1; then
  echo "FAIL fixtures: test_stats could not write them: $(tail -2 "$WORK/fixture.log" | tr '\n' ' ')"; exit 0
fi
ok=1
for p in "$FIX"/run_*_packing.h5; do
  stem=$(basename "$p" _packing.h5)
  "$LS" "$p" "$FIX/${stem}_tess.h5" -o "$stem.h5" > /dev/null 2> "$stem.err" || { ok=0; echo "FAIL localstats_$stem: $(head -1 "$stem.err")"; }
done
[ $ok = 1 ] || exit 0
runs=(run_*.h5)

check fit_all "$FP" "${runs[@]}" -o params.csv --laws laws.csv --runs per_run.csv
# Row of a group as COLUMN=VALUE lines.
row() { awk -F, -v ad="$1" '/^#/ {next} !h {for (i = 1; i <= NF; i++) n[i] = $i; h = 1; next} $1 == ad { for (i = 1; i <= NF; i++) print n[i] "=" $i }' params.csv; }
val() { row "$1" | sed -n "s/^$2=//p"; }
check five_groups test "$(grep -vc '^#' params.csv)" -eq 6
check required_columns bash -c "grep -v '^#' params.csv | head -1 | grep -q '^ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,p_c,ds_model,ds_scale'"
check ad12_rayleigh test "$(val 12 ds_model)" = rayleigh
check ad12_scale_in_interval awk -v lo="$(val 12 ds_rayleigh_lo)" -v hi="$(val 12 ds_rayleigh_hi)" 'BEGIN { exit !(lo < 1.28 && 1.28 < hi) }'
check ad0.48_uniform test "$(val 0.48 ds_model)" = uniform
check ad0.48_bound_in_interval awk -v lo="$(val 0.48 ds_uniform_lo)" -v hi="$(val 0.48 ds_uniform_hi)" 'BEGIN { exit !(lo <= 1 && 1 <= hi) }'
# Per pair contact probability 0.5: pooled Z/n_b = 0.5 within 0.03 (about 4 sd for ~2600 distinct pairs),
# and the model's reading (<Z> - 2)/(<n_b> - 2) = (3 - 2)/(6 - 2) = 0.25 within 0.05.
check ad12_p_c_pooled awk -v p="$(val 12 p_c_pooled)" 'BEGIN { d = p - 0.5; exit !(d < 0.03 && d > -0.03) }'
check ad12_p_c_model awk -v p="$(val 12 p_c)" 'BEGIN { d = p - 0.25; exit !(d < 0.05 && d > -0.05) }'
check ad12_z_min_2 test "$(val 12 z_min)" = 2
check ad0_z_min_0 awk -v a="$(val 0 p_c_pooled)" -v b="$(val 0 p_c)" 'BEGIN { exit !(a == b) }'
check sem_across_runs test "$(val 12 sem_kind)" = runs
check per_run_rows test "$(grep -vc '^#' per_run.csv)" -eq 11
check laws_rows bash -c "grep -v '^#' laws.csv | grep -c '^omega_tot,all,exp_' | grep -qx 2 && grep -v '^#' laws.csv | grep -c '^p_c,all,exp_' | grep -qx 2"

# Same numbers whatever the input order (headers hold the command line, so compare data rows).
reversed=($(printf '%s\n' "${runs[@]}" | sort -r))
check order_independent bash -c "'$FP' ${reversed[*]} -o params_rev.csv --laws laws_rev.csv && diff <(grep -v '^#' params.csv) <(grep -v '^#' params_rev.csv) && diff <(grep -v '^#' laws.csv) <(grep -v '^#' laws_rev.csv)"

check nonadhesive_omit "$FP" "${runs[@]}" -o p2.csv --laws l2.csv --nonadhesive-ad omit
expect_fail one_run_spread 3 'has 1 run' "$FP" run_ad12_seed1.h5 -o x.csv --sem runs
expect_fail too_few_ad_for_laws 3 'at least 3 distinct Ad' "$FP" run_ad12_seed1.h5 run_ad2.4_seed1.h5 -o x.csv --laws y.csv
# The per-group table does not depend on the laws (issue 20): written, and no laws file.
check params_kept_laws_absent bash -c "test -s x.csv && test ! -e y.csv"
expect_fail not_local_h5 3 'omega_tot|included|ad' "$FP" "$FIX/sc_tess.h5" -o x.csv
expect_fail missing_input 4 'nope' "$FP" nope.h5 -o x.csv
expect_fail bad_sem 2 'sem' "$FP" run_ad12_seed1.h5 -o x.csv --sem bootstrap

# granocentric-mc reads the rows by key.
if [ -x "$BIN/granocentric-mc" ]; then
  check mc_reads_row bash -c "'$BIN/granocentric-mc' --help | grep -q -- '--params'"
else
  skip mc_reads_row "granocentric-mc is not built"
fi
