#!/usr/bin/env bash
# `make bench-deposit-lammps`: a whole deposition side by side with LAMMPS (issue 5's check; not
# part of `make test`). deposit in LAMMPS-compatible mode (its rupture, lever arms, rolling velocity,
# twisting cap, `rolling sds` with the same k_roll, μ_roll and γ_roll rule, a DMT floor) and lmp on bench/lammps/deposit_whole.in
# run the same protocol (N = 1000, Gaussian σ = 0.4 in [0.2, 1.8] r_p0, r_p0 = 10 µm, U0 = 1 m/s,
# E = 1e8 Pa, dt = 1e-8 s, dense pour φ_feed = 0.05, footprint 20 r_p0, to t_end) for each seed;
# both final states are measured by the same code (`convert` of the LAMMPS dump, then
# `deposit --from X --steps 0` on both: bed top, slab [5 r_p0, top − 5 r_p0], exact cap volumes,
# Z = contacts with δ ≥ 0 from positions). Prints per seed φ and Z for both codes, means, run-to-run
# SDs, and whether the means agree within two of LAMMPS's run-to-run SDs.
#
# One run at a time, LAMMPS on one MPI rank, deposit on one thread, both under nice. Results are
# kept under OUT and reused (FRESH=1 reruns); a run interrupted half-way is redone.
# Environment: BIN (build/bin), OUT (build/bench-deposit-lammps), SEEDS ("1 2 3"), N (1000),
# T_END (simulated s, 6e-3), FEED (0.05), TYPES (16), BETA_ROLL (0.5), LMP (lmp), NICE ("nice -n 5"),
# FRESH (0; 1, or ours / lammps to rerun only that code).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=$(cd "${BIN:-$ROOT/build/bin}" && pwd)
OUT=${OUT:-$ROOT/build/bench-deposit-lammps}
SEEDS=${SEEDS:-"1 2 3"}
N=${N:-1000}
T_END=${T_END:-6e-3}
FEED=${FEED:-0.05}
LMP=${LMP:-lmp}
NICE=${NICE:-nice -n 5}
FRESH=${FRESH:-0}
INPUT=$ROOT/bench/lammps/deposit_whole.in

# The protocol, shared by both codes (SI).
R0=1e-5 U0=1 E=1e8 NU=0.33 GAMMA=0.015 RHO=2500 MU=0.3 THETA=0.01 SIGMA=0.4 RMIN=0.2 RMAX=1.8
DT=1e-8 GAP=20 LID=60 FOOTPRINT=20 SKIN=0.3
ALPHA=0.2 ALPHA_E=0.6696   # η_N = α√(m* k_N); LAMMPS tsuji takes the e_L whose polynomial is α (docs/dem-model.md, "Damping slot"; LAMMPS pair granular, damping tsuji)
BETA_ROLL=${BETA_ROLL:-0.5}   # rolling dashpot, β/2 of critical: γ_roll = β√(I* k_roll)/R (deposit per pair, LAMMPS per pair of size bins)
KROLL=$(awk -v g=$GAMMA 'BEGIN { printf "%.17g", 12 * atan2(0, -1) * g }')  # rolling sds k_roll = 12πγ = 4F_C/R (docs/dem-model.md, "Cross-check against LAMMPS")
MUROLL=$(awk -v t=$THETA 'BEGIN { printf "%.17g", 2 * t }')                  # μ_roll = 2θ_crit
TYPES=${TYPES:-16}  # LAMMPS atom types = radius bins on [r_min, r_max]

[ -x "$BIN/deposit" ] && [ -x "$BIN/convert" ] || { echo "bench-deposit-lammps: build the tools first (make)" >&2; exit 2; }
if ! command -v "$LMP" > /dev/null 2>&1; then
  echo "bench-deposit-lammps: skipped: '$LMP' not found (Debian: apt-get install lammps)"; exit 0
fi
mkdir -p "$OUT"

ours_options=(--n "$N" --distribution gaussian --sigma $SIGMA --r-min $RMIN --r-max $RMAX --r0 $R0 --u0 $U0
  --E $E --nu $NU --gamma $GAMMA --rho $RHO --mu $MU --alpha $ALPHA --theta-crit $THETA --dt $DT
  --footprint $FOOTPRINT --insertion-gap $GAP --lid $LID --feed-fraction "$FEED" --skin $SKIN --max-time "$T_END"
  --rupture lammps --lever-arm lammps --rolling-velocity wang --twisting-prefactor 0.6666666666666666
  --rolling sds --rolling-stiffness "$KROLL" --rolling-friction "$MUROLL" --rolling-damping $BETA_ROLL
  --floor-normal dmt --settling-damping 0 --threads 1 --progress none)  # LAMMPS has no settling damping (so nothing sleeps)

