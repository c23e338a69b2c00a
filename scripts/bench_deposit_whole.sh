#!/usr/bin/env bash
# The issue's whole 5000-sphere deposition (issue 5: Gaussian sigma = 0.4 in [0.2, 1.8] r_p0,
# r_p0 = 10 um, U0 = 1 m/s, E = 1e8 Pa, dt = 1e-8 s, dense pour phi_feed = 0.1, default model)
# on THREADS threads (default "2"; e.g. THREADS="2 1"), REPEAT times each (default 1), one after
# the other; prints each run's wall time, steps, bulk phi and Z, and checks that every run gave
# the same bits as the first (positions and contact forces, h5diff). Target: under 3 minutes on
# 2 cores. About 2.5 minutes a run on 2 threads, 3.5 on 1 (docs/deposit.md).
set -euo pipefail
BIN=${BIN:-build/bin}
OUT=${OUT:-build/bench-deposit-whole}
THREADS=${THREADS:-2}
REPEAT=${REPEAT:-1}
mkdir -p "$OUT"
# h5diff calls datasets of different shapes "not comparable" and exits 0: compare shapes too.
shapes() { h5ls "$1/particles/all/position" "$1/connectivity/normal_force" | sed 's/^[^ ]* *//'; }
first=
for threads in $THREADS; do
  for k in $(seq "$REPEAT"); do
    out=$OUT/t${threads}_run$k.h5
    start=$(date +%s.%N)
    "$BIN/deposit" --n 5000 --distribution gaussian --sigma 0.4 --r-min 0.2 --r-max 1.8 --r0 1e-5 --u0 1 \
      --E 1e8 --dt 1e-8 --feed-fraction 0.1 --threads "$threads" --seed 1 -o "$out" 2> "$OUT/t${threads}_run$k.log"
    end=$(date +%s.%N)
    summary=$(grep '^deposit: 5000/5000 spheres' "$OUT/t${threads}_run$k.log" || true)
    steps=$(sed -n 's/.* after \([0-9]*\) steps.*/\1/p' <<<"$summary")
    phi_z=$(grep -o 'phi = [0-9.]*, Z = [0-9.]*' <<<"$summary" || echo "no summary")
    same=first
    if [ -n "$first" ]; then
      if [ "$(shapes "$first")" = "$(shapes "$out")" ] && h5diff -q "$first" "$out" /particles/all/position &&
        h5diff -q "$first" "$out" /connectivity/normal_force; then
        same="same bits as the first"
      else
        same="DIFFERENT BITS from the first"
      fi
    else
      first=$out
    fi
    printf 'whole deposition, %s thread(s), run %s: %.1f s wall, %s steps, %s (%s)\n' \
      "$threads" "$k" "$(echo "$end - $start" | bc)" "$steps" "$phi_z" "$same"
  done
done
