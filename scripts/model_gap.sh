#!/usr/bin/env bash
# The DEM-model gap, ingredient by ingredient (docs/notes/2026-12-21-model-gap.md): for every
# tessellated run ROOT/<dist>/sigma<S>/ad<A>/seed<K>/{packing,tess}.h5 of a study (default: the
# stored-deposit chain of `make sample`, out/sample/stored), re-measures the cells with localstats
# (phi_cone and the d_s histogram included), runs granocentric-mc with the paper's values, the
# fitted ones (ROOT/fit/params.csv) and the variants below (names in model_gap.py's ORDER), compares each with compare, and writes
# OUT/model_gap.md (the tables), OUT/ingredients.csv, OUT/omega_by_r.csv and OUT/<case>/ (its
# figure: OUT/<case>/model_gap.png, pipelines/plot_model_gap.gp).
# Usage: scripts/model_gap.sh [ROOT [OUT]]   (BIN=build/bin, CELLS=300000, THREADS=1)
# Exit: 0 ok, 2 usage, 3 missing study outputs (make sample-stored first).
set -euo pipefail
root=${1:-out/sample/stored}
out=${2:-out/model-gap}
BIN=${BIN:-build/bin}
CELLS=${CELLS:-300000}
THREADS=${THREADS:-1}
[ $# -le 2 ] || { echo "usage: scripts/model_gap.sh [ROOT [OUT]]" >&2; exit 2; }
params=$root/fit/params.csv
[ -f "$params" ] || { echo "model_gap.sh: $params: no such file (run: make sample-stored, or the study of ROOT)" >&2; exit 3; }
mkdir -p "$out"
cases=()
for run in "$root"/*/sigma*/ad*/seed*; do
  [ -f "$run/tess.h5" ] || continue
  IFS=/ read -r -a p <<< "${run#"$root"/}"
  dist=${p[0]} sigma=${p[1]#sigma} ad=${p[2]#ad}
  name=${dist}_sigma${sigma}_ad${ad}_${p[3]}
  d=$out/$name
  mkdir -p "$d"
  echo "$name $dist $sigma $ad $run" > "$d/case.txt"
  "$BIN/localstats" "$run/packing.h5" "$run/tess.h5" -o "$d/local.h5" --distributions "$d/pdfs" --profiles "$d/profiles.csv" \
    --particles-csv "$d/particles.csv" 2> "$d/localstats.log"
  # K of the n_b-weighted neighbour law from the cells' own n_b(r) = a + b r: K = b / (a + b)
  # and p_c with one forced contact, (<Z> - 1) / (<n_b> - 1) (the Bernoulli reading at z_min = 1)
  read -r K pc1 < <(/usr/bin/python3 -c "
import h5py, numpy as np
with h5py.File('$d/local.h5') as h:
    i = h['particles/included'][:].astype(bool); r = h['particles/r_over_r0'][:][i]; n = h['particles/n_neighbours'][:][i]
    z = h['particles/z_local'][:][i]
b, a = np.polyfit(r, n, 1); print(f'{b / (a + b):.4f} {(z.mean() - 1) / (n.mean() - 1):.4f}')")
  echo "neighbour_bias=$K p_c_zmin1=$pc1" > "$d/derived.txt"
  key=$ad; [ "$ad" != nonadh ] || key=0   # params.csv keys the non-adhesive case as Ad = 0
  row="--params $params --row ad=$key,sigma=$sigma,distribution=$dist"
  hist="--gap hist:$d/pdfs/pdf_ds_over_r0.csv"
  declare -A variant=(
    [fitted]="$row"
    [fitted-zmin0-pooled]="$row --z-min 0 --pc-column p_c_pooled"
    [fitted-zmin1]="$row --z-min 1 --pc $pc1"
    [fitted-hist]="$row $hist"
    [fitted-bias]="$row --neighbour-bias $K"
    [fitted-bias-hist]="$row --neighbour-bias $K $hist"
    [fitted-bias-hist-zmin0-pooled]="$row --neighbour-bias $K $hist --z-min 0 --pc-column p_c_pooled"
    [fitted-bias-hist-zmin1]="$row --neighbour-bias $K $hist --z-min 1 --pc $pc1"
    [fitted-bias-hist-zmin1-equal]="$row --neighbour-bias $K $hist --z-min 1 --pc $pc1 --redistribute equal"
  )
  # The paper's own values where it gives them: its Ad = 12 example, and the jammed non-adhesive
  # values it starts from; at Ad = 2.4, 0.48 and 0.015 it gives only the laws of Fig. 5.
  case $ad in 12) variant[paper]="--preset ad12" ;; nonadh) variant[paper]="--preset non-adhesive" ;; esac
  for v in "${!variant[@]}"; do
    # shellcheck disable=SC2086  # the options are words
    "$BIN/granocentric-mc" ${variant[$v]} --distribution "$dist" --sigma "$sigma" --cells "$CELLS" --seed 1 \
      --threads "$THREADS" --quiet -o "$d/mc_$v.h5" --profiles "$d/mc_$v.profiles.csv"
    "$BIN/compare" --dem "$d/local.h5" --model "$d/mc_$v.h5" -o "$d/agreement_$v.csv" > /dev/null 2> "$d/compare_$v.log"
  done
  unset variant
  gnuplot -e "dir='$d'; title='$dist σ = $sigma, Ad = $ad (${p[3]}): DEM against the granocentric model'; out='$d/model_gap.png.tmp'" \
    pipelines/plot_model_gap.gp && mv "$d/model_gap.png.tmp" "$d/model_gap.png"
  cases+=("$d")
done
[ ${#cases[@]} -gt 0 ] || { echo "model_gap.sh: no tessellated runs under $root" >&2; exit 3; }
{
  echo "# The DEM-model gap: measured ingredients"
  echo
  echo "scripts/model_gap.sh $root $out, $(date -u +%Y-%m-%dT%H:%MZ), sizetopo $("$(dirname "$0")/version.sh"); $CELLS model cells per run, seed 1."
  echo
  /usr/bin/python3 scripts/model_gap.py "$out" "${cases[@]}"
} > "$out/model_gap.md.tmp"
mv "$out/model_gap.md.tmp" "$out/model_gap.md"
echo "model_gap.sh: $out/model_gap.md"
