#!/usr/bin/env bash
# Issue 16, item 9, binary collisions: what the time step changes in restitution and sticking
# velocity, for each (Ad, r_p0, U0) of the study, at collide's collision step for the smallest pair
# (min(T_R/20, tau_C/30, 0.05 delta_C/U0), deposit's default before bed_time_step; docs/dem-model.md)
# and at k times it, up to the stability bound min(T_R, tau_C)/5 of that pair as deposit computes
# and records it (dt_stability_bound of a one-sphere deposit of that radius).
# Prints one Markdown table; every number is a collide run with deposit's contact model
# (--rolling-damping 0.5). Usage: scripts/time_step_collide.sh [BIN_DIR]
set -euo pipefail
bin=${1:-build/bin}
collide() { "$bin/collide" --rolling-damping 0.5 "$@" | grep -v '^#' | tail -n +2; }
col() { cut -d, -f"$1"; }   # 2 restitution, 3 tangential restitution, 7 dt
# deposit's stability bound for spheres of radius $1 at speed $2 (the study's material, its defaults)
bound_of() {
  local tmp; tmp=$(mktemp -d)
  "$bin/deposit" --n 1 --r0 "$1" --u0 "$2" --max-steps 1 --quiet -o "$tmp/one.h5" 2> /dev/null || true
  h5dump -a /parameters/dt_stability_bound "$tmp/one.h5" | sed -n 's/^ *(0): *//p'
  rm -rf "$tmp"
}
echo "| Ad | r_p0, U0 | Δt / Δt_default | Δt (ns) | v_s small pair (m/s) | v_s mean pair | v_s mean on floor | e(U0) small | e(U0) mean | e(U0) floor | e_t(U0, 45°) mean |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for c in "12 2e-6 0.5" "2.4 10e-6 0.5" "0.48 12.5e-6 1" "0.48 50e-6 0.5" "0.015 100e-6 2"; do
  set -- $c; ad=$1 r0=$2 u0=$3
  rs=$(awk -v r="$r0" 'BEGIN { print 0.25 * r }')
  dt0=$(collide --r1 "$rs" --r2 "$rs" --v "$u0" | col 7)
  bound=$(bound_of "$rs" "$u0")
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
