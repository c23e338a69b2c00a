#!/usr/bin/env bash
# Prints a stage's options for one run or case of a study, from its path.
# Usage: study_args.sh deposit ROOT/<dist>/sigma<S>/ad<A>/seed<K> N "EXTRA"
#        study_args.sh mc <dist>_sigma<S>_ad<A> '' ''
set -euo pipefail
stage=$1 path=$2 n=$3 extra=$4
IFS=/ read -r -a parts <<< "${path//_//}"
k=${#parts[@]}
if [ "$stage" = deposit ]; then
  dist=${parts[k-4]} sigma=${parts[k-3]#sigma} ad=${parts[k-2]#ad} seed=${parts[k-1]#seed}
else
  dist=${parts[k-3]} sigma=${parts[k-2]#sigma} ad=${parts[k-1]#ad}
fi
if [ "$ad" = nonadh ]; then adhesion="--gamma 0"; else adhesion="--ad $ad"; fi
case $stage in
  deposit) echo "--n $n --distribution $dist --sigma $sigma $adhesion --seed $seed $extra" ;;
  mc)
    if [ "$ad" = nonadh ]; then key=0; else key=$ad; fi
    echo "--distribution $dist --sigma $sigma --row ad=$key,sigma=$sigma,distribution=$dist --seed 1 $extra" ;;
  *) echo "study_args.sh: unknown stage $stage" >&2; exit 2 ;;
esac
