#!/usr/bin/env bash
# How far a study's sweep has come: of the run directories given, those finished (packing.h5),
# those in progress (a deposit checkpoint, packing.h5.ckpt.h5: the next make continues it) and
# those not started, and an estimate of the deposit time left; with --list, one line per run in
# progress (spheres inserted so far, the deposit's wall time, the checkpoint's age). Each run
# not finished is expected to cost the median wall_time of the finished runs of its σ and Ad; where
# there is none, that of the nearest σ finished at its Ad, scaled by how the two σ compare at the
# other Ad values where both finished (the cost grows with σ, whose smallest sphere sets the time
# step); where its Ad has none, the median of all; less what its checkpoint has already spent.
# Wall times include any sharing of the cores while they ran, so the estimate errs high.
# Usage: study_status.sh [--list] TITLE RUN_DIR...   (make paper-status; docs/pipelines.md)
set -euo pipefail
list=0
if [ "${1:-}" = --list ]; then list=1; shift; fi
[ $# -ge 1 ] || { echo "usage: study_status.sh [--list] TITLE RUN_DIR..." >&2; exit 2; }
title=$1
shift
finished=0 progress=0 idle=0 lines=() costs=() todo=()
# A scalar attribute of an HDF5 file, or '?' where h5dump (hdf5-tools) is missing or it is absent.
attr() { h5dump -a "$2" "$1" 2> /dev/null | sed -n 's/^ *(0): *//p' | head -1 | grep . || echo '?'; }
# ROOT/<dist>/sigma<S>/ad<A>/seed<K> -> "S A"
case_of() { local a=${1%/seed*}; local s=${a%/ad*}; echo "${s##*/sigma} ${a##*/ad}"; }
for run in "$@"; do
  if [ -e "$run/packing.h5" ]; then
    finished=$((finished + 1))
    costs+=("$(case_of "$run") $(attr "$run/packing.h5" /parameters/wall_time)")
  elif [ -s "$run/packing.h5.ckpt.h5" ]; then
    progress=$((progress + 1))
    ckpt=$run/packing.h5.ckpt.h5
    wall=$(attr "$ckpt" /checkpoint/elapsed_wall)
    todo+=("$(case_of "$run") $wall")
    if [ $list = 1 ]; then
      n=$(sed -n 's/.*--n \([0-9]*\).*/\1/p' "$run/deposit.args" 2> /dev/null | grep . || echo '?')
      age=$(( ($(date +%s) - $(stat -c %Y "$ckpt")) / 60 ))
      [ "$wall" = '?' ] || wall=$(awk -v s="$wall" 'BEGIN { printf "%.0f min", s / 60 }')
      lines+=("  in progress: $run: $(attr "$ckpt" /checkpoint/inserted) of $n spheres inserted, deposit wall time $wall, checkpoint $age min old")
    fi
  else
    idle=$((idle + 1))
    todo+=("$(case_of "$run") 0")
  fi
done
counts="$title: $finished of $# finished, $progress in progress (checkpointed), $idle not started"
if [ ${#todo[@]} -eq 0 ]; then
  echo "$counts"
else
  { printf 'done %s\n' "${costs[@]+"${costs[@]}"}"; printf 'todo %s\n' "${todo[@]}"; } | awk -v counts="$counts" '
    function median(list,   v, n, i, j, t) {
      n = split(list, v, " ")
      for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
      return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    $1 == "done" && $4 ~ /^[0-9.e+]+$/ { key = $2 " " $3; if (!(key in same)) { ns[$3]++; sig[$3, ns[$3]] = $2 }
                                          same[key] = same[key] " " $4; all = all " " $4; next }
    $1 == "todo" { n++; s[n] = $2; a[n] = $3; spent[n] = ($4 ~ /^[0-9.e+]+$/) ? $4 : 0 }
    END {
      if (all == "") { print counts "; no finished run to estimate the time left from"; exit }
      for (i = 1; i <= n; i++) {
        k = s[i] " " a[i]
        if (k in same) { c = median(same[k]) }
        else {
          best = ""  # the nearest sigma finished at this Ad
          for (j = 1; j <= ns[a[i]]; j++) {
            d = sig[a[i], j] - s[i]; if (d < 0) d = -d
            if (best == "" || d < bestd) { best = sig[a[i], j]; bestd = d }
          }
          if (best == "") c = median(all)
          else {
            # scaled by how this sigma costs against that one at the other Ad values with both
            ratios = ""
            for (key in same) {
              split(key, ka, " ")
              if (ka[1] == s[i] && ka[2] != a[i] && ((best " " ka[2]) in same))
                ratios = ratios " " median(same[key]) / median(same[best " " ka[2]])
            }
            c = median(same[best " " a[i]]) * (ratios == "" ? 1 : median(ratios))
          }
        }
        left += (c - spent[i] > 0.1 * c) ? c - spent[i] : 0.1 * c
      }
      printf "%s; deposits left: about %.0f h (%.0f h two at a time)\n", counts, left / 3600, left / 7200
    }'
fi
[ ${#lines[@]} -eq 0 ] || printf '%s\n' "${lines[@]}"
