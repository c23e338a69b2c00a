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
check "every run has packing, tessellation and statistics" bash -c "ls $root/gaussian/sigma0.3/ad12/seed1/{packing.h5,tess.h5,local.h5,profiles.csv} $root/gaussian/sigma0.3/ad0.48/seed1/local.h5"
check "the tiny study's report says it is a pipeline check (its deposits are not at rest)" \
  bash -c "grep -q '^\*\*A pipeline check, not results:\*\* 3 of 3 DEM runs not at rest' $root/compare/report.md && grep -q '^# unfinished_runs=3 of 3' $root/fit/params.csv"
check "fit, model and compare outputs exist" bash -c "ls $root/fit/params.csv $root/mc/gaussian_sigma0.3_ad12.h5 $root/compare/report.md $root/compare/agreement.csv"
check "first run ran 3 deposits, 3 tessellations, 3 analyses, 1 fit, 3 model runs" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "3 3 3 1 3"

: > $log; m
check "a second make runs nothing" test ! -s $log
: > $log; m TESS_OPTS="--threads 1"
check "changing TESS_OPTS re-runs tessellate and downstream only" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 3 3 1 3"
: > $log; m TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8"
check "changing LOCAL_OPTS re-runs localstats and downstream only" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 0 3 1 3"
: > $log; m TESS_OPTS="--threads 1" LOCAL_OPTS="--bins 8" MC_OPTS="--bins 8"
check "changing MC_OPTS re-runs only the model" \
  test "$(count deposit) $(count tessellate) $(count localstats) $(count fitparams) $(count granocentric-mc)" = "0 0 0 0 3"
check "a stage can be swapped by a variable" bash -c "make -n -s tiny-study TINY_ROOT=$root TESSELLATE=/opt/other/tessellate TESS_OPTS=--x | grep -q /opt/other/tessellate"
