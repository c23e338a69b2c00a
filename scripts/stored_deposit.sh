#!/usr/bin/env bash
# A stand-in for `deposit` in a study (DEPOSIT="scripts/stored_deposit.sh DIR"): instead of
# running the deposition its options describe, it copies the stored packing made with them,
# DIR/<distribution>_sigma<S>_ad<A>_seed<K>.h5 (written by `deposit`, provenance inside).
# Reads --distribution, --sigma, --ad (or --gamma 0: 'nonadh'), --seed and -o; ignores the rest.
# Exit 4 when the stored packing is missing; the output appears only when complete.
set -euo pipefail
dir=$1; shift
dist= sigma= ad= seed= out=
while [ $# -gt 0 ]; do
  case $1 in
    --distribution) dist=$2; shift ;;
    --sigma) sigma=$2; shift ;;
    --ad) ad=$2; shift ;;
    --gamma) [ "$2" = 0 ] && ad=nonadh; shift ;;
    --seed) seed=$2; shift ;;
    -o) out=$2; shift ;;
  esac
  shift
done
src=$dir/${dist}_sigma${sigma}_ad${ad}_seed${seed}.h5
if [ ! -f "$src" ]; then
  echo "stored_deposit.sh: $src: no stored packing for distribution=$dist sigma=$sigma ad=$ad seed=$seed" >&2
  exit 4
fi
cp "$src" "$out.tmp.$$" && mv "$out.tmp.$$" "$out"
