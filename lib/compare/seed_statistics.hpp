// Statistics over a case's seeds: a mean and its standard error, the seeds' scatter pooled over
// the cases at one Ad, and the Student's t spread of one estimate or of the difference of two.
// The claims (claims.hpp) and the report's tables and figures all use these.
#pragma once
#include <cmath>
#include <vector>
#include "fit/pooled_scatter.hpp"

namespace sizetopo::compare {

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

/// The scatter of one quantity from seed to seed, pooled over cases (fit::pool_scatter: s_p² =
/// Σ(n_k − 1) s_k² / Σ(n_k − 1), with Bartlett's p) from each case's own estimate over its seeds.
/// With two seeds a case's own SD has one degree of freedom and scatters by a factor of ~30
/// (χ²₁'s 5–95 % range), so a case whose two seeds happened to agree would otherwise be decided
/// on luck.
using SeedScatter = fit::PooledScatter;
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

}  // namespace sizetopo::compare
