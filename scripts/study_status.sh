#!/usr/bin/env bash
# How far a study's sweep has come: of the run directories given, those finished (packing.h5),
# those in progress (a deposit checkpoint, packing.h5.ckpt.h5: the next make continues it) and
# those not started. With --list, one line per run in progress: spheres inserted so far, the
# deposit's wall time, the checkpoint's age.
# Usage: study_status.sh [--list] TITLE RUN_DIR...   (make paper-status; docs/pipelines.md)
set -euo pipefail
list=0
if [ "${1:-}" = --list ]; then list=1; shift; fi
[ $# -ge 1 ] || { echo "usage: study_status.sh [--list] TITLE RUN_DIR..." >&2; exit 2; }
title=$1
shift
finished=0 progress=0 idle=0 lines=()
# A checkpoint's scalar attribute, or '?' where h5dump (hdf5-tools) is missing or the file is odd.
attr() { h5dump -a "/checkpoint/$2" "$1" 2> /dev/null | sed -n 's/^ *(0): *//p' | head -1 | grep . || echo '?'; }
for run in "$@"; do
  if [ -e "$run/packing.h5" ]; then
    finished=$((finished + 1))
  elif [ -s "$run/packing.h5.ckpt.h5" ]; then
    progress=$((progress + 1))
    if [ $list = 1 ]; then
      ckpt=$run/packing.h5.ckpt.h5
      n=$(sed -n 's/.*--n \([0-9]*\).*/\1/p' "$run/deposit.args" 2> /dev/null | grep . || echo '?')
      age=$(( ($(date +%s) - $(stat -c %Y "$ckpt")) / 60 ))
      wall=$(attr "$ckpt" elapsed_wall)
      [ "$wall" = '?' ] || wall=$(awk -v s="$wall" 'BEGIN { printf "%.0f min", s / 60 }')
      lines+=("  in progress: $run: $(attr "$ckpt" inserted) of $n spheres inserted, deposit wall time $wall, checkpoint $age min old")
    fi
  else
    idle=$((idle + 1))
  fi
done
echo "$title: $finished of $# finished, $progress in progress (checkpointed), $idle not started"
[ ${#lines[@]} -eq 0 ] || printf '%s\n' "${lines[@]}"
