// The paper's claims, tested on the data: each a row (claim, the paper's value or words, ours as
// mean ± standard error over runs, a verdict by a stated rule). A re-analysis regenerates them.
#pragma once
#include <array>
#include <string>
#include <vector>
#include "compare/study.hpp"

namespace sizetopo::compare {

/// The paper's own numbers (Liu, Chen, Wu & Li; section "Modified granocentric model"): used by
/// the claims and drawn as reference marks on the figures.
namespace paper {
inline constexpr double omega_nonadhesive_over_pi = 3.2;  ///< <Omega_tot> of jammed non-adhesive packings (after Clusel et al. 2009)
inline constexpr double omega_ad12_over_pi = 2.2;         ///< <Omega_tot> at Ad = 12 (Omega*_tot of its MC example)
inline constexpr double p_c_nonadhesive = 0.41;           ///< after Clusel et al. 2009
inline constexpr double p_c_ad12 = 0.3;                   ///< "around 0.3 for the adhesive particles"; the MC example at Ad = 12
inline constexpr double rayleigh_ad12 = 1.28;             ///< Rayleigh scale of d_s / r_p0 at Ad = 12
}  // namespace paper

/// Literature values the paper's claims are read against (its "adhesive loose packing" and
/// "random loose packing"): drawn on the figures and used by the claims.
namespace literature {
inline constexpr double alp_phi = 0.125;  ///< adhesive loose packing, phi -> 1/8 (Liu et al. 2015, the paper's ref. Liu15)
inline constexpr double alp_z = 2.0;      ///< adhesive loose packing, Z -> 2 (ibid.)
inline constexpr double rlp_phi_lo = 0.536, rlp_phi_hi = 0.555;  ///< random loose packing: Song, Wang & Makse 2008; Onoda & Liniger 1990
inline constexpr double rlp_z = 4.0;      ///< random loose packing of frictional spheres, isostatic Z = 4 (Song, Wang & Makse 2008)
}  // namespace literature

/// Mean and standard error over independent runs (SE = sample SD / sqrt(n); NaN below 2 runs).
/// A case's estimate over its seeds may take its SE from the seeds' scatter pooled over the cases
/// at its Ad (pool_seed_scatter): then `dof` is the pool's and `pool` tags the estimates sharing it.
struct Estimate {
    double mean = NAN, se = NAN;
    int n = 0;
    double dof = NAN;  ///< degrees of freedom of `se`; NaN: n − 1, its own values'
    int pool = -1;     ///< >= 0: the SE comes from the pooled scatter so tagged (one per Ad and quantity)
    double se_dof() const { return std::isfinite(dof) ? dof : double(n - 1); }
};
Estimate across_runs(const std::vector<double>& values);

/// The scatter of one quantity from seed to seed, pooled over cases (ANOVA's within-group
/// variance): s_p² = Σ(n_k − 1) s_k² / Σ(n_k − 1) over the cases with n_k >= 2 seeds, at Σ(n_k − 1)
/// degrees of freedom, and Bartlett's test of the cases' equal variance (NaN with fewer than two
/// such cases or a case without scatter; its chi-square approximation is rough at one or two
/// degrees of freedom per case). With two seeds a case's own SD has one degree of freedom and
/// scatters by a factor of ~30 (χ²₁'s 5–95 % range), so a case whose two seeds happened to agree
/// would otherwise be decided on luck.
struct SeedScatter {
    double sd = NAN, dof = 0, equal_variance_p = NAN;
    int cases = 0;  ///< with two seeds or more
};
SeedScatter pooled_scatter(const std::vector<Estimate>& own);
/// Every estimate gets SE = s_p / √n at the pool's degrees of freedom and the tag `pool` (where
/// the pool has degrees of freedom; the others keep their own). Tags are a study's own: estimates
/// of two studies are never set against each other.
void pool_seed_scatter(std::vector<Estimate*> estimates, int pool);
/// The words a table or caption uses for these SEs.
inline constexpr const char* pooled_se_words = "SE from the seeds' scatter pooled over the cases at each Ad";

/// An SE with the factor of its two-sided 95 % interval, Student's t at its degrees of freedom:
/// with two seeds an SE has one, and 2 SE would cover 70 % of the mean's scatter, not 95 %
/// (t = 12.7; 4.3 at three seeds, 1.96 for many). Unknown (NaN) without an SE.
struct Spread {
    double se = NAN, t = NAN;
    bool known() const { return std::isfinite(se) && std::isfinite(t); }
    double half_width() const { return t * se; }
};
/// Student's t quantile for a two-sided 95 % interval (NaN for dof <= 0).
double t95(double dof);
/// The spread of one estimate (at its SE's degrees of freedom, Estimate::se_dof).
Spread spread_of(const Estimate& e);
/// The spread of the difference of two estimates: √(SE_a² + SE_b²), at the pool's degrees of
/// freedom when both SEs come from one pooled scatter, else with Welch–Satterthwaite's; with one end
/// a single seed without an SE, the other's SE × √(1 + n) (a single seed scatters like one of its
/// n) at its degrees of freedom.
Spread combined(const Estimate& a, const Estimate& b);

enum class Verdict { agrees, partly, differs, holds, fails, undecided, no_data };
std::string verdict_text(Verdict v);

struct Claim {
    std::string claim, paper, ours, rule;
    Verdict verdict = Verdict::no_data;
    double value = NAN, se = NAN, expected = NAN;  ///< numeric claims: ours, its SE, the paper's
    int n = 0;                                     ///< cases (number claims), or what the shape claim counts (cases, pairs, size distributions)
};

/// Verdict of a number against the paper's: agrees when |ours - paper| <= t SE + half a unit of
/// the paper's last printed digit (`rounding`; t of spread_of), and so within `rounding` whatever the SE;
/// undecided beyond it without an SE (no case at its Ad with two seeds); no data without any. (`partly` is a
/// row's: some of its cases agree, some differ.)
Verdict numeric_verdict(const Estimate& ours, double expected, double rounding);

/// rms over the shared size bins (>= `min_count` particles in both) of the difference of two
/// profiles in units of their combined standard error; NaN without shared bins. With
/// `rms_difference`, also the rms of the difference itself over those bins (the quantity's units).
double profile_distance(const Profile& a, const Profile& b, double min_count = 10, double* rms_difference = nullptr);

/// How far a profile bows from straight: a parabola fitted (weights 1/SEM²) through its bins with
/// >= 10 particles, its largest departure from its own chord over their span, |c|(b − a)²/4, over
/// the chord's rise |q(b) − q(a)|: 0 for a line, 8.75 % for r² on bins 0.65–1.35. NaN with fewer than
/// three bins or no rise. Weighted R² hides it (a profile ∝ r² over 0.45–2.15 r_p0 has R² 0.97).
double profile_bow(const Profile& p);

/// Every claim row the data can speak to, in a fixed order.
std::vector<Claim> evaluate_claims(const Study& study);
/// The claims as CSV (claims.csv: one row per claim, with provenance).
io::CsvWriter claims_csv(const Study& study, const std::vector<Claim>& claims);

/// One case's per-run values over its seeds: mean ± SE across seeds.
struct CaseOverSeeds {
    CaseKey key;
    int seeds = 0;
    Estimate omega_over_pi, p_c_pooled, p_c_bernoulli, rayleigh_scale, phi_global, z_mean;
    Estimate cone_paper, cone_faces, cone_occlusion;
};
/// The quantities of CaseOverSeeds, named, in its order.
struct CaseQuantity { const char* name; Estimate CaseOverSeeds::*field; };
inline constexpr std::array<CaseQuantity, 9> case_quantities{{
    {"⟨Ω_tot⟩/π", &CaseOverSeeds::omega_over_pi},        {"p_c pooled", &CaseOverSeeds::p_c_pooled},
    {"p_c Bernoulli", &CaseOverSeeds::p_c_bernoulli},     {"Rayleigh scale/r_p0", &CaseOverSeeds::rayleigh_scale},
    {"φ_global", &CaseOverSeeds::phi_global},             {"⟨Z⟩", &CaseOverSeeds::z_mean},
    {"φ_cone/φ_local, paper's shares", &CaseOverSeeds::cone_paper},
    {"φ_cone/φ_local, true faces' shares", &CaseOverSeeds::cone_faces},
    {"φ_cone/φ_local, occlusion shares", &CaseOverSeeds::cone_occlusion}}};
enum class SeedErrors { pooled_per_ad, own };
/// The study's cases, sorted by key. By default each quantity's SE comes from its seeds' scatter
/// pooled over the cases at the case's Ad (pooled_scatter; cases at one Ad share the pool);
/// `own`: each case's SE over its own seeds (NaN with one seed).
std::vector<CaseOverSeeds> cases_over_seeds(const Study& study, SeedErrors errors = SeedErrors::pooled_per_ad);

}  // namespace sizetopo::compare
