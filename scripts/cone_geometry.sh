#!/usr/bin/env bash
# The granocentric model's cone geometry on the DEM cells (docs/notes/2026-12-24-cone-geometry.md):
# for every run ROOT/<dist>/sigma<S>/ad<A>/seed<K>/packing.h5, re-tessellates into OUT (face solid
# angles), re-measures with localstats and prints, per case (mean ± SE over its seeds), the ratios
# to phi_local of phi_cone (the paper's shares), phi_cone_faces (the true faces' shares) and
# phi_cone_occlusion (the occlusion variant), and the true faces' solid angle over their
# proportional share 4 pi Omega_i / Omega_tot by gap, pooled over the study, to OUT/shares.csv.
# Usage: scripts/cone_geometry.sh [ROOT [OUT]]   (BIN=build/bin; runs-n1000 and out/cone-geometry)
# Exit: 0 ok, 2 usage, 3 no runs.
set -euo pipefail
root=${1:-runs-n1000}
out=${2:-out/cone-geometry}
BIN=${BIN:-build/bin}
[ $# -le 2 ] || { echo "usage: scripts/cone_geometry.sh [ROOT [OUT]]" >&2; exit 2; }
runs=$(ls -d "$root"/*/sigma*/ad*/seed* 2>/dev/null | while read -r r; do [ -f "$r/packing.h5" ] && echo "$r"; done || true)
[ -n "$runs" ] || { echo "cone_geometry.sh: no runs with packing.h5 under $root" >&2; exit 3; }
for run in $runs; do
  d=$out/${run#"$root"/}
  mkdir -p "$d"
  [ -s "$d/local.h5" ] && [ "$d/local.h5" -nt "$run/packing.h5" ] && continue
  # shellcheck disable=SC2046  # the stored options are words
  "$BIN/tessellate" "$run/packing.h5" $(cat "$run/tess.args" 2>/dev/null) -o "$d/tess.h5"
  # shellcheck disable=SC2046
  "$BIN/localstats" "$run/packing.h5" "$d/tess.h5" $(cat "$run/local.args" 2>/dev/null) -o "$d/local.h5" 2> "$d/localstats.log"
done
/usr/bin/python3 - "$out" <<'PY'
import glob, os, sys, h5py, numpy as np
out = sys.argv[1]
cases, shares = {}, []
for local in sorted(glob.glob(f'{out}/*/sigma*/ad*/seed*/local.h5')):
    case = os.path.relpath(os.path.dirname(os.path.dirname(local)), out)
    with h5py.File(local) as h, h5py.File(local.replace('local.h5', 'tess.h5')) as t:
        p = h['particles']; inc = p['included'][:].astype(bool); phi = p['phi_local'][:]
        cases.setdefault(case, []).append([np.nanmean(p[k][:][inc] / phi[inc]) for k in ('phi_cone', 'phi_cone_faces', 'phi_cone_occlusion')])
        # per counted face of a bulk cell (localstats' /pairs, in the tess.h5's face order): its
        # true solid angle over the proportional share of Eq. 4's, both scaled to 4 pi over the
        # counted faces as phi_cone_faces and phi_cone do
        pr = h['pairs']; off = pr['offsets'][:]; cell = np.repeat(np.arange(len(off) - 1), np.diff(off))
        om, counted, ds = pr['omega'][:], pr['counted'][:].astype(bool), pr['ds_over_r0'][:]
        sa = t['faces/solid_angle'][:]
        per_cell = lambda v: np.bincount(cell[counted], v[counted], len(off) - 1)[cell]
        ratio = (sa / per_cell(sa)) / (om / per_cell(om))
        keep = inc[cell] & counted
        shares.append(np.column_stack([ds[keep], ratio[keep]]))
print('| case | seeds | φ_cone / φ_local (paper) | φ_cone_faces / φ_local (true shares) | φ_cone_occlusion / φ_local |')
print('|---|---|---|---|---|')
for case, v in cases.items():
    v = np.array(v); m = v.mean(0); se = v.std(0, ddof=1) / np.sqrt(len(v)) if len(v) > 1 else np.full(3, np.nan)
    print(f'| {case} | {len(v)} | ' + ' | '.join(f'{a:.3f}' + (f' ± {b:.3f}' if np.isfinite(b) else '') for a, b in zip(m, se)) + ' |')
s = np.vstack(shares); edges = [-np.inf, 1e-9, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5, np.inf]  # the first: contacts (d_s <= 0, overlaps)
with open(f'{out}/shares.csv', 'w') as f:
    f.write('ds_lo,ds_hi,faces,face_over_proportional_mean,face_over_proportional_sd\n')
    for lo, hi in zip(edges[:-1], edges[1:]):
        x = s[(s[:, 0] >= lo) & (s[:, 0] < hi), 1]
        if len(x): f.write(f'{lo},{hi},{len(x)},{x.mean():.4f},{x.std():.4f}\n')
print(f'\ntrue face solid angle / proportional share, by d_s/r_p0 (all faces of bulk cells): {out}/shares.csv')
print(open(f'{out}/shares.csv').read())
PY
