#!/usr/bin/env bash
# Runs every test binary (build/tests/test_*) and every tool test script (tests/tools/*.sh),
# and ends with one line: "N passed, N failed, N skipped".
set -u
BUILD=${BUILD:-build}
export BUILD
mkdir -p "$BUILD/bin"; export SIZETOPO_BIN=$(cd "$BUILD/bin" && pwd)
passed=0; failed=0; skipped=0; failures=()
log_dir=$BUILD/test-logs; mkdir -p "$log_dir"

for t in "$BUILD"/tests/test_*; do
  [ -x "$t" ] || continue
  name=$(basename "$t")
  log=$log_dir/$name.log
  timeout 900 "$t" --gtest_color=no > "$log" 2>&1; rc=$?
  p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
  f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
  s=$(sed -n 's/^\[  SKIPPED \] \([0-9]*\) test.*/\1/p' "$log" | tail -1)
  p=${p:-0}; f=${f:-0}; s=${s:-0}
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi   # crashed, timed out or failed to start
  passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + s))
  printf '%-28s %4d passed %4d failed %4d skipped\n' "$name" "$p" "$f" "$s"
  if [ "$f" -ne 0 ]; then failures+=("$name (see $log)"); grep -E '^\[  FAILED  \] [A-Za-z]|Failure|error' "$log" | head -20; fi
  grep -h '^\[  SKIPPED \] [A-Za-z]' "$log" | head -10 || true
done

# Tool tests: each script prints "PASS name", "FAIL name: why" or "SKIP name: why" lines.
for s in tests/tools/*.sh; do
  [ -f "$s" ] || continue
  name=$(basename "$s" .sh)
  log=$log_dir/tools_$name.log
  timeout 900 bash "$s" > "$log" 2>&1; rc=$?
  p=$(grep -c '^PASS ' "$log"); f=$(grep -c '^FAIL ' "$log"); k=$(grep -c '^SKIP ' "$log")
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; echo "FAIL $name: script exited $rc" >> "$log"; fi
  passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + k))
  printf '%-28s %4d passed %4d failed %4d skipped\n' "tools/$name" "$p" "$f" "$k"
  grep -E '^(FAIL|SKIP) ' "$log" | head -20 || true
  [ "$f" -ne 0 ] && failures+=("tools/$name (see $log)")
done

for x in "${failures[@]+"${failures[@]}"}"; do echo "failed: $x"; done
echo "$passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
