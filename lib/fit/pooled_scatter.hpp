// The scatter of a quantity from run to run, pooled over groups of runs: what a group's standard
// error over its own two or three runs cannot give reliably (docs/notes/2026-12-25-pooled-seed-errors.md).
#pragma once
#include <cmath>
#include <vector>

namespace sizetopo::fit {

/// One group's runs: their number and the sample SD of their values (NaN or n < 2: no scatter of
/// its own, and the group adds nothing to the pool).
struct GroupSpread {
    int n = 0;
    double sd = NAN;
};

/// One-way ANOVA's within-group variance, s_p² = Σ(n_k − 1) s_k² / Σ(n_k − 1), at Σ(n_k − 1) degrees
/// of freedom, with Bartlett's test of the groups' equal variance (Bartlett 1937, Proc. R. Soc. A
/// 160, 268): T = [D ln s_p² − Σ(n_k − 1) ln s_k²] / C, C = 1 + (Σ 1/(n_k − 1) − 1/D) / (3(k − 1)),
/// D = Σ(n_k − 1), χ² at k − 1 degrees of freedom. p is NaN with fewer than two groups with scatter
/// or a group without any (its χ² approximation is rough at one or two degrees of freedom a group).
struct PooledScatter {
    double sd = NAN, dof = 0, equal_variance_p = NAN;
    int groups = 0;  ///< with two runs or more
};
PooledScatter pool_scatter(const std::vector<GroupSpread>& groups);

/// The SE a group's mean counts with beside other groups (the laws in Ad weigh by it, Fig. 5b and
/// 5d draw it): the runs' scatter pooled at its Ad where there is one (a group's own two runs would
/// weigh it by luck), else the group's own SE.
inline double weight_se(double pooled_se, double own_se) { return std::isfinite(pooled_se) ? pooled_se : own_se; }

}  // namespace sizetopo::fit
