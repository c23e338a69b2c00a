#!/usr/bin/env bash
# A stand-in for `deposit` in a study made by LAMMPS (DEPOSIT=scripts/lammps_deposit.sh): reads
# deposit's options as pipelines/study.mk passes them (--distribution, --sigma, --ad or --gamma 0,
# --seed, -o; the others, --r0 included, are ignored: the LAMMPS input has its own r0, R0 below), runs the LAMMPS input LAMMPS_INPUT (default
# tests/lammps/small_bed.in: a few seconds, a settled bed of uniform radii) and converts its dump
# with `convert --param`, so /parameters carries ad, sigma, distribution and seed and every later
# stage groups the run as if `deposit` had made it. Needs `lmp` (Debian package lammps).
# Variables: LAMMPS_INPUT, LMP (default lmp), BIN (default build/bin), R0 (m, default 1e-5), NX, NZ
# (lattice size, default 4 and 8: 144 spheres).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
input=${LAMMPS_INPUT:-$here/tests/lammps/small_bed.in}
lmp=${LMP:-lmp}
bin=${BIN:-$here/build/bin}
dist=uniform sigma=0 ad= seed=1 out= r0=${R0:-1e-5}
while [ $# -gt 0 ]; do
  case $1 in
    --distribution) dist=$2; shift ;;
    --sigma) sigma=$2; shift ;;
    --ad) ad=$2; shift ;;
    --gamma) [ "$2" = 0 ] && ad=0; shift ;;
    --seed) seed=$2; shift ;;
    -o) out=$2; shift ;;
  esac
  shift
done
[ -n "$out" ] || { echo "lammps_deposit.sh: no -o OUTPUT" >&2; exit 2; }
[ -n "$ad" ] || { echo "lammps_deposit.sh: no --ad (or --gamma 0)" >&2; exit 2; }
command -v "$lmp" >/dev/null || { echo "lammps_deposit.sh: $lmp not found (apt-get install lammps)" >&2; exit 4; }
# LAMMPS's seed from --seed and --ad, so that the cases of a study are different beds.
lseed=$(( (seed * 7919 + $(printf '%s' "$ad" | cksum | cut -d' ' -f1)) % 900000 + 1000 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$lmp" -log none -screen none -in "$input" -var r0 "$r0" -var sigma "$sigma" -var seed "$lseed" \
   -var nx "${NX:-4}" -var nz "${NZ:-8}" -var out final.dump) ||
  { echo "lammps_deposit.sh: LAMMPS failed on $input" >&2; exit 1; }
"$bin/convert" "$work/final.dump" -o "$out" --param ad="$ad" --param sigma="$sigma" --param distribution="$dist" \
  --param seed="$seed" --param r0="$r0" --param made_by=LAMMPS
