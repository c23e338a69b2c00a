#!/usr/bin/env bash
# A deposition protocol compared on real runs (issue 16, items 6-9): N spheres (default 1000),
# Gaussian sigma = 0.4 truncated at r > 0.25 r_p0, seeds SEEDS, one set of runs per VARIANT
# (label=deposit options, added to BASE); each packing through tessellate and localstats.
# Prints the means over seeds of phi_bulk, Z_bulk and <n_b> with standard errors, the wall time
# and the steps, then for every variant against the first (the reference) Welch's t of each
# difference and the two-sample KS distance of the pooled bulk phi_local beside the mean KS
# distance between seeds of one variant (the spread). Runs are kept in OUT/NAME and reused.
# Usage: scripts/protocol_study.sh NAME 'label=options' 'label=options' ...
#   e.g. scripts/protocol_study.sh dt-ad2.4 'default=--ad 2.4 --r0 10e-6' '3x=--ad 2.4 --r0 10e-6 --dt 3.4e-9'
# Environment: BIN (build/bin), OUT (build/protocol), N (1000), SEEDS ("1 2 3"), JOBS (2),
#   BASE (--distribution gaussian --sigma 0.4 --r-min 0.25 --feed-fraction 0.02).
set -euo pipefail
scripts/deps.sh check analysis || exit 1
BIN=${BIN:-build/bin}
OUT=${OUT:-build/protocol}
SEEDS=${SEEDS:-"1 2 3"}
N=${N:-1000}
JOBS=${JOBS:-2}
BASE=${BASE:-"--distribution gaussian --sigma 0.4 --r-min 0.25 --feed-fraction 0.02"}
name=$1; shift
mkdir -p "$OUT/$name"
: > "$OUT/$name/variants"
for v in "$@"; do echo "$v" >> "$OUT/$name/variants"; done
one() {  # dir seed options...
  set -e
  local dir=$1 seed=$2; shift 2
  mkdir -p "$dir"
  [ -s "$dir/local.h5" ] && return 0
  # shellcheck disable=SC2086
  "$BIN/deposit" --n "$N" $BASE "$@" --seed "$seed" --threads 1 --quiet -o "$dir/packing.h5" 2> "$dir/deposit.log"
  "$BIN/tessellate" "$dir/packing.h5" -o "$dir/tess.h5" 2> "$dir/tess.log"
  "$BIN/localstats" "$dir/packing.h5" "$dir/tess.h5" -o "$dir/local.h5" 2> "$dir/local.log"
}
export -f one; export BIN N BASE
for v in "$@"; do for s in $SEEDS; do
  printf '%s\0%s\0%s\0' "$OUT/$name/${v%%=*}/seed$s" "$s" "${v#*=}"
done; done | xargs -0 -P "$JOBS" -n 3 bash -c 'one "$0" "$1" $2'
/usr/bin/python3 - "$OUT/$name" "$SEEDS" "$@" <<'PY'
import sys, h5py, numpy as np, math
out, seeds, variants = sys.argv[1], sys.argv[2].split(), [v.split("=", 1) for v in sys.argv[3:]]
def attr(f, k):
    v = f["parameters"].attrs[k]
    return v.decode() if isinstance(v, bytes) else v
def ks(a, b):
    a, b = np.sort(a), np.sort(b); x = np.concatenate([a, b])
    return np.max(np.abs(np.searchsorted(a, x, "right") / len(a) - np.searchsorted(b, x, "right") / len(b)))
ms = lambda v: f"{np.mean(v):.4f} ± {np.std(v, ddof=1) / math.sqrt(len(v)):.4f}" if len(v) > 1 else f"{v[0]:.4f}"
print(f"{out}: N = {attr(h5py.File(f'{out}/{variants[0][0]}/seed{seeds[0]}/packing.h5'), 'n')}, seeds {' '.join(seeds)}")
print()
print("| variant | options | Δt (ns) | φ_bulk | Z_bulk | ⟨n_b⟩ (bulk) | steps (M) | wall s | integrated / released |")
print("|---|---|---|---|---|---|---|---|---|")
rows = {}
for label, opts in variants:
    phi, z, nb, wall, steps, ratio, pl, dt = [], [], [], [], [], [], [], []
    for s in seeds:
        d = f"{out}/{label}/seed{s}"
        with h5py.File(f"{d}/packing.h5") as f:
            phi.append(attr(f, "phi_bulk")); z.append(attr(f, "z_bulk")); wall.append(attr(f, "wall_time"))
            steps.append(attr(f, "steps")); dt.append(attr(f, "dt_used"))
            ratio.append(attr(f, "particle_steps") / attr(f, "released_particle_steps"))
            if not attr(f, "at_rest"): print(f"warning: {d}/packing.h5 is not at rest")
        with h5py.File(f"{d}/local.h5") as f:
            p = f["particles"]; bulk = p["included"][:] != 0
            nb.append(np.mean(p["n_neighbours"][:][bulk])); pl.append(p["phi_local"][:][bulk])
    rows[label] = (phi, z, nb, pl)
    print(f"| {label} | `{opts}` | {np.mean(dt) * 1e9:.3g} | {ms(phi)} | {ms(z)} | {ms(nb)} | "
          f"{np.mean(steps) / 1e6:.2f} | {np.mean(wall):.0f} | {np.mean(ratio):.3f} |")
if len(seeds) < 2: sys.exit()
print()
ref = variants[0][0]
print(f"| variant against {ref} | Welch t: φ_bulk | Z_bulk | ⟨n_b⟩ | KS(φ_local), pooled | KS between seeds (variant; {ref}) |")
print("|---|---|---|---|---|---|")
def t(x, y):
    se = math.sqrt(np.var(x, ddof=1) / len(x) + np.var(y, ddof=1) / len(y))
    return (np.mean(x) - np.mean(y)) / se if se > 0 else float("nan")
between = lambda pl: np.mean([ks(pl[i], pl[j]) for i in range(len(pl)) for j in range(i + 1, len(pl))])
b = rows[ref]
for label, _ in variants[1:]:
    a = rows[label]
    print(f"| {label} | {t(a[0], b[0]):+.2f} | {t(a[1], b[1]):+.2f} | {t(a[2], b[2]):+.2f} | "
          f"{ks(np.concatenate(a[3]), np.concatenate(b[3])):.3f} | {between(a[3]):.3f}; {between(b[3]):.3f} |")
PY
