#!/usr/bin/env bash
# `make bench-deposit-study`: one deposition per adhesion number of the study (N = 5000, Gaussian
# sigma = 0.4, the study's options from pipelines/study.mk via scripts/study_args.sh), to rest, on
# THREADS threads (default "2 1"). For each run: wall time, steps, the particle-steps deposit
# integrated, the particle-steps an integrate-everything code needs for the same protocol (sum over
# the steps of the spheres released), and that code's time at LAMMPS's rate on a settled bed of
# the same size, measured in the same run (bench/lammps/deposit_lattice.in through bench/deposit's
# lattice; skipped without `lmp`). ADS, N, SEED and THREADS change the set; results are kept in OUT
# and reused. FROM=ROOT takes a run of the study tree ROOT (make paper: runs) instead of running it
# again when ROOT/gaussian/sigma0.4/ad<A>/seed<SEED>/packing.h5 exists with N spheres: its wall time
# is the one it recorded, on the threads it recorded (marked "from ROOT").
set -euo pipefail
BIN=${BIN:-build/bin}
BUILD=${BUILD:-build}
OUT=${OUT:-$BUILD/bench-deposit-study}
ADS=${ADS:-"12 2.4 0.48 0.015 nonadh"}
THREADS=${THREADS:-"2 1"}
N=${N:-5000}
SEED=${SEED:-1}
mkdir -p "$OUT"
# a / b of two numbers in any notation h5dump prints (bc reads no exponents).
div() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.6g", a / b }'; }

# LAMMPS's particle-steps/s on a settled adhesive bed of N spheres (one rank, then two).
declare -A lammps_rate
if command -v lmp > /dev/null 2>&1 && [ -x "$BUILD/bench/deposit" ]; then
  "$BUILD/bench/deposit" --lammps-rate-only="$N" --lammps-input=bench/lammps/deposit_lattice.in > "$OUT/lammps_rate.txt" 2>&1 || true
  for cores in 1 2; do
    lammps_rate[$cores]=$(sed -n "s/^lammps $cores core(s): \([0-9.e+]*\) particle-steps\/s.*/\1/p" "$OUT/lammps_rate.txt" | tail -1)
  done
fi

printf '%-7s %-7s %9s %11s %13s %13s %8s %10s %9s %s\n' Ad threads wall_s steps integrated released ratio LAMMPS_s speedup "phi Z at_rest"
for ad in $ADS; do
  args=$(scripts/study_args.sh deposit "x/gaussian/sigma0.4/ad$ad/seed$SEED" "$N" "${STUDY_DEPOSIT_OPTS:-}" "${STUDY_PAIRS:-}")
  for threads in $THREADS; do
    out=$OUT/ad${ad}_t$threads.h5
    log=$OUT/ad${ad}_t$threads.log
    attr() { h5dump -a "/parameters/$1" "$out" 2>/dev/null | sed -n 's/^ *(0): *"\{0,1\}\([^"]*\)"\{0,1\}$/\1/p' | head -1; }
    from=${FROM:+$FROM/gaussian/sigma0.4/ad$ad/seed$SEED/packing.h5}
    if [ -n "$from" ] && [ -s "$from" ] && [ "$(out=$from attr n)" = "$N" ] &&
       [ "$(h5dump -a /parameters/provenance/00_deposit/command_line "$from" 2>/dev/null | grep -o -- '--threads [0-9]*' | tail -1 | cut -d' ' -f2)" = "$threads" ]; then
      out=$from; wall=$(attr wall_time); note="from $FROM"
    elif [ -s "$out" ]; then
      wall=$(attr wall_time); note="kept"
    else
      start=$(date +%s.%N)
      # shellcheck disable=SC2086
      "$BIN/deposit" $args --threads "$threads" -o "$out" 2> "$log"
      end=$(date +%s.%N)
      wall=$(echo "$end - $start" | bc); note=
    fi
    steps=$(attr steps); integrated=$(attr particle_steps); released=$(attr released_particle_steps)
    phi=$(attr phi_bulk); z=$(attr z_bulk); rest=$(attr at_rest)
    rate=${lammps_rate[$threads]:-}
    if [ -n "$rate" ]; then
      lammps_s=$(div "$released" "$rate"); speedup=$(div "$lammps_s" "$wall")
    else
      lammps_s=nan; speedup=nan
    fi
    printf '%-7s %-7s %9.1f %11.4g %13.4g %13.4g %8.1f %10.4g %9.1f %s %s %s\n' "$ad" "$threads" "$wall" "$steps" \
      "$integrated" "$released" "$(div "$released" "$integrated")" "$lammps_s" "$speedup" "$phi" "$z" "$rest $note"
  done
done
