#!/usr/bin/env bash
# Issue 16, item 6: the physics of a deposition that pays only for the spheres that move, against
# one that integrates every sphere at every step (--sleeping off), on real runs: N spheres
# (default 1000), Gaussian sigma = 0.4, the study's deposit options (pipelines/study.mk), seeds
# SEEDS at each Ad of ADS, both modes; each packing through tessellate and localstats. Prints, per
# Ad and mode, the means over seeds of phi_bulk, Z_bulk and <n_b> with their standard errors,
# Welch's t for the difference of the means, and the two-sample KS distance of the pooled
# phi_local distributions beside the KS distances between seeds of one mode (the spread).
# Results are kept in OUT and reused; JOBS runs at once (default 2).
set -euo pipefail
BIN=${BIN:-build/bin}
OUT=${OUT:-build/sleeping-physics}
ADS=${ADS:-"12 0.48"}
SEEDS=${SEEDS:-"1 2 3"}
N=${N:-1000}
JOBS=${JOBS:-2}
OPTS=${OPTS:-"--r-min 0.25 --feed-fraction 0.02 --dt 5e-9"}
mkdir -p "$OUT"
one() {  # ad seed mode
  local dir=$OUT/ad$1/seed$2/$3
  mkdir -p "$dir"
  [ -s "$dir/local.h5" ] && return 0
  local adhesion="--ad $1"; [ "$1" = nonadh ] && adhesion="--gamma 0"
  # shellcheck disable=SC2086
  "$BIN/deposit" --n "$N" --distribution gaussian --sigma 0.4 $adhesion --seed "$2" $OPTS --sleeping "$3" \
    --threads 1 --quiet -o "$dir/packing.h5" 2> "$dir/deposit.log"
  "$BIN/tessellate" "$dir/packing.h5" -o "$dir/tess.h5" 2> "$dir/tess.log"
  "$BIN/localstats" "$dir/packing.h5" "$dir/tess.h5" -o "$dir/local.h5" --allow-unfinished 2> "$dir/local.log" ||
    "$BIN/localstats" "$dir/packing.h5" "$dir/tess.h5" -o "$dir/local.h5" 2> "$dir/local.log"
}
export -f one; export BIN OUT N OPTS
for ad in $ADS; do for s in $SEEDS; do for m in on off; do echo "$ad $s $m"; done; done; done |
  xargs -P "$JOBS" -n 3 bash -c 'one "$0" "$1" "$2"'
/usr/bin/python3 - "$OUT" "$ADS" "$SEEDS" <<'PY'
import sys, h5py, numpy as np, math
out, ads, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
def attr(f, k):
    v = f['parameters'].attrs[k]
    return float(v.decode() if isinstance(v, bytes) else v)
def ks(a, b):
    a, b = np.sort(a), np.sort(b); x = np.concatenate([a, b])
    return np.max(np.abs(np.searchsorted(a, x, 'right') / len(a) - np.searchsorted(b, x, 'right') / len(b)))
print("| Ad | mode | φ_bulk | Z_bulk | ⟨n_b⟩ (bulk) | wall s | particle-steps integrated / released |")
print("|---|---|---|---|---|---|---|")
rows = {}
for ad in ads:
    for m in ("on", "off"):
        phi, z, nb, wall, ratio, pl = [], [], [], [], [], []
        for s in seeds:
            d = f"{out}/ad{ad}/seed{s}/{m}"
            with h5py.File(f"{d}/packing.h5") as f:
                phi.append(attr(f, "phi_bulk")); z.append(attr(f, "z_bulk")); wall.append(attr(f, "wall_time"))
                ratio.append(attr(f, "particle_steps") / attr(f, "released_particle_steps"))
            with h5py.File(f"{d}/local.h5") as f:
                p = f["particles"]
                bulk = p["included"][:] != 0
                nb.append(np.mean(p["n_neighbours"][:][bulk])); pl.append(p["phi_local"][:][bulk])
        rows[(ad, m)] = (phi, z, nb, pl)
        ms = lambda v: f"{np.mean(v):.4f} ± {np.std(v, ddof=1) / math.sqrt(len(v)):.4f}"
        print(f"| {ad} | {m} | {ms(phi)} | {ms(z)} | {ms(nb)} | {np.mean(wall):.0f} | {np.mean(ratio):.3f} |")
print()
print("| Ad | Welch t: φ_bulk | Z_bulk | ⟨n_b⟩ | KS(φ_local) on vs off, pooled | KS between seeds (on; off) |")
print("|---|---|---|---|---|---|")
for ad in ads:
    a, b = rows[(ad, "on")], rows[(ad, "off")]
    def t(x, y):
        se = math.sqrt(np.var(x, ddof=1) / len(x) + np.var(y, ddof=1) / len(y))
        return (np.mean(x) - np.mean(y)) / se if se > 0 else float("nan")
    between = lambda pl: np.mean([ks(pl[i], pl[j]) for i in range(len(pl)) for j in range(i + 1, len(pl))])
    print(f"| {ad} | {t(a[0], b[0]):+.2f} | {t(a[1], b[1]):+.2f} | {t(a[2], b[2]):+.2f} | "
          f"{ks(np.concatenate(a[3]), np.concatenate(b[3])):.3f} | {between(a[3]):.3f}; {between(b[3]):.3f} |")
PY
