#!/usr/bin/python3
"""Measures each ingredient of the modified granocentric model on DEM cells (local.h5 from
localstats) and compares it with what the model assumes (docs/model.md, steps (i)-(vii));
then tabulates compare's distances for the model runs scripts/model_gap.sh made.

Usage: model_gap.py OUT CASE_DIR... > model_gap.md
  CASE_DIR holds local.h5 (with phi_cone), case.txt ("<name> <distribution> <sigma> <ad> <run dir>")
  and, per model variant V, agreement_V.csv (compare -o) and mc_V.h5.
Writes the Markdown tables to stdout and OUT/ingredients.csv, OUT/omega_by_r.csv.
Lengths in r_p0, solid angles in units of pi where the column says so.
"""
import glob
import math
import os
import sys

import h5py
import numpy as np

PI = math.pi
# The model variants scripts/model_gap.sh runs, in table order: the paper's Ad = 12 values, the
# fitted ones (fitparams: Omega*, Bernoulli p_c at z_min 2, Rayleigh MLE), then one ingredient
# changed at a time: z_min 0 with the pooled p_c, z_min 1, the DEM's own d_s histogram, the
# n_b-weighted neighbour sizes (--neighbour-bias K), and their combinations.
ORDER = ["paper", "fitted", "fitted-zmin0-pooled", "fitted-zmin1", "fitted-hist", "fitted-bias", "fitted-bias-hist",
         "fitted-bias-hist-zmin0-pooled", "fitted-bias-hist-zmin1", "fitted-bias-hist-zmin1-equal"]


def solid_angle(rc, rp, ds):  # only for the shuffled-gap check; the data's own Omega is localstats'
    D = rc + rp + ds
    return 2 * PI * rp * rp / (D * (D + np.sqrt((D - rp) * (D + rp))))


def sem(x):
    return float(np.std(x, ddof=1) / math.sqrt(len(x))) if len(x) > 1 else float("nan")


def ks_rayleigh(x, scale):
    x = np.sort(x)
    n = len(x)
    cdf = 1 - np.exp(-x * x / (2 * scale * scale))
    return float(max(np.max(np.arange(1, n + 1) / n - cdf), np.max(cdf - np.arange(n) / n)))


def linear_fit(x, y):
    """OLS y = a + b x: a, b, SE of b."""
    A = np.vstack([np.ones_like(x), x]).T
    coef, res, *_ = np.linalg.lstsq(A, y, rcond=None)
    resid = y - A @ coef
    s2 = resid @ resid / (len(x) - 2)
    cov = s2 * np.linalg.inv(A.T @ A)
    return float(coef[0]), float(coef[1]), float(math.sqrt(cov[1, 1]))


def model_sd(mc, name):
    """Mean and SD of a quantity from its PDF in mc.h5 (/pdf/NAME: edges+density or value+probability)."""
    g = mc["pdf"][name]
    if "edges" in g:
        e = g["edges"][:]
        m = 0.5 * (e[1:] + e[:-1])
        p = g["density"][:] * np.diff(e)
    else:
        m = g["value"][:]
        p = g["probability"][:]
    p = p / p.sum()
    mu = float((m * p).sum())
    return mu, float(math.sqrt(max(0.0, ((m - mu) ** 2 * p).sum()))), m, p


def cone_volumes(rc, rp, ds, omega):
    """Eq. 7 per cone as lib/model/geometry.hpp's capped_cone_volume writes it (inf past the
    asymptote). A copy for this analysis only; ray_shares() checks it against localstats' phi_cone."""
    D = rc + rp + ds
    w = omega / (2 * PI)
    a, b = ds + 2 * rc, ds + 2 * rp
    den = b - D * w
    safe = np.where(den > 0, den, 1.0)
    return np.where(den > 0, PI * a ** 3 * b * w * (b + den) / (24 * safe ** 2), np.inf)


