#!/usr/bin/env bash
# Issue 16, item 9, binary collisions: what the time step changes in restitution and sticking
# velocity, for each (Ad, r_p0, U0) of the study, at deposit's default step (the approach
# criterion 0.05 delta_C/U0 of the smallest pair, docs/dem-model.md) and at k times it, up to the
# stability bound min(T_R, tau_C)/5 of the smallest pair (lib/deposit/deposition.cpp).
# Prints one Markdown table; every number is a collide run with deposit's contact model
# (--rolling-damping 0.5). Usage: scripts/time_step_collide.sh [BIN_DIR]
set -euo pipefail
bin=${1:-build/bin}
collide() { "$bin/collide" --rolling-damping 0.5 "$@" | grep -v '^#' | tail -n +2; }
col() { cut -d, -f"$1"; }   # 2 restitution, 3 tangential restitution, 7 dt
# Rayleigh time of radius $1 (E 1e8, nu 0.33, rho 2500: the study's material)
rayleigh() { awk -v r="$1" 'BEGIN { G = 1e8 / (2 * 1.33); print 3.14159265358979 * r * sqrt(2500 / G) / (0.1631 * 0.33 + 0.8766) }'; }
echo "| Ad | r_p0, U0 | Δt / Δt_default | Δt (ns) | v_s small pair (m/s) | v_s mean pair | v_s mean on floor | e(U0) small | e(U0) mean | e(U0) floor | e_t(U0, 45°) mean |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for c in "12 2e-6 0.5" "2.4 10e-6 0.5" "0.48 12.5e-6 1" "0.48 50e-6 0.5" "0.015 100e-6 2"; do
  set -- $c; ad=$1 r0=$2 u0=$3
  rs=$(awk -v r="$r0" 'BEGIN { print 0.25 * r }')
  dt0=$(collide --r1 "$rs" --r2 "$rs" --v "$u0" | col 7)
  bound=$(awk -v t="$(rayleigh "$rs")" 'BEGIN { print t / 5 }')  # T_R/5; deposit also bounds by tau_C/5
  for k in 1 3 10 30 100 300 1000; do
    dt=$(awk -v a="$dt0" -v k="$k" 'BEGIN { printf "%.6g", a * k }')
    awk -v d="$dt" -v b="$bound" 'BEGIN { exit !(d <= b) }' || break
    vs_s=$(collide --r1 "$rs" --r2 "$rs" --dt "$dt" --find-sticking-velocity | col 1)
    vs_m=$(collide --r1 "$r0" --r2 "$r0" --dt "$dt" --find-sticking-velocity | col 1)
    vs_w=$(collide --r1 "$r0" --wall --dt "$dt" --find-sticking-velocity | col 1)
    e_s=$(collide --r1 "$rs" --r2 "$rs" --dt "$dt" --v "$u0" | col 2)
    e_m=$(collide --r1 "$r0" --r2 "$r0" --dt "$dt" --v "$u0" | col 2)
    e_w=$(collide --r1 "$r0" --wall --dt "$dt" --v "$u0" | col 2)
    et_m=$(collide --r1 "$r0" --r2 "$r0" --dt "$dt" --v "$u0" --angle 45 | col 3)
    printf '| %s | %s µm, %s m/s | %s | %.3g | %.5g | %.5g | %.5g | %.4f | %.4f | %.4f | %.4f |\n' \
      "$ad" "$(awk -v r="$r0" 'BEGIN { print r * 1e6 }')" "$u0" "$k" "$(awk -v d="$dt" 'BEGIN { print d * 1e9 }')" \
      "$vs_s" "$vs_m" "$vs_w" "$e_s" "$e_m" "$e_w" "$et_m"
  done
done