measure() {  # measure PACKING OUT: φ and Z of the bulk by deposit's code, from positions alone
  "$BIN/deposit" --from "$1" --steps 0 --r0 $R0 --threads 1 -q -o "$2"
}
param() { h5dump -a "/parameters/$2" "$1" | sed -n 's/^ *(0): *//p'; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", b - a }'; }

for s in $SEEDS; do
  d=$OUT/seed$s
  mkdir -p "$d"
  if [ "$FRESH" = 1 ] || [ "$FRESH" = ours ] || [ ! -s "$d/ours.measured.h5" ]; then
    echo "seed $s: deposit (N = $N, to t = $T_END s) ..." >&2
    t0=$(date +%s.%N)
    $NICE "$BIN/deposit" "${ours_options[@]}" --seed "$s" -o "$d/ours.h5" 2> "$d/ours.log"
    seconds "$t0" "$(date +%s.%N)" > "$d/ours.seconds"
    measure "$d/ours.h5" "$d/ours.measured.h5"
  fi
  if [ "$FRESH" = 1 ] || [ "$FRESH" = lammps ] || [ ! -s "$d/lammps.measured.h5" ]; then
    echo "seed $s: lmp (1 rank) ..." >&2
    t0=$(date +%s.%N)
    (cd "$d" && $NICE "$LMP" -nocite -screen none -log lammps.log -in "$INPUT" -var seed "$s" -var N "$N" \
       -var sigma $SIGMA -var rmin $RMIN -var rmax $RMAX -var r0 $R0 -var u0 $U0 -var E $E -var nu $NU \
       -var gamma $GAMMA -var rho $RHO -var alpha_e $ALPHA_E -var mu $MU -var theta $THETA \
       -var beta_roll $BETA_ROLL -var types "$TYPES" -var feed "$FEED" -var gap $GAP -var lid $LID -var footprint $FOOTPRINT -var dt $DT \
       -var skin "$(awk -v s=$SKIN -v r=$R0 'BEGIN { print s * r }')" -var t_end "$T_END" -var out final.dump)
    seconds "$t0" "$(date +%s.%N)" > "$d/lammps.seconds"
    "$BIN/convert" "$d/final.dump" --length-unit m -o "$d/lammps.h5"
    measure "$d/lammps.h5" "$d/lammps.measured.h5"
  fi
done

# The table: per seed, then means, SDs (n − 1) and the verdict.
{
  for s in $SEEDS; do
    d=$OUT/seed$s
    printf '%s %s %s %s %s %s %s %s %s\n' "$s" \
      "$(param "$d/ours.measured.h5" phi_bulk)" "$(param "$d/ours.measured.h5" z_bulk)" \
      "$(param "$d/lammps.measured.h5" phi_bulk)" "$(param "$d/lammps.measured.h5" z_bulk)" \
      "$(cat "$d/ours.seconds")" "$(cat "$d/lammps.seconds")" \
      "$(param "$d/ours.h5" simulated_time)" "$(param "$d/ours.measured.h5" bulk_particles)"
  done
} | awk -v n="$N" -v t="$T_END" -v feed="$FEED" '
  { s[NR] = $1; po[NR] = $2; zo[NR] = $3; pl[NR] = $4; zl[NR] = $5; to[NR] = $6; tl[NR] = $7; k = NR }
  function mean(a,   i, m) { m = 0; for (i = 1; i <= k; i++) m += a[i]; return m / k }
  function sd(a,   i, m, v) { if (k < 2) return 0; m = mean(a); v = 0; for (i = 1; i <= k; i++) v += (a[i] - m)^2; return sqrt(v / (k - 1)) }
  function verdict(x, y, sy) { return (sy > 0 && (x - y < 0 ? y - x : x - y) <= 2 * sy) ? "yes" : "NO" }
  END {
    printf "bench-deposit-lammps: N = %d, Gaussian sigma = 0.4, r_p0 = 10 um, U0 = 1 m/s, E = 1e8 Pa, dt = 1e-8 s, feed %s, to t = %s s\n", n, feed, t
    printf "%-6s %10s %10s %10s %10s %10s %10s\n", "seed", "phi ours", "phi lmp", "Z ours", "Z lmp", "s ours", "s lmp"
    for (i = 1; i <= k; i++) printf "%-6s %10.4f %10.4f %10.3f %10.3f %10d %10d\n", s[i], po[i], pl[i], zo[i], zl[i], to[i], tl[i]
    printf "%-6s %10.4f %10.4f %10.3f %10.3f %10d %10d\n", "mean", mean(po), mean(pl), mean(zo), mean(zl), mean(to), mean(tl)
    printf "%-6s %10.4f %10.4f %10.3f %10.3f\n", "SD", sd(po), sd(pl), sd(zo), sd(zl)
    printf "phi: |ours - lmp| = %.4f, 2 SD(lmp) = %.4f: agree %s\n", (mean(po) > mean(pl) ? mean(po) - mean(pl) : mean(pl) - mean(po)), 2 * sd(pl), verdict(mean(po), mean(pl), sd(pl))
    printf "Z:   |ours - lmp| = %.3f, 2 SD(lmp) = %.3f: agree %s\n", (mean(zo) > mean(zl) ? mean(zo) - mean(zl) : mean(zl) - mean(zo)), 2 * sd(zl), verdict(mean(zo), mean(zl), sd(zl))
  }'