def ray_shares(run_dir, local, every=2, rays=6000):
    """The true solid-angle share of each navigation-map face, by casting `rays` directions
    (a Fibonacci sphere) from the centre of every `every`-th bulk cell: along a direction u at
    angle theta to neighbour j, the sheet between the two spheres is at
    rho_j = (2 r_c + d_s)(2 r_p + d_s) / (2 [D cos theta - (r_c - r_p)]) (docs/model.md, (vii),
    the corrected Eq. 6), the cell boundary at min_j rho_j, and the cell volume is the integral of
    rho^3 / 3 over the sphere. Returns per-cell ratios to the tessellated V_c of: that ray volume
    (a check of tessellate and of the sheet), the proportional cones (what phi_cone measures) and
    cones with the true shares; and corr(Omega_i, true share) per cell."""
    with h5py.File(os.path.join(run_dir, "packing.h5"), "r") as pk:
        L = pk["particles/all/box/edges"][:]
    with h5py.File(os.path.join(run_dir, "tess.h5"), "r") as th:
        X, R = th["cells/position"][:], th["cells/radius"][:]
        off, nbr, sh = th["cells/neighbour_offsets"][:], th["cells/neighbours"][:], th["cells/image_shift"][:]
        V = th["cells/volume"][:]
    r0 = local["r0"]
    k = np.arange(rays) + 0.5
    ct = 1 - 2 * k / rays
    st = np.sqrt(1 - ct * ct)
    ph = PI * (1 + 5 ** 0.5) * k
    U = np.stack([st * np.cos(ph), st * np.sin(ph), ct], 1)
    rows = []
    for i in np.where(local["included"])[0][::every]:
        s = slice(off[i], off[i + 1])
        j = nbr[s]
        E = X[j] + sh[s] * L - X[i]
        Dm = np.linalg.norm(E, axis=1)
        rc, rp = R[i] / r0, R[j] / r0
        D = Dm / r0
        d = D - rc - rp
        den = 2 * (D * (U @ (E / Dm[:, None]).T) - (rc - rp))
        rho = np.where(den > 0, (2 * rc + d) * (2 * rp + d) / np.where(den > 0, den, 1.0), np.inf)
        share = np.bincount(rho.argmin(1), minlength=len(j)) * 4 * PI / rays
        v_ray = (rho.min(1) ** 3 / 3).sum() * 4 * PI / rays
        om = local["omega"][s]
        v_prop = cone_volumes(rc, rp, d, 4 * PI * om / om.sum()).sum()
        v_true = cone_volumes(rc, rp, d, share).sum()
        vt = V[i] / r0 ** 3
        phi_cone = local["phi_cone"][i]
        if np.isfinite(phi_cone) and abs((4 / 3) * PI * rc ** 3 / v_prop - phi_cone) > 1e-6 * phi_cone:
            sys.exit(f"model_gap.py: the Eq. 7 copy disagrees with localstats' phi_cone in cell {i} of {run_dir}")
        rows.append((v_ray / vt, v_prop / vt, v_true / vt, np.corrcoef(om, share)[0, 1]))
    return np.array(rows)


