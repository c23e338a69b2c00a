#!/usr/bin/env bash
# How far a study's sweep has come: of the run directories given, those finished (packing.h5),
# those in progress (a deposit checkpoint newer than deposit.args, which the next make continues;
# an older one is stale and the run starts over) and those not started, and an estimate of the
# deposit time left; with --list, one line per run in progress (spheres inserted so far, the
# deposit's wall time, the checkpoint's age).
# The estimate: each run not finished is expected to cost the median wall_time of the finished runs
# of its σ and Ad (both distributions pooled). Where there is none, it takes the nearest σ
# finished at its Ad (on a tie the larger σ), scaled by how the two σ compare at the other Ad
# values where both finished, else by their medians over every Ad (the cost grows with σ, whose
# smallest sphere sets the time step). Where its Ad has no finished run, it takes the median of
# all. A checkpoint's wall time so far is subtracted, leaving at least a tenth. Wall times include
# any sharing of the cores while the runs went, so the estimate errs high where they were shared.
# Usage: study_status.sh [--list] TITLE RUN_DIR...   (make paper-status; docs/pipelines.md)
set -euo pipefail
list=0
if [ "${1:-}" = --list ]; then list=1; shift; fi
[ $# -ge 1 ] || { echo "usage: study_status.sh [--list] TITLE RUN_DIR..." >&2; exit 2; }
title=$1
shift
have_h5dump=1
command -v h5dump > /dev/null || have_h5dump=0
finished=0 progress=0 idle=0 lines=() costs=() todo=()
# A scalar attribute of an HDF5 file, or '?' where it is absent.
attr() { h5dump -a "$2" "$1" 2> /dev/null | sed -n 's/^ *(0): *//p' | head -1 | grep . || echo '?'; }
# ROOT/<dist>/sigma<S>/ad<A>/seed<K> -> "S A"
case_of() { local a=${1%/seed*}; local s=${a%/ad*}; echo "${s##*/sigma} ${a##*/ad}"; }
for run in "$@"; do
  ckpt=$run/packing.h5.ckpt.h5
  if [ -e "$run/packing.h5" ]; then
    finished=$((finished + 1))
    [ $have_h5dump = 0 ] || costs+=("$(case_of "$run") $(attr "$run/packing.h5" /parameters/wall_time)")
  elif [ -s "$ckpt" ] && [ "$ckpt" -nt "$run/deposit.args" ]; then
    progress=$((progress + 1))
    wall='?'
    [ $have_h5dump = 0 ] || wall=$(attr "$ckpt" /checkpoint/elapsed_wall)
    todo+=("$(case_of "$run") $wall")
    if [ $list = 1 ]; then
      n=$(sed -n 's/.*--n \([0-9]*\).*/\1/p' "$run/deposit.args" 2> /dev/null | grep . || echo '?')
      # The deposit may finish and remove its checkpoint meanwhile.
      age=$(( ($(date +%s) - $(stat -c %Y "$ckpt" 2> /dev/null || date +%s)) / 60 ))
      [ "$wall" = '?' ] || wall=$(awk -v s="$wall" 'BEGIN { printf "%.0f min", s / 60 }')
      inserted='?'
      [ $have_h5dump = 0 ] || inserted=$(attr "$ckpt" /checkpoint/inserted)
      lines+=("  in progress: $run: $inserted of $n spheres inserted, deposit wall time $wall, checkpoint $age min old")
    fi
  else
    idle=$((idle + 1))
    todo+=("$(case_of "$run") 0")
  fi
done
counts="$title: $finished of $# finished, $progress in progress (checkpointed), $idle not started"
if [ ${#todo[@]} -eq 0 ]; then
  echo "$counts"
elif [ $have_h5dump = 0 ]; then
  echo "$counts; no estimate of the time left without h5dump (apt-get install hdf5-tools)"
else
  { printf 'done %s\n' "${costs[@]+"${costs[@]}"}"; printf 'todo %s\n' "${todo[@]}"; } | awk -v counts="$counts" '
    function median(list,   v, n, i, j, t) {
      n = split(list, v, " ")
      for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
      return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    function number(x) { return x ~ /^[0-9.]+([eE][-+]?[0-9]+)?$/ && x + 0 > 0 }
    $1 == "done" && number($4) {
      key = $2 " " $3
      if (!(key in same)) { ns[$3]++; sig[$3, ns[$3]] = $2 }
      same[key] = same[key] " " $4; by_sigma[$2] = by_sigma[$2] " " $4; all = all " " $4; next
    }
    $1 == "todo" { n++; s[n] = $2; a[n] = $3; spent[n] = number($4) ? $4 : 0 }
    END {
      if (all == "") { print counts "; no finished run with a wall_time to estimate the time left from"; exit }
      for (i = 1; i <= n; i++) {
        k = s[i] " " a[i]
        if (k in same) { c = median(same[k]) }
        else {
          best = ""
          for (j = 1; j <= ns[a[i]]; j++) {
            d = sig[a[i], j] - s[i]; if (d < 0) d = -d
            if (best == "" || d < bestd - 1e-9 || (d < bestd + 1e-9 && sig[a[i], j] + 0 > best + 0)) { best = sig[a[i], j]; bestd = d }
          }
          if (best == "") c = median(all)
          else {
            ratios = ""
            for (key in same) {
              split(key, ka, " ")
              if (ka[1] == s[i] && ka[2] != a[i] && ((best " " ka[2]) in same))
                ratios = ratios " " median(same[key]) / median(same[best " " ka[2]])
            }
            if (ratios != "") r = median(ratios)
            else if (s[i] in by_sigma) r = median(by_sigma[s[i]]) / median(by_sigma[best])
            else r = 1
            c = median(same[best " " a[i]]) * r
          }
        }
        left += (c - spent[i] > 0.1 * c) ? c - spent[i] : 0.1 * c
      }
      printf "%s; deposits left: about %.1f h (%.1f h two at a time)\n", counts, left / 3600, left / 7200
    }'
fi
[ ${#lines[@]} -eq 0 ] || printf '%s\n' "${lines[@]}"
