#!/usr/bin/env bash
# How far a study's sweep has come: of the run directories given, those finished (packing.h5),
# those in progress (a deposit checkpoint, packing.h5.ckpt.h5: the next make continues it) and
# those not started. With --list, one line per run in progress (spheres inserted so far, the
# deposit's wall time, the checkpoint's age) and an estimate of the deposit time left: each run
# not finished is expected to cost what the finished runs of its Ad and of the nearest σ that has
# one cost (their median wall_time: the cost grows with σ, whose smallest sphere sets the time
# step), else all of them, less what its checkpoint has already spent. Wall times include any
# sharing of the cores while they ran, so the estimate errs high.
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
    [ $list = 0 ] || costs+=("$(case_of "$run") $(attr "$run/packing.h5" /parameters/wall_time)")
  elif [ -s "$run/packing.h5.ckpt.h5" ]; then
    progress=$((progress + 1))
    if [ $list = 1 ]; then
      ckpt=$run/packing.h5.ckpt.h5
      n=$(sed -n 's/.*--n \([0-9]*\).*/\1/p' "$run/deposit.args" 2> /dev/null | grep . || echo '?')
      age=$(( ($(date +%s) - $(stat -c %Y "$ckpt")) / 60 ))
      wall=$(attr "$ckpt" /checkpoint/elapsed_wall)
      todo+=("$(case_of "$run") $wall")
      [ "$wall" = '?' ] || wall=$(awk -v s="$wall" 'BEGIN { printf "%.0f min", s / 60 }')
      lines+=("  in progress: $run: $(attr "$ckpt" /checkpoint/inserted) of $n spheres inserted, deposit wall time $wall, checkpoint $age min old")
    fi
  else
    idle=$((idle + 1))
    [ $list = 0 ] || todo+=("$(case_of "$run") 0")
  fi
done
echo "$title: $finished of $# finished, $progress in progress (checkpointed), $idle not started"
[ ${#lines[@]} -eq 0 ] || printf '%s\n' "${lines[@]}"
if [ $list = 1 ] && [ ${#todo[@]} -gt 0 ]; then
  { printf 'done %s\n' "${costs[@]+"${costs[@]}"}"; printf 'todo %s\n' "${todo[@]}"; } | awk '
    function median(list,   v, n, i, j, t) {
      n = split(list, v, " ")
      for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] + 0 > v[j] + 0; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
      return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    }
    $1 == "done" && $4 ~ /^[0-9.e+]+$/ { key = $2 " " $3; if (!(key in same)) { ns[$3]++; sig[$3, ns[$3]] = $2 }
                                          same[key] = same[key] " " $4; all = all " " $4; next }
    $1 == "todo" { n++; s[n] = $2; a[n] = $3; spent[n] = ($4 ~ /^[0-9.e+]+$/) ? $4 : 0 }
    END {
      if (all == "") { print "  time left: no finished run to estimate it from"; exit }
      for (i = 1; i <= n; i++) {
        best = ""
        for (j = 1; j <= ns[a[i]]; j++) {
          d = sig[a[i], j] - s[i]; if (d < 0) d = -d
          if (best == "" || d < bestd) { best = sig[a[i], j]; bestd = d }
        }
        c = best == "" ? median(all) : median(same[best " " a[i]])
        left += (c - spent[i] > 0.1 * c) ? c - spent[i] : 0.1 * c
      }
      printf "  time left: about %.0f h of deposits (%.0f h two at a time), from the finished runs of the same Ad and the nearest sigma (their wall times, so high if they shared the cores)\n", left / 3600, left / 7200
    }'
fi
