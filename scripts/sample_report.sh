#!/usr/bin/env bash
# Writes the Markdown report of `make sample` (stdout) from what the stages left in DIR: a summary
# first, the checks with their expected values and a pass/fail each, the model runs, the links to
# the two study reports (with their summaries), the files and the version last.
set -euo pipefail
dir=$1
fail=0
rows=""
# check NAME EXPECTED GOT PASS(0/1)
check() { local verdict=pass; [ "$4" = 1 ] || { verdict=FAIL; fail=$((fail + 1)); }; rows+="| $1 | $2 | $3 | **$verdict** |"$'\n'; }

# --- the FCC lattice: every interior cell (tessellate status 0) of a perfect FCC crystal has the
# Voronoi cell of the rhombic dodecahedron, phi = pi/(3 sqrt 2) exactly, 12 neighbours, 12 contacts,
# and Omega_tot = 12 * 2 pi (1 - cos 30 deg) = 24 pi (1 - sqrt(3)/2) (each touching neighbour of
# equal radius subtends a cone of half-angle 30 degrees).
if [ -f "$dir/fcc_cells.csv" ] && [ -f "$dir/fcc_profiles.csv" ]; then
  read -r n_int dphi bad_nb < <(awk -F, -v phi="$(awk 'BEGIN{printf "%.17g", atan2(0,-1)/(3*sqrt(2))}')" \
    '/^#/ || /^id/ {next} $5 == 0 {n++; d = $3 - phi; if (d < 0) d = -d; if (d > m) m = d; if ($4 != 12) b++}
     END {printf "%d %.3g %d\n", n, m, b}' "$dir/fcc_cells.csv")
  read -r cnt z zsem nb nbsem om < <(awk -F, '/^#/ || /^r_over/ {next} {print $4, $7, $8, $9, $10, $11; exit}' "$dir/fcc_profiles.csv")
  om_exact=$(awk 'BEGIN{printf "%.17g", 24*atan2(0,-1)*(1-sqrt(3)/2)}')
  check "FCC interior cells (tessellate status 0)" "72 of 108" "$n_int" "$([ "$n_int" = 72 ] && echo 1 || echo 0)"
  check "φ_local of every interior cell" "π/(3√2) = 0.7404804897, exact (max \|Δ\| < 1e-12)" "max \|Δ\| = $dphi" \
    "$(awk -v d="$dphi" 'BEGIN{print (d < 1e-12) ? 1 : 0}')"
  check "n_b of every interior cell" "12" "$([ "$bad_nb" = 0 ] && echo "12 in all $n_int" || echo "$bad_nb cells differ")" "$([ "$bad_nb" = 0 ] && echo 1 || echo 0)"
  check "Z of every interior cell (localstats)" "12 (mean 12, spread 0)" "mean $z, SE $zsem over $cnt" \
    "$(awk -v z="$z" -v s="$zsem" -v c="$cnt" 'BEGIN{print (z == 12 && s == 0 && c == 72) ? 1 : 0}')"
  check "Ω_tot of every interior cell (localstats)" "24π(1 − √3/2) = $(printf %.10g "$om_exact") sr (\|Δ\| < 1e-9)" "mean $(printf %.10g "$om")" \
    "$(awk -v o="$om" -v e="$om_exact" 'BEGIN{d = o - e; if (d < 0) d = -d; print (d < 1e-9) ? 1 : 0}')"
fi

summary_of() {  # the Summary section of a compare report, without its heading
  awk '/^## Summary/ {on = 1; next} /^## / && on {exit} on' "$1"
}

echo "# sizetopo sample run"
echo
echo "## Summary"
echo
echo "- **What ran:** \`make sample\`: an FCC lattice through convert → tessellate → localstats (exact checks below); the model"
echo "  (granocentric-mc) with the paper's two published parameter sets; the whole chain on four stored DEM deposits"
echo "  (tessellate → localstats → fitparams → granocentric-mc → compare); and a tiny live study from \`deposit\` on."
if [ -n "$rows" ]; then
  echo "- **Checks:** $(( $(printf '%s' "$rows" | grep -c '^|') - fail )) of $(printf '%s' "$rows" | grep -c '^|') pass$([ $fail -gt 0 ] && echo " — **$fail FAIL**")."
fi
if [ -f "$dir/stored/compare/report.md" ]; then
  claims=$(grep -m1 '^- \*\*The paper.s claims\*\*' "$dir/stored/compare/report.md" | sed 's/^- \*\*The paper.s claims\*\* (table below): //; s/; the others have no data here\.//')
  echo "- **Stored deposits** (4 DEM packings, N = 2000): the paper's claims tested on them: ${claims:-none}; details in their summary below."
fi
echo
if [ -n "$rows" ]; then
  echo "## Checks"
  echo
  echo "| check | expected | ours | result |"
  echo "|---|---|---|---|"
  printf '%s' "$rows"
fi
for f in "$dir"/mc_*.summary.csv; do
  [ -f "$f" ] || continue
  echo; echo "## Model run $(basename "$f" .summary.csv | sed 's/^mc_//') (granocentric-mc preset, log-normal σ = 0.4)"; echo
  grep -v '^#' "$f" | head -1 | sed 's/,/ | /g; s/^/| /; s/$/ |/'
  grep -v '^#' "$f" | head -1 | sed 's/[^,]*/---/g; s/,/ | /g; s/^/| /; s/$/ |/'
  grep -v '^#' "$f" | tail -n +2 | awk -F, '{ printf "|"; for (i = 1; i <= NF; i++) printf " %s |", ($i ~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ ? sprintf("%.4g", $i) : $i); print "" }'
done
if [ -f "$dir/mc_profiles.png" ]; then
  echo; echo "![mc_profiles](mc_profiles.png)"; echo
  echo "**Figure.** The model's size profiles ⟨φ_local⟩, ⟨Z⟩ and ⟨n_b⟩ against r_p / r_p0 (mean ± standard error per size bin) for the paper's"
  echo "Ad = 12 parameter set (⟨Ω_tot⟩ = 2.2π, p_c = 0.3, Rayleigh d_s of scale 1.28 r_p0) and its non-adhesive one (3.2π, 0.41),"
  echo "each with a log-normal size distribution of σ = 0.4, $(grep -v '^#' "$dir/mc_ad12.summary.csv" | awk -F, 'NR == 2 {printf "%d", $1}') cells."
fi
if [ -f "$dir/stored/compare/report.md" ]; then
  echo; echo "## The stored deposits (tessellate → localstats → fitparams → granocentric-mc → compare)"; echo
  echo "Four packings of 2000 spheres made by \`deposit\` (data/sample/deposits; Gaussian σ = 0.1 and 0.3, Ad = 12 and 2.4). Full report:"
  echo "[stored/compare/report.md](stored/compare/report.md). Its summary:"; echo
  summary_of "$dir/stored/compare/report.md"
fi
if [ -f "$dir/study/compare/report.md" ]; then
  echo "## A pipeline check, not results: the whole chain, live (deposit → tessellate → localstats → fitparams → granocentric-mc → compare)"; echo
  echo "A tiny study (N = 60 per run: too small for any of the paper's numbers; it shows the chain runs). Its deposits stop at"
  echo "--max-steps before the rest criterion (at_rest = false), fitparams and compare take them only with --allow-unfinished,"
  echo "and its three-point laws have no degrees of freedom: none of its numbers is a result. Full report:"
  echo "[study/compare/report.md](study/compare/report.md)."
fi
echo
echo "## Files"
echo
for f in "$dir"/*; do
  [ -f "$f" ] || continue
  case "$f" in *report.md*) continue ;; esac
  printf -- '%s' "\`$(basename "$f")\` "
done
if [ -f "$dir/powder/compare/report.md" ]; then
  echo; echo "## A measured powder (deposit --distribution table:FILE → … → compare)"; echo
  echo "See [powder/compare/report.md](powder/compare/report.md): the made-up laser-diffraction table data/sample/powder_volume.csv (volume %, converted to number weights; docs/size-distributions.md) through the whole chain. Fast settings: a pipeline check, not results."
fi
if [ -f "$dir/packing_render.png" ]; then
  echo; echo "## A stored deposit, rendered (render; docs/render.md)"; echo
  echo "![a stored deposit](packing_render.png)"
fi
echo
echo
echo "Made by \`make sample\` on $(date -u +%Y-%m-%dT%H:%M:%SZ) with sizetopo $("$(dirname "$0")/version.sh")."