def measure(case_dir):
    name, dist, sigma, ad, run_dir = open(os.path.join(case_dir, "case.txt")).read().split()
    with h5py.File(os.path.join(case_dir, "local.h5"), "r") as h:
        P, Q = h["particles"], h["pairs"]
        inc = P["included"][:].astype(bool)
        r = P["r_over_r0"][:]
        nb = P["n_neighbours"][:].astype(float)
        z = P["z_local"][:].astype(float)
        om = P["omega_tot"][:]
        phi = P["phi_local"][:]
        phic = P["phi_cone"][:]
        vol = P["cell_volume"][:]
        rad = P["radius"][:]
        off = Q["offsets"][:]
        nbr = Q["neighbours"][:]
        ds = Q["ds_over_r0"][:]
        ct = Q["in_contact"][:].astype(bool)
        cnt = Q["counted"][:].astype(bool)
        omp = Q["omega"][:]
    own = np.repeat(np.arange(len(r)), np.diff(off))
    m = inc[own] & cnt
    rc, rp, c, d, o = r[own[m]], r[nbr[m]], ct[m], ds[m], omp[m]
    ri, nbi, zi, omi = r[inc], nb[inc], z[inc], om[inc]
    out = {"case": name, "distribution": dist, "sigma": float(sigma), "ad": ad, "n_bulk": int(inc.sum()),
           "n_pairs": int(m.sum())}

    # (i) independence of the neighbours' radii, and their size bias
    out["corr_rc_rp"] = float(np.corrcoef(rc, rp)[0, 1])
    out["rp_mean_neighbours"] = float(rp.mean())
    out["rp_mean_neighbours_sem"] = sem(rp)
    out["r_mean_population"] = float(r.mean())
    a, b, b_se = linear_fit(ri, nbi)
    out["nb_fit_a"], out["nb_fit_b"], out["nb_fit_b_sem"] = a, b, b_se
    K = b / (a + b)  # n_b(r) = n_b(1) (1 + K (r - 1))
    out["neighbour_bias_K"] = float(K)
    w = np.clip(1 + K * (r - 1), 0, None)  # every particle can be a neighbour
    out["rp_mean_predicted_by_K"] = float((r * w).sum() / w.sum())
    # (ii) contacts: per neighbour probability against r_p and r_c (the model: flat p_c)
    q = np.quantile(rp, [0, 1 / 3, 2 / 3, 1])
    out["pc_by_rp_tercile"] = [float(c[(rp >= lo) & (rp <= hi)].mean()) for lo, hi in zip(q[:-1], q[1:])]
    q = np.quantile(ri, [0, 1 / 3, 2 / 3, 1])
    out["z_over_nb_by_rc_tercile"] = [float(zi[(ri >= lo) & (ri <= hi)].sum() / nbi[(ri >= lo) & (ri <= hi)].sum())
                                      for lo, hi in zip(q[:-1], q[1:])]
    out["p_c_pooled"] = float(zi.sum() / nbi.sum())
    out["p_c_bernoulli"] = float((zi.mean() - 2) / (nbi.mean() - 2))
    # Var(Z | n_b) against the binomials of the two readings
    pb, pp = out["p_c_bernoulli"], out["p_c_pooled"]
    out["var_z_given_nb_zmin2"] = float(((zi - 2 - pb * (nbi - 2)) ** 2).mean())
    out["binom_var_zmin2"] = float(((nbi - 2) * pb * (1 - pb)).mean())
    out["var_z_given_nb_zmin0"] = float(((zi - pp * nbi) ** 2).mean())
    out["binom_var_zmin0"] = float((nbi * pp * (1 - pp)).mean())
    p1 = float((zi.mean() - 1) / (nbi.mean() - 1))
    out["p_c_zmin1"] = p1
    out["var_z_given_nb_zmin1"] = float(((zi - 1 - p1 * (nbi - 1)) ** 2).mean())
    out["binom_var_zmin1"] = float(((nbi - 1) * p1 * (1 - p1)).mean())
    # the z_min = 2 rule
    for k in range(3):
        out[f"frac_z{k}"] = float((zi == k).mean())
    out["frac_z_ge3"] = float((zi >= 3).mean())
    # (iii) the gap law of the non-contacts
    dn, rcn, rpn = d[~c], rc[~c], rp[~c]
    S = math.sqrt((dn ** 2).mean() / 2)  # Rayleigh maximum likelihood
    out["ds_mean"], out["ds_rayleigh_mle"] = float(dn.mean()), S
    out["ds_ks_rayleigh_mle"], out["ds_ks_rayleigh_1.28"] = ks_rayleigh(dn, S), ks_rayleigh(dn, 1.28)
    out["ds_p_below_0.1"], out["ds_rayleigh_p_below_0.1"] = float((dn < 0.1).mean()), 1 - math.exp(-0.01 / (2 * S * S))
    out["corr_ds_rp"], out["corr_ds_rc"] = float(np.corrcoef(dn, rpn)[0, 1]), float(np.corrcoef(dn, rcn)[0, 1])
    q = np.quantile(rpn, [0, 1 / 3, 2 / 3, 1])
    out["ds_mean_by_rp_tercile"] = [float(dn[(rpn >= lo) & (rpn <= hi)].mean()) for lo, hi in zip(q[:-1], q[1:])]
    rng = np.random.default_rng(1)  # gaps shuffled across pairs: the joint law with independent gaps
    out["omega_noncontact_mean"] = float(o[~c].mean())
    out["omega_noncontact_shuffled_ds"] = float(solid_angle(rcn, rpn, rng.permutation(dn)).mean())
    # (iv)-(v) Omega_tot against r (the model: Omega* constant)
    a0, b0, b0_se = linear_fit(ri, omi / PI)
    out["omega_over_pi_mean"], out["omega_over_pi_sd"] = float(omi.mean() / PI), float(omi.std(ddof=1) / PI)
    out["omega_slope_over_pi"], out["omega_slope_over_pi_sem"] = b0, b0_se
    bins = []
    q = np.quantile(ri, np.linspace(0, 1, 6))
    for lo, hi in zip(q[:-1], q[1:]):
        s = (ri >= lo) & (ri <= hi)
        bins.append((float(ri[s].mean()), float(omi[s].mean() / PI), sem(omi[s] / PI), float(omi[s].std(ddof=1) / PI),
                     int(s.sum())))
    out["omega_by_r"] = bins
    # (vi)-(vii) the cone geometry on the cell's own neighbours
    ok = inc & np.isfinite(phic)
    out["cone_valid"] = float(ok.sum() / inc.sum())
    out["phi_local_mean"], out["phi_cone_mean"] = float(phi[ok].mean()), float(phic[ok].mean())
    ratio = phic[ok] / phi[ok]
    out["cone_ratio_mean"], out["cone_ratio_sd"] = float(ratio.mean()), float(ratio.std(ddof=1))
    out["cone_corr"] = float(np.corrcoef(phic[ok], phi[ok])[0, 1])
    vp = (4 / 3) * PI * rad[ok] ** 3
    r0 = float(np.median(rad / r))
    out["phi_global_dem"] = float(vp.sum() / vol[ok].sum())
    out["phi_global_cone"] = float(((4 / 3) * PI * r[ok] ** 3).sum() / ((4 / 3) * PI * r[ok] ** 3 / phic[ok]).sum())
    q = np.quantile(r[ok], [0, 1 / 3, 2 / 3, 1])
    out["cone_ratio_by_r_tercile"] = [float(ratio[(r[ok] >= lo) & (r[ok] <= hi)].mean()) for lo, hi in zip(q[:-1], q[1:])]
    # the geometry split: true face shares by ray casting
    rs = ray_shares(run_dir, {"r0": float(np.median(rad / r)), "included": inc, "omega": omp, "phi_cone": phic})
    fin = np.isfinite(rs[:, 2])
    out["ray_cells"] = int(len(rs))
    out["v_ray_over_v_tess"], out["v_ray_over_v_tess_maxdev"] = float(rs[:, 0].mean()), float(np.abs(rs[:, 0] - 1).max())
    out["v_prop_over_v_tess"] = float(rs[:, 1].mean())
    out["v_trueshare_over_v_tess"], out["trueshare_valid"] = float(rs[fin, 2].mean()), float(fin.mean())
    out["corr_omega_trueshare"] = float(np.nanmean(rs[:, 3]))
    # the model runs: their Omega_tot spread and Z law
    out["models"] = {}
    found = [os.path.basename(f)[len("agreement_"):-4] for f in glob.glob(os.path.join(case_dir, "agreement_*.csv"))]
    for v in [v for v in ORDER if v in found] + sorted(v for v in found if v not in ORDER):
        f = os.path.join(case_dir, f"agreement_{v}.csv")
        rows = [l for l in open(f) if not l.startswith("#")]
        hdr, val = rows[0].strip().split(","), rows[1].strip().split(",")
        row = dict(zip(hdr, val))
        with h5py.File(os.path.join(case_dir, f"mc_{v}.h5"), "r") as mc:
            row["omega_sd_over_pi"] = model_sd(mc, "omega_tot")[1] / PI
            _, _, zv, zp = model_sd(mc, "z")
            row["frac_z0"], row["frac_z1"] = float(zp[zv == 0].sum()), float(zp[zv == 1].sum())
            row["frac_z2"] = float(zp[zv == 2].sum())
        out["models"][v] = row
    return out


