#!/usr/bin/env bash
# Prints a stage's options for one run or case of a study, from its path.
# Usage: study_args.sh deposit ROOT/<dist>/sigma<S>/ad<A>/seed<K> N "EXTRA" ["PAIRS"]
#        study_args.sh mc <dist>_sigma<S>_ad<A> '' ''
# PAIRS: the particle radius (and speed) per Ad, "A=R0[:U0] ...", e.g. "12=2e-6 nonadh=100e-6:2";
# an Ad not listed keeps deposit's default r_p0 and derives U0 from Ad.
set -euo pipefail
stage=$1 path=$2 n=$3 extra=$4 pairs=${5:-}
IFS=/ read -r -a parts <<< "${path//_//}"
k=${#parts[@]}
if [ "$stage" = deposit ]; then
  dist=${parts[k-4]} sigma=${parts[k-3]#sigma} ad=${parts[k-2]#ad} seed=${parts[k-1]#seed}
else
  dist=${parts[k-3]} sigma=${parts[k-2]#sigma} ad=${parts[k-1]#ad}
fi
# Non-adhesive: the gamma -> 0 limit of the contact model: Hertz (JKR without adhesion) and no
# rolling resistance (Marshall's rolling stiffness 4 F_C (a/a_0)^(3/2) vanishes with F_C).
if [ "$ad" = nonadh ]; then adhesion="--gamma 0 --normal hertz --rolling none"; else adhesion="--ad $ad"; fi
pair=
for entry in $pairs; do
  [ "${entry%%=*}" = "$ad" ] || continue
  value=${entry#*=}
  pair="--r0 ${value%%:*}"
  [ "$value" = "${value#*:}" ] || pair="$pair --u0 ${value#*:}"
done
case $stage in
  deposit) echo "--n $n --distribution $dist --sigma $sigma $adhesion $pair --seed $seed $extra" | tr -s ' ' ;;
  mc)
    if [ "$ad" = nonadh ]; then key=0; else key=$ad; fi
    echo "--distribution $dist --sigma $sigma --row ad=$key,sigma=$sigma,distribution=$dist --seed 1 $extra" ;;
  *) echo "study_args.sh: unknown stage $stage" >&2; exit 2 ;;
esac
