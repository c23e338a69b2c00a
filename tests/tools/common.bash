# Helpers for tool test scripts (sourced, not run): check NAME CMD... prints PASS/FAIL.
# Tools are in $SIZETOPO_BIN; each script works in its own temporary directory.
BIN=${SIZETOPO_BIN:?run through tests/run.sh}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
check() { local name=$1; shift; if "$@" > "$WORK/.out" 2>&1; then echo "PASS $name"; else echo "FAIL $name: $(tail -3 "$WORK/.out" | tr '\n' ' ')"; fi; }
skip() { echo "SKIP $1: $2"; }
# expect_fail NAME CODE PATTERN CMD...: the command exits with CODE and its stderr matches PATTERN.
expect_fail() {
  local name=$1 code=$2 pattern=$3; shift 3
  "$@" > "$WORK/.out" 2> "$WORK/.err"; local rc=$?
  if [ "$rc" -ne "$code" ]; then echo "FAIL $name: exit $rc, expected $code: $(head -2 "$WORK/.err")"; return; fi
  if ! grep -qE "$pattern" "$WORK/.err"; then echo "FAIL $name: stderr '$(head -2 "$WORK/.err")' lacks /$pattern/"; return; fi
  if [ "$(wc -l < "$WORK/.err")" -gt 3 ]; then echo "FAIL $name: more than one line of error"; return; fi
  echo "PASS $name"
}
# h5attr FILE PATH: the value of one scalar HDF5 attribute, as h5dump prints it (text unquoted).
h5attr() { h5dump -a "$2" "$1" 2>/dev/null | sed -n 's/^ *(0): *//p' | head -1 | tr -d '"'; }
# near A B TOL: |A - B| <= TOL (numbers as awk reads them).
near() { awk -v a="$1" -v b="$2" -v tol="$3" 'BEGIN{d=a-b; if(d<0)d=-d; exit !(d<=tol)}'; }
export -f h5attr near