def f(x, d=3):
    return f"{x:.{d}f}"


def main():
    outdir, cases = sys.argv[1], sys.argv[2:]
    res = [measure(c) for c in cases]
    P = print
    P("## 1. Neighbour radii: independent draws from P(r)?\n")
    P("| case | corr(r_c, r_p) | ⟨r_p⟩ of neighbours | ⟨r⟩ of particles | n_b(r) = a + b r | K = b/(a+b) | ⟨r_p⟩ predicted by (1 + K(r−1)) P(r) |")
    P("|---|---|---|---|---|---|---|")
    for o in res:
        P(f"| {o['case']} | {f(o['corr_rc_rp'])} | {f(o['rp_mean_neighbours'])} ± {f(o['rp_mean_neighbours_sem'])} | "
          f"{f(o['r_mean_population'])} | {f(o['nb_fit_a'],2)} + {f(o['nb_fit_b'],2)} r | {f(o['neighbour_bias_K'])} | "
          f"{f(o['rp_mean_predicted_by_K'])} |")
    P("\n## 2. Contacts: a constant p_c per neighbour, z_min = 2 forced?\n")
    P("Var(Z∣n_b) is the mean squared residual of Z about z_min + p_c (n_b − z_min) in the DEM, against the "
      "binomial variance (n_b − z_min) p_c (1 − p_c) the model gives, for z_min = 2, 1, 0 with p_c = "
      "(⟨Z⟩ − z_min)/(⟨n_b⟩ − z_min).\n")
    P("| case | P(contact) by r_p tercile | Z/n_b by r_c tercile | p_c: pooled (z_min 0) / z_min 1 / Bernoulli (z_min 2) | "
      "Var(Z∣n_b) DEM : binomial, z_min 2 | z_min 1 | z_min 0 | Z = 0 / 1 / 2 / ≥3 (DEM) |")
    P("|---|---|---|---|---|---|---|---|")
    for o in res:
        P(f"| {o['case']} | {' / '.join(f(x) for x in o['pc_by_rp_tercile'])} | "
          f"{' / '.join(f(x) for x in o['z_over_nb_by_rc_tercile'])} | {f(o['p_c_pooled'])} / {f(o['p_c_zmin1'])} / "
          f"{f(o['p_c_bernoulli'])} | {f(o['var_z_given_nb_zmin2'],2)} : {f(o['binom_var_zmin2'],2)} | "
          f"{f(o['var_z_given_nb_zmin1'],2)} : {f(o['binom_var_zmin1'],2)} | {f(o['var_z_given_nb_zmin0'],2)} : {f(o['binom_var_zmin0'],2)} | "
          f"{f(o['frac_z0'])} / {f(o['frac_z1'])} / {f(o['frac_z2'])} / {f(o['frac_z_ge3'])} |")
    P("\n## 3. Ω_tot against r: a constant Ω*?\n")
    P("| case | ⟨Ω_tot⟩/π | SD/π (DEM) | SD/π (model, fitted) | slope dΩ/dr /π ± SE | ⟨Ω_tot⟩/π in r quintiles (⟨r⟩: mean ± SE) |")
    P("|---|---|---|---|---|---|")
    for o in res:
        sd_model = o["models"].get("fitted", {}).get("omega_sd_over_pi", float("nan"))
        bins = "; ".join(f"{f(b[0],2)}: {f(b[1])} ± {f(b[2])}" for b in o["omega_by_r"])
        P(f"| {o['case']} | {f(o['omega_over_pi_mean'])} | {f(o['omega_over_pi_sd'])} | {f(sd_model)} | "
          f"{f(o['omega_slope_over_pi'])} ± {f(o['omega_slope_over_pi_sem'])} | {bins} |")
    P("\n## 4. The gap law of the non-contacts\n")
    P("| case | ⟨d_s⟩ | Rayleigh MLE scale | KS vs Rayleigh(MLE) | KS vs Rayleigh(1.28) | P(d_s < 0.1): DEM / Rayleigh(MLE) | "
      "corr(d_s, r_p) | ⟨d_s⟩ by r_p tercile | ⟨Ω⟩ non-contact: DEM / gaps shuffled |")
    P("|---|---|---|---|---|---|---|---|---|")
    for o in res:
        P(f"| {o['case']} | {f(o['ds_mean'])} | {f(o['ds_rayleigh_mle'])} | {f(o['ds_ks_rayleigh_mle'])} | "
          f"{f(o['ds_ks_rayleigh_1.28'])} | {f(o['ds_p_below_0.1'],4)} / {f(o['ds_rayleigh_p_below_0.1'],4)} | "
          f"{f(o['corr_ds_rp'])} | {' / '.join(f(x) for x in o['ds_mean_by_rp_tercile'])} | "
          f"{f(o['omega_noncontact_mean'],4)} / {f(o['omega_noncontact_shuffled_ds'],4)} |")
    P("\n## 5. The cone geometry on the DEM cells' own neighbours (phi_cone against phi_local)\n")
    P("| case | valid | ⟨φ_local⟩ | ⟨φ_cone⟩ | ⟨φ_cone/φ_local⟩ ± SD | by r tercile | corr | φ_global DEM / cones |")
    P("|---|---|---|---|---|---|---|---|")
    for o in res:
        P(f"| {o['case']} | {f(o['cone_valid'])} | {f(o['phi_local_mean'],4)} | {f(o['phi_cone_mean'],4)} | "
          f"{f(o['cone_ratio_mean'])} ± {f(o['cone_ratio_sd'])} | {' / '.join(f(x) for x in o['cone_ratio_by_r_tercile'])} | "
          f"{f(o['cone_corr'])} | {f(o['phi_global_dem'],4)} / {f(o['phi_global_cone'],4)} |")
    P("\nThe split of the geometry (every 2nd bulk cell, 6000 rays each): V_c by ray casting the sheets of Eq. 6 "
      "(corrected) against tessellate's V_c; the model's proportional cones (Ω'_i = 4πΩ_i/Ω_tot) and cones given "
      "each face's true solid-angle share, against V_c.\n")
    P("| case | cells | V_ray/V_c (max \\|dev\\|) | V_cones,proportional/V_c | V_cones,true shares/V_c | corr(Ω_i, true share) |")
    P("|---|---|---|---|---|---|")
    for o in res:
        P(f"| {o['case']} | {o['ray_cells']} | {f(o['v_ray_over_v_tess'],4)} ({o['v_ray_over_v_tess_maxdev']:.1e}) | "
          f"{f(o['v_prop_over_v_tess'])} | {f(o['v_trueshare_over_v_tess'])} | {f(o['corr_omega_trueshare'])} |")
    P("\n## 6. Model runs against the DEM (compare's distances)\n")
    P("Profile errors are RMS over the size bins of (model − DEM)/SE_DEM.\n")
    P("| case | model | KS φ | KS n_b | KS Z | prof. φ | prof. Z | prof. n_b | ⟨n_b⟩ model / DEM | ⟨Z⟩ model / DEM | "
      "φ_global model / DEM | P(Z=0), P(Z=1) model / DEM |")
    P("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for o in res:
        for v, row in o["models"].items():
            g = lambda k: float(row[k])
            P(f"| {o['case']} | {v} | {f(g('ks_phi'))} | {f(g('ks_nb'))} | {f(g('ks_z'))} | {f(g('profile_rms_z_phi'),1)} | "
              f"{f(g('profile_rms_z_z'),1)} | {f(g('profile_rms_z_nb'),1)} | {f(g('nb_mean_model'),2)} / {f(g('nb_mean_dem'),2)} | "
              f"{f(g('z_mean_model'),2)} / {f(g('z_mean_dem'),2)} | {f(g('phi_global_model'))} / {f(g('phi_global_dem'))} | "
              f"{f(row['frac_z0'])}, {f(row['frac_z1'])} / {f(o['frac_z0'])}, {f(o['frac_z1'])} |")
    scalar = [k for k, v in res[0].items() if isinstance(v, (int, float, str))]
    with open(os.path.join(outdir, "ingredients.csv.tmp"), "w") as fo:
        fo.write("# model_gap.py: one row per DEM case; lengths in r_p0, *_over_pi in units of pi\n")
        fo.write(",".join(scalar) + "\n")
        for o in res:
            fo.write(",".join(str(o[k]) for k in scalar) + "\n")
    os.replace(os.path.join(outdir, "ingredients.csv.tmp"), os.path.join(outdir, "ingredients.csv"))
    with open(os.path.join(outdir, "omega_by_r.csv.tmp"), "w") as fo:
        fo.write("case,r_mean,omega_tot_over_pi_mean,omega_tot_over_pi_sem,omega_tot_over_pi_sd,count\n")
        for o in res:
            for b in o["omega_by_r"]:
                fo.write(o["case"] + "," + ",".join(str(x) for x in b) + "\n")
    os.replace(os.path.join(outdir, "omega_by_r.csv.tmp"), os.path.join(outdir, "omega_by_r.csv"))


if __name__ == "__main__":
    main()
