#!/usr/bin/env bash
# Writes the Markdown report of `make sample` (stdout) from what the stages left in DIR.
set -euo pipefail
dir=$1
echo "# sizetopo sample run"
echo
echo "Made by \`make sample\` on $(date -u +%Y-%m-%dT%H:%M:%SZ) with sizetopo $(git describe --always --dirty 2>/dev/null || echo unknown)."
echo
echo "## Files"
echo
for f in "$dir"/*; do
  [ -f "$f" ] || continue
  case "$f" in *report.md*) continue ;; esac
  printf -- '- `%s` (%s bytes)\n' "$(basename "$f")" "$(stat -c %s "$f")"
done
if ls "$dir"/*.png >/dev/null 2>&1; then
  echo; echo "## Figures"; echo
  for f in "$dir"/*.png; do printf '![%s](%s)\n\n' "$(basename "$f" .png)" "$(basename "$f")"; done
fi
for f in "$dir"/*.summary.csv; do
  [ -f "$f" ] || continue
  echo; echo "## $(basename "$f" .summary.csv)"; echo
  grep -v '^#' "$f" | head -1 | sed 's/,/ | /g; s/^/| /; s/$/ |/'
  grep -v '^#' "$f" | head -1 | sed 's/[^,]*/---/g; s/,/ | /g; s/^/| /; s/$/ |/'
  grep -v '^#' "$f" | tail -n +2 | awk -F, '{ printf "|"; for (i = 1; i <= NF; i++) printf " %s |", ($i ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ ? sprintf("%.4g", $i) : $i); print "" }'
done
if [ -f "$dir/stored/compare/report.md" ]; then
  echo; echo "## The stored deposits (tessellate → localstats → fitparams → granocentric-mc → compare)"; echo
  echo "See [stored/compare/report.md](stored/compare/report.md): four packings of 2000 spheres made by \`deposit\` (data/sample/deposits; Gaussian σ = 0.1 and 0.3, Ad = 12 and 2.4), their fitted model parameters, the agreement table and the paper's figures."
fi
if [ -f "$dir/powder/compare/report.md" ]; then
  echo; echo "## A measured powder (deposit --distribution table:FILE → … → compare)"; echo
  echo "See [powder/compare/report.md](powder/compare/report.md): the made-up laser-diffraction table data/sample/powder_volume.csv (volume %, converted to number weights; docs/size-distributions.md) through the whole chain."
fi
if [ -f "$dir/study/compare/report.md" ]; then
  echo; echo "## The whole chain, live (deposit → tessellate → localstats → fitparams → granocentric-mc → compare)"; echo
  echo "See [study/compare/report.md](study/compare/report.md): agreement table, fitted parameters and the paper's figures for the tiny live study."
fi
