# The study pipeline end to end on a tiny configuration (N = 60, three Ad values), and incremental
# re-analysis: changing one stage's options re-runs exactly the stages downstream of it.
source "$(dirname "$0")/common.bash"
cd "$ROOT"
root=$WORK/tiny
log=$WORK/stages.log
# RUN is the launcher prefix; here a wrapper that logs which stage ran, then runs it.
cat > $WORK/count.sh <<'X'
#!/usr/bin/env bash
echo "$(basename "$1")" >> "$STAGE_LOG"
exec "$@"
X
chmod +x $WORK/count.sh
m() { STAGE_LOG=$log make --no-print-directory -s tiny-study TINY_ROOT=$root RUN=$WORK/count.sh "$@" > $WORK/make.out 2>&1; }
count() { grep -c "^$1\$" $log 2>/dev/null || true; }

check "tiny study runs end to end" m
# csvcol FILE NAME: the values of column NAME, one a line (provenance lines skipped).
csvcol() { grep -v '^#' "$1" | awk -F, -v name="$2" 'NR==1{for(i=1;i<=NF;i++) if($i==name) c=i; if(!c) exit 1; next} {print $c}'; }
export -f csvcol
ads="0.48 2.4 12"
# Each run's files say what the run is: its Ad, σ and distribution, N = 60 spheres and cells,
# and a size profile whose counts add up to the bulk particles fitparams counted.
for ad in $ads; do
  run=$root/gaussian/sigma0.3/ad$ad/seed1
  check "run ad$ad: packing, tessellation and statistics of that run" bash -c "
    [ \"\$(h5attr $run/packing.h5 /parameters/ad)\" = $ad ] && [ \"\$(h5attr $run/packing.h5 /parameters/sigma)\" = 0.3 ] &&
    [ \"\$(h5attr $run/packing.h5 /parameters/distribution)\" = gaussian ] &&
    h5ls $run/packing.h5/particles/all/position | grep -q 'Dataset {60, 3}' &&
    h5ls $run/tess.h5/cells/phi_local | grep -q 'Dataset {60}' &&
    [ \"\$(h5attr $run/local.h5 /parameters/ad)\" = $ad ] && h5ls $run/local.h5/particles/omega_tot | grep -q 'Dataset {60}' &&
    bulk=\$(paste -d, <(csvcol $root/fit/params.csv ad) <(csvcol $root/fit/params.csv n_particles) | awk -F, -v ad=$ad '\$1==ad{print \$2}') &&
    [ \"\$bulk\" -gt 0 ] && [ \"\$(csvcol $run/profiles.csv count | awk '{s+=\$1} END{print s}')\" = \"\$bulk\" ]"
done
# params.csv: one row per Ad in order, one run each, a probability, a known gap law, 0 < <Ω_tot> ≤ 4π.
check "params.csv holds the three cases' fitted parameters" bash -c "
  [ \"\$(csvcol $root/fit/params.csv ad | tr '\n' ' ')\" = '$ads ' ] && [ \"\$(csvcol $root/fit/params.csv n_runs | sort -u)\" = 1 ] &&
  csvcol $root/fit/params.csv p_c | awk '!(\$1 > 0 && \$1 < 1){exit 1}' &&
  ! csvcol $root/fit/params.csv ds_model | grep -qvE '^(rayleigh|uniform)\$' &&
  csvcol $root/fit/params.csv omega_tot_mean | awk '!(\$1 > 0 && \$1 <= 4*3.14159265358979){exit 1}'"
# Each model run used its row of params.csv: p_c and the gap law.
for ad in $ads; do
  check "model ad$ad runs with its fitted row" bash -c "
    row=\$(paste -d, <(csvcol $root/fit/params.csv ad) <(csvcol $root/fit/params.csv p_c) <(csvcol $root/fit/params.csv ds_model) <(csvcol $root/fit/params.csv ds_scale) | awk -F, -v ad=$ad '\$1==ad') &&
    mc=$root/mc/gaussian_sigma0.3_ad$ad.h5 &&
    near \"\$(h5attr \$mc /parameters/p_c)\" \"\$(echo \$row | cut -d, -f2)\" 1e-6 &&
    [ \"\$(h5attr \$mc /parameters/gap)\" = \"\$(echo \$row | cut -d, -f3):\$(echo \$row | cut -d, -f4)\" ]"
done
# compare: one agreement row per case, matched to its model run, distances in range; the report
# lists every case with the bulk count of params.csv.
for ad in $ads; do
  check "variant ad$ad runs with the measured ingredients of its row and its own gap histogram" bash -c "
    row=\$(paste -d, <(csvcol $root/fit/params.csv ad) <(csvcol $root/fit/params.csv p_c_measured) | awk -F, -v ad=$ad '\$1==ad') &&
    mc=$root/mc/gaussian_sigma0.3_ad$ad.measured.h5 &&
    near \"\$(h5attr \$mc /parameters/p_c)\" \"\$(echo \$row | cut -d, -f2)\" 1e-6 &&
    [ \"\$(h5attr \$mc /parameters/gap)\" = hist:$root/fit/gaps/gaussian_sigma0.3_ad$ad.csv ] &&
    [ \"\$(h5attr \$mc /parameters/redistribute)\" = occlusion ] &&
    [ \"\$(csvcol $root/fit/gaps/gaussian_sigma0.3_ad$ad.csv count | awk '{s+=\$1} END{print s}')\" -gt 0 ]"
done
# The paper's own values exist at Ad = 12 (and non-adhesive) only: one paper_values row, at Ad = 12,
# whose model run has the paper's Ω* = 2.2π and p_c = 0.3.
check "agreement.csv compares each case with its model run, then with the variant's, then Ad = 12 with the paper's values" bash -c "
  [ \"\$(csvcol $root/compare/agreement.csv ad | tr '\n' ' ')\" = '$ads $ads 12 ' ] &&
  [ \"\$(csvcol $root/compare/agreement.csv model_kind | uniq -c | awk '{printf \"%s%s \", \$1, \$2}')\" = '3paper 3variant 1paper_values ' ] &&
  [ \"\$(h5attr $root/mc/gaussian_sigma0.3_ad12.paper.h5 /parameters/omega_star_over_pi)\" = 2.2 ] && [ \"\$(h5attr $root/mc/gaussian_sigma0.3_ad12.paper.h5 /parameters/p_c)\" = 0.3 ] &&
  [ \"\$(csvcol $root/compare/agreement.csv distribution_matches | sort -u)\" = yes ] &&
  paste -d, <(csvcol $root/compare/agreement.csv case) <(csvcol $root/compare/agreement.csv model_case) | awk -F, '\$1!=\$2{exit 1}' &&
  for k in ks_phi ks_nb ks_z; do csvcol $root/compare/agreement.csv \$k | awk '!(\$1 >= 0 && \$1 <= 1){exit 1}' || exit 1; done"
check "report.md lists every case with its bulk particles" bash -c "
  paste -d, <(csvcol $root/fit/params.csv ad) <(csvcol $root/fit/params.csv n_particles) | while IFS=, read ad n; do
    grep -qE \"^\\| Gaussian σ = 0.3, Ad = \$ad \\| 1 \\| \$n \\| gaussian_sigma0.3_ad\$ad.h5 \\|\" $root/compare/report.md || exit 1; done"
check "claims.csv: the paper's claims, ⟨Ω_tot⟩ at Ad = 12 measured on the one run (undecided without an SE)" bash -c "
  grep -v '^#' $root/compare/claims.csv | head -1 | grep -q '^claim,paper,paper_value,ours_mean,ours_se,n,verdict,ours,rule\$' &&
  [ \"\$(grep -v '^#' $root/compare/claims.csv | tail -n +2 | wc -l)\" -ge 15 ] &&
  grep '^⟨Ω_tot⟩ at Ad = 12,' $root/compare/claims.csv | awk -F, '{exit !(\$3 == 2.2 && \$4 > 1 && \$4 < 4 && \$6 == 1 && \$7 == \"undecided\")}'"
check "the tiny study's report says it is a pipeline check (its deposits are not at rest)" \
  bash -c "k=\$(sed -n 's/^# unfinished_runs=\([1-3]\) of 3.*/\1/p' $root/fit/params.csv) && [ -n \"\$k\" ] &&
    grep -q \"^\*\*A pipeline check, not results:\*\* \$k of 3 DEM runs not at rest\" $root/compare/report.md"
check "first run ran 3 deposits, 3 tessellations, 3 analyses, 4 fits (the study's, one per case), 3 model runs, 3 of the variant and 1 at the paper's values" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "3 3 3 4 7"

: > $log; m
check "a second make runs nothing" test ! -s $log
: > $log; m TESS_OPTS="--threads 1"
check "changing TESS_OPTS re-runs tessellate and downstream only" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 3 3 4 7"
: > $log; m TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8"
check "changing LOCAL_OPTS re-runs localstats and downstream only" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 0 3 4 7"
: > $log; m TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8" MC_OPTS="--bins 8"
check "changing MC_OPTS re-runs only the model" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 0 0 0 7"
: > $log; m TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8" MC_OPTS="--bins 8" VARIANT_OPTS="--redistribute proportional"
check "changing VARIANT_OPTS re-runs only the variant, which then has the paper's shares" bash -c "
  test '$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)' = '0 0 0 0 3' &&
  [ \"\$(h5attr $root/mc/gaussian_sigma0.3_ad12.measured.h5 /parameters/redistribute)\" = proportional ]"
# Each case's model runs start from the case's own fit, which gives the study fit's row; a new run
# of one case re-makes the fits and that case's model runs only; a tool relinked for another
# version, its code unchanged, re-makes nothing (its code stamp stays).
opts=(TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8" MC_OPTS="--bins 8" VARIANT_OPTS="--redistribute proportional")
check "each case's fit lists its own runs only, gives the study fit's row, and its model runs start from it" bash -c "
  for ad in $ads; do
    c=$root/fit/cases/gaussian_sigma0.3_ad\$ad.csv
    [ \"\$(grep -v '^#' \$c | wc -l)\" = 2 ] && grep -qxF \"\$(grep -v '^#' \$c | tail -1)\" $root/fit/params.csv &&
    [ \"\$(cat $root/fit/cases/gaussian_sigma0.3_ad\$ad.inputs)\" = $root/gaussian/sigma0.3/ad\$ad/seed1/local.h5 ] &&
    [ \"\$(h5attr $root/mc/gaussian_sigma0.3_ad\$ad.h5 /parameters/provenance/01_granocentric-mc/input.0.path)\" = \$c ] || exit 1
  done"
touch $root/gaussian/sigma0.3/ad12/seed1/local.h5
: > $log; m "${opts[@]}"
check "a new run of one case (Ad = 12) re-makes the study's fit, that case's fit and its three model runs only" bash -c "
  test '$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)' = '0 0 0 2 3' &&
  [ $root/mc/gaussian_sigma0.3_ad12.h5 -nt $root/mc/gaussian_sigma0.3_ad2.4.h5 ]"
make -s --no-print-directory tools VERSION=pipeline-relink-check > /dev/null 2>&1
relinked=$("$SIZETOPO_BIN/compare" --version)
: > $log; m "${opts[@]}"; rc=$?
check "tools relinked for another version, their code unchanged, re-make no stage" bash -c "
  [ $rc = 0 ] && [ '$relinked' = 'compare (sizetopo) pipeline-relink-check' ] && test ! -s $log &&
  \"$SIZETOPO_BIN/compare\" --version | grep -qv pipeline-relink-check"
# A stamp that changed (as after a code change) re-makes the model runs, also when a relink came
# in between: the unchanged stamp keeps its date then, it is not dated back to the epoch.
# The build's own stamp is put back as it was after (same code, same date), so that this check
# does not make the next study's make re-run every model run.
stamps=${BUILD:-build}/stamps
cp -p $stamps/granocentric-mc $WORK/stamp.held
echo stale > $stamps/granocentric-mc && touch -d @0 $stamps/granocentric-mc
make -s --no-print-directory $stamps/granocentric-mc > /dev/null
make -s --no-print-directory tools $stamps/granocentric-mc VERSION=pipeline-relink-check > /dev/null 2>&1
: > $log; m "${opts[@]}"; rc=$?
check "a changed code stamp re-makes the model runs, a relink in between or not" test "$rc $(count fitparams) $(count granocentric-mc)" = "0 0 7"
cp -p $WORK/stamp.held $stamps/granocentric-mc
check "code_stamp.sh tells two tools' code apart" \
  bash -c "[ \"\$(scripts/code_stamp.sh $SIZETOPO_BIN/convert)\" != \"\$(scripts/code_stamp.sh $SIZETOPO_BIN/compare)\" ]"
check "paper-subset: the runs every figure needs, sigma = 0.4 at every Ad first, seed by seed" bash -c "
  runs=\$(make -n -s paper-subset PAPER_ROOT=$WORK/subset | grep -o '$WORK/subset/[a-z]*/sigma[0-9.]*/ad[a-z0-9.]*/seed[0-9]' | awk '!seen[\$0]++') &&
  [ \$(echo \"\$runs\" | wc -l) = 72 ] &&
  [ \"\$(echo \"\$runs\" | head -1)\" = $WORK/subset/gaussian/sigma0.4/ad0.015/seed1 ] &&
  [ \"\$(echo \"\$runs\" | sed -n 25p)\" = $WORK/subset/gaussian/sigma0.4/ad0.015/seed2 ] &&
  ! echo \"\$runs\" | grep -q 'sigma0.2/ad2.4'"
check "a stage can be swapped by a variable" bash -c "make -n -s tiny-study TINY_ROOT=$root TESSELLATE=/opt/other/tessellate TESS_OPTS=--x | grep -q /opt/other/tessellate"

# A deposit interrupted mid-run leaves its checkpoint; the next make continues it (not a fresh
# start) and ends with the packing the uninterrupted run makes, bit for bit.
long_opts="--footprint 8 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 --check-every 500 --max-steps 1200000 --threads 1 --bulk-margin 1"
run=$WORK/resume/gaussian/sigma0.3/ad12/seed1
make -s --no-print-directory $run/deposit.args TINY_ROOT=$WORK/resume TINY_DEPOSIT_OPTS="$long_opts" > /dev/null
# Ctrl-C to make's process group once the deposit runs (polled: a fixed delay is too short on a
# loaded machine, where the deposit may not have started yet).
setsid make -s --no-print-directory $run/packing.h5 TINY_ROOT=$WORK/resume TINY_DEPOSIT_OPTS="$long_opts" > /dev/null 2>&1 &
group=$!
for _ in $(seq 600); do pgrep -f -- "-o $run/packing.h5" > /dev/null && break; sleep 0.1; done
sleep 0.5
kill -INT -- -$group 2> /dev/null || true
wait $group || true
check "an interrupted deposit leaves its checkpoint and no packing" bash -c "[ -s $run/packing.h5.ckpt.h5 ] && [ ! -e $run/packing.h5 ]"
# make paper-status's counts: a finished run, this one in progress, one not started.
scripts/study_status.sh --list "tiny" $root/gaussian/sigma0.3/ad12/seed1 $run $WORK/resume/none/seed1 > $WORK/status.out
check "study_status.sh counts finished, checkpointed and not started runs" grep -Eqx "tiny: 1 of 3 finished, 1 in progress \(checkpointed\), 1 not started; deposits left: about [0-9.]+ h \([0-9.]+ h two at a time\)" $WORK/status.out
check "study_status.sh --list reads the checkpoint's progress" grep -Eq "in progress: $run: [0-9]+ of 60 spheres inserted, deposit wall time [0-9]+ min, checkpoint [0-9]+ min old" $WORK/status.out
# A checkpoint older than its deposit.args is stale (make starts the run over): not in progress.
stale=$WORK/stale/gaussian/sigma0.3/ad12/seed1
mkdir -p $stale && cp $run/packing.h5.ckpt.h5 $stale/ && sleep 1 && cp $run/deposit.args $stale/
check "study_status.sh: a stale checkpoint is a run not started" bash -c "
  scripts/study_status.sh stale $stale | grep -q '^stale: 0 of 1 finished, 0 in progress (checkpointed), 1 not started'"
# The estimate, on made-up runs (wall_time set by convert --param). Finished: sigma 0.1 at Ad = 12
# 1 h, sigma 0.4 at Ad = 12 5 h, sigma 0.4 at Ad = 0.48 2 h and 3 h (both distributions), sigma 0.2
# non-adhesive 0.5 h. Not finished, in s:
# - sigma 0.2 at Ad = 12: nearest sigma 0.1 (3600), no other Ad with both, so scaled by their
#   medians over every Ad (1800/3600): 1800;
# - sigma 0.25 at Ad = 12: a tie between 0.1 and 0.4, the larger taken (18000; no data on 0.25): 18000;
# - sigma 0.1 at Ad = 0.48: sigma 0.4 there (median 9000) scaled by their ratio at Ad = 12 (0.2): 1800;
# - sigma 0.2 at Ad = 0.48: 9000 scaled by the medians over every Ad (1800/10800): 1500;
# - sigma 0.4 at Ad = 0.015, where nothing finished: the median of all five runs, 7200.
# In all 30300 s = 8.4 h.
est=$WORK/estimate
stored=$ROOT/data/sample/deposits/gaussian_sigma0.1_ad12_seed1.h5
for f in gaussian:0.1:12:3600 gaussian:0.4:12:18000 gaussian:0.4:0.48:7200 lognormal:0.4:0.48:10800 gaussian:0.2:nonadh:1800; do
  IFS=: read -r d s a t <<< "$f"
  mkdir -p $est/$d/sigma$s/ad$a/seed1
  $SIZETOPO_BIN/convert $stored --param wall_time=$t -o $est/$d/sigma$s/ad$a/seed1/packing.h5 2> /dev/null
done
check "study_status.sh: the time left from the same sigma and Ad, else the nearest sigma scaled, else all" bash -c "
  scripts/study_status.sh est $est/gaussian/sigma0.1/ad12/seed1 $est/gaussian/sigma0.4/ad12/seed1 $est/gaussian/sigma0.4/ad0.48/seed1 \
    $est/lognormal/sigma0.4/ad0.48/seed1 $est/gaussian/sigma0.2/adnonadh/seed1 $est/gaussian/sigma0.2/ad12/seed1 $est/gaussian/sigma0.25/ad12/seed1 \
    $est/gaussian/sigma0.1/ad0.48/seed1 $est/gaussian/sigma0.2/ad0.48/seed1 $est/gaussian/sigma0.4/ad0.015/seed1 |
  grep -qx 'est: 5 of 10 finished, 0 in progress (checkpointed), 5 not started; deposits left: about 8.4 h (4.2 h two at a time)'"
make -s --no-print-directory $run/packing.h5 TINY_ROOT=$WORK/resume TINY_DEPOSIT_OPTS="$long_opts" > $WORK/resume.out 2>&1
"$SIZETOPO_BIN/deposit" $(cat $run/deposit.args) --quiet -o $WORK/whole.h5 2> /dev/null || true
check "the next make continues the checkpoint to the uninterrupted run's packing, bit for bit" bash -c "
  grep -q 'continuing its checkpoint' $WORK/resume.out && [ ! -e $run/packing.h5.ckpt.h5 ] &&
  h5diff $run/packing.h5 $WORK/whole.h5 /particles/all/position && h5diff $run/packing.h5 $WORK/whole.h5 /particles/all/velocity"

# FINISHED_ONLY=1: the group stages over the runs whose packing exists, and no deposit started.
gone=$root/gaussian/sigma0.3/ad2.4/seed1
mv $gone/packing.h5 $WORK/held.h5
: > $log; m FINISHED_ONLY=1 "${opts[@]}"
check "FINISHED_ONLY=1: a run leaving the list re-makes the study's fit (its input list changed), no case fit, no model run, no deposit" bash -c "
  [ \"$(count deposit) $(count fitparams) $(count granocentric-mc)\" = '0 1 0' ] && [ ! -e $gone/packing.h5 ] &&
  [ \"\$(csvcol $root/fit/params.csv ad | tr '\n' ' ')\" = '0.48 12 ' ] &&
  [ \"\$(csvcol $root/compare/agreement.csv ad | tr '\n' ' ')\" = '0.48 12 0.48 12 12 ' ]"
scripts/publish_report.sh $root $WORK/published $gone > /dev/null
check "publish_report.sh copies the report with its figures and tables and lists the runs left" bash -c "
  cmp <(sed 's|, SVG beside it)|, SVG in $root/compare/ after a run)|' $root/compare/report.md) $WORK/published/report.md && cmp $root/fit/params.csv $WORK/published/params.csv &&
  for f in \$(grep -o '([a-z0-9_]*\.png)' $WORK/published/report.md | tr -d '()'); do [ -s $WORK/published/\$f ] || exit 1; done &&
  [ \"\$(cat $WORK/published/remaining.txt)\" = $gone ]"
check "published figures are valid PNGs no larger than compare's, and a second publish leaves them untouched" bash -c "
  for f in $WORK/published/*.png; do
    [ \"\$(head -c 8 \$f | od -An -tx1 | tr -d ' ')\" = 89504e470d0a1a0a ] || exit 1
    [ \$(stat -c %s \$f) -le \$(stat -c %s $root/compare/\$(basename \$f)) ] || exit 1; done &&
  before=\$(stat -c '%n %Y %s' $WORK/published/*.png) && sleep 1 &&
  scripts/publish_report.sh $root $WORK/published $gone > /dev/null &&
  [ \"\$(stat -c '%n %Y %s' $WORK/published/*.png)\" = \"\$before\" ] && ! ls -a $WORK/published | grep -q '\.tmp\$'"
mv $WORK/held.h5 $gone/packing.h5
