#!/usr/bin/env bash
# Runs the ThreadSanitizer builds of the threaded tools (build-tsan/bin, pipelines/tsan.mk) on two
# threads with LLVM's OpenMP and its Archer tool, and prints per tool the number of TSan reports
# (full reports in build-tsan/tsan_TOOL.log). Exit 1 when any tool has one.
set -u
TSAN_BUILD=${TSAN_BUILD:-build-tsan}
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "$TSAN_BUILD/bin" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
archer=$(ls /usr/lib/llvm-*/lib/libarcher.so 2>/dev/null | tail -1)
[ -n "$archer" ] || { echo "tsan: libarcher.so not found (apt-get install libomp-14-dev)"; exit 1; }
# ignore_noninstrumented_modules: libomp itself is not instrumented; its internal locking is what
# Archer describes to TSan (without it, TSan reports libomp's own start-up as a race).
export OMP_TOOL_LIBRARIES=$archer OMP_NUM_THREADS=2 TSAN_OPTIONS="halt_on_error=0 second_deadlock_stack=1 ignore_noninstrumented_modules=1"
export ARCHER_OPTIONS="verbose=1"
status=0
run() {  # run TOOL ARGS...: counts "WARNING: ThreadSanitizer" in its stderr
  local tool=$1; shift
  local log=$root/$TSAN_BUILD/tsan_$tool.log
  (cd "$work" && "$bin/$tool" "$@") > /dev/null 2> "$log"; local rc=$?
  local n; n=$(grep -c 'WARNING: ThreadSanitizer' "$log")
  printf 'tsan %-16s exit %d, %d report(s)%s\n' "$tool" "$rc" "$n" "$([ "$n" -gt 0 ] && echo " (see $log)")"
  [ "$n" -eq 0 ] && [ "$rc" -eq 0 ] || status=1
}
for tool in "$@"; do
  case $tool in
    deposit) run deposit --n 150 --footprint 8 --ad 2.4 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 --gravity 1000 \
               --max-steps 40000 --bulk-margin 1 --threads 2 -q -o dep.h5 ;;
    tessellate) "$root/build/bin/deposit" --n 150 --footprint 8 --ad 2.4 --r0 2e-6 --feed-fraction 0.4 --insertion-gap 2 \
               --gravity 1000 --max-steps 40000 --bulk-margin 1 --threads 1 -q -o "$work/bed.h5" 2> /dev/null
               run tessellate bed.h5 -o tess.h5 --threads 2 ;;
    granocentric-mc) run granocentric-mc --preset ad12 --distribution lognormal --sigma 0.4 --cells 600000 --threads 2 -q -o mc.h5 ;;  # 147 blocks: 3 rounds of 64
  esac
done
exit $status
