// The paper's claims, tested on the data: each a row (claim, the paper's value or words, ours as
// mean ± standard error over runs, a verdict by a stated rule). A re-analysis regenerates them.
#pragma once
#include <array>
#include <string>
#include <vector>
#include "compare/seed_statistics.hpp"
#include "compare/study.hpp"
#include "model/presets.hpp"

namespace sizetopo::compare {

/// The paper's own numbers, used by the claims and drawn as reference marks on the figures: the
/// ones granocentric-mc's presets hold.
namespace paper = model::paper_values;

/// Literature values the paper's claims are read against (its "adhesive loose packing" and
/// "random loose packing"): drawn on the figures and used by the claims.
namespace literature {
inline constexpr double alp_phi = 0.125;  ///< adhesive loose packing, phi -> 1/8 (Liu et al. 2015, the paper's ref. Liu15)
inline constexpr double alp_z = 2.0;      ///< adhesive loose packing, Z -> 2 (ibid.)
inline constexpr double rlp_phi_lo = 0.536, rlp_phi_hi = 0.555;  ///< random loose packing: Song, Wang & Makse 2008; Onoda & Liniger 1990
inline constexpr double rlp_z = 4.0;      ///< random loose packing of frictional spheres, isostatic Z = 4 (Song, Wang & Makse 2008)
}  // namespace literature

enum class Verdict { agrees, partly, differs, holds, fails, undecided, no_data };
std::string verdict_text(Verdict v);

struct Claim {
    std::string claim, paper, ours, rule;
    Verdict verdict = Verdict::no_data;
    double value = NAN, se = NAN, expected = NAN;  ///< numeric claims: ours, its SE, the paper's
    int n = 0;                                     ///< cases (number claims), or what the shape claim counts (cases, pairs, size distributions)
    bool of_model = false;                         ///< a claim of the model against the DEM (not of the packings themselves)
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
