// The size law of a cell's potential neighbours (step (i)). The paper draws them from the
// particle size law P(r) itself; with `neighbour_bias` K > 0 they are drawn instead from the
// neighbour-number-weighted law
//   P_nb(r) = w(r) P(r) / <w>,   w(r) = max(0, 1 + K (r - 1)),
// the law of the particle at the other end of a randomly chosen neighbour pair when n_b(r) is
// linear, n_b(r) = n_b(1) (1 + K (r - 1)) (each particle of size r is the neighbour of n_b(r)
// others; docs/notes/2026-12-21-model-gap.md measures this bias on the DEM cells).
#include <algorithm>
#include <cmath>
#include <string>
#include "core/error.hpp"
#include "model/granocentric.hpp"

namespace sizetopo::model {

namespace {
// The x with cdf(x) = u, by bisection on [lo, hi] (cdf non-decreasing).
double quantile_of(const SizeDistribution& d, double u, double lo, double hi) {
    for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (d.cdf(mid) < u ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

SizeDistribution neighbour_size_distribution(const SizeDistribution& parent, double bias) {
    if (!(bias >= 0.0) || !std::isfinite(bias))
        usage_error("--neighbour-bias: must be a finite number >= 0, got " + std::to_string(bias));
    if (bias == 0.0 || parent.single_size()) return parent;
    // The support, cut at the 1e-10 tails: [q_lo, q_hi].
    double hi = std::isfinite(parent.r_max) ? parent.r_max : 2.0;
    while (!std::isfinite(parent.r_max) && parent.cdf(hi) < 1.0 - 1e-10 && hi < 1e6) hi *= 2.0;
    const double q_lo = quantile_of(parent, 1e-10, parent.r_min, hi);
    const double q_hi = quantile_of(parent, 1.0 - 1e-10, parent.r_min, hi);
    // Narrow classes of equal width, each weighted by w at its middle times its mass under P.
    constexpr int classes = 4096;
    SizeDistribution out;
    out.kind = SizeKind::table;
    out.classes.reserve(classes);
    double total = 0, m1 = 0, m2 = 0, f_lo = parent.cdf(q_lo);
    for (int k = 0; k < classes; ++k) {
        const double lo = q_lo + (q_hi - q_lo) * k / classes, up = q_lo + (q_hi - q_lo) * (k + 1) / classes;
        const double f_up = parent.cdf(up), mid = 0.5 * (lo + up);
        const double w = std::max(0.0, 1.0 + bias * (mid - 1.0)) * (f_up - f_lo);
        f_lo = f_up;
        if (w > 0 && lo > 0) out.classes.push_back({lo, up, w});
        total += w;
        m1 += w * mid;
        m2 += w * mid * mid;
    }
    if (!(total > 0)) usage_error("--neighbour-bias: the weight 1 + K (r - 1) vanishes on the whole size distribution");
    for (auto& c : out.classes) c.w /= total;
    m1 /= total;
    m2 /= total;
    out.sigma = std::sqrt(std::max(0.0, m2 - m1 * m1));  // the weighted law's own spread (informative)
    out.table_source = "neighbour-bias " + std::to_string(bias) + " of " + parent.describe();
    return out;
}

}  // namespace sizetopo::model
