# The README's pipe chain runs exactly as written (issue 20, item 8): the fenced sh block of the
# section "Chaining the tools by pipes" is extracted and run with the tools on the PATH.
source "$(dirname "$0")/common.bash"
block=$(awk '/^## Chaining the tools by pipes/ {s = 1} s && /^```sh/ {b = 1; next} b && /^```/ {exit} b {print}' "$ROOT/README.md")
if [ -z "$block" ]; then echo "FAIL readme_chain_found: no sh block under '## Chaining the tools by pipes'"; exit 0; fi
echo "PASS readme_chain_found"
printf '%s\n' "$block" > chain.sh
PATH="$BIN:$PATH" bash -eo pipefail chain.sh > chain.out 2> chain.err; rc=$?
if [ "$rc" -eq 0 ]; then echo "PASS readme_chain_runs"; else echo "FAIL readme_chain_runs: exit $rc: $(tail -2 chain.err | tr '\n' ' ')"; fi
check readme_chain_outputs bash -c "h5ls local.h5/particles/omega_tot > /dev/null && grep -q '^r_over_r0,' profiles.csv && h5ls packing.h5/particles/all/radius > /dev/null"
check readme_chain_at_rest bash -c "grep -q '^# at_rest=true' profiles.csv && ! grep -q warning chain.err"
