// Statistics over a case's seeds (seed_statistics.hpp).
#include "compare/seed_statistics.hpp"
#include <algorithm>
#include "compare/study.hpp"
#include "fit/special_functions.hpp"

namespace sizetopo::compare {

Estimate across_runs(const std::vector<double>& values) {
    Estimate e;
    std::vector<double> v;
    for (double x : values) if (std::isfinite(x)) v.push_back(x);
    e.n = int(v.size());
    if (v.empty()) return e;
    e.mean = mean_of(v);
    if (v.size() >= 2) {
        double ss = 0;
        for (double x : v) ss += (x - e.mean) * (x - e.mean);
        e.se = std::sqrt(ss / double(v.size() - 1) / double(v.size()));
    }
    return e;
}

SeedScatter pooled_scatter(const std::vector<Estimate>& own) {
    std::vector<fit::GroupSpread> spreads;
    for (const Estimate& e : own)
        if (e.n >= 2 && std::isfinite(e.se)) spreads.push_back({e.n, e.se * std::sqrt(double(e.n))});  // SE = s_k/√n_k
    return fit::pool_scatter(spreads);
}

void pool_seed_scatter(std::vector<Estimate*> estimates, int pool) {
    std::vector<Estimate> own;
    for (const Estimate* e : estimates) own.push_back(*e);
    const SeedScatter p = pooled_scatter(own);
    if (p.dof == 0) return;
    for (Estimate* e : estimates) {
        if (e->n == 0) continue;
        e->se = p.sd / std::sqrt(double(e->n));
        e->dof = p.dof;
        e->pool = pool;
    }
}

double t95(double dof) { return dof > 0 ? fit::students_t_quantile(0.975, dof) : NAN; }

Spread spread_of(const Estimate& e) { return {e.se, t95(e.se_dof())}; }

Spread combined(const Estimate& a, const Estimate& b) {
    const bool ka = std::isfinite(a.se) && a.se_dof() > 0, kb = std::isfinite(b.se) && b.se_dof() > 0;
    if (ka && kb) {
        const double va = a.se * a.se, vb = b.se * b.se;
        // one pooled scatter: the difference's SE is s_p √(1/n_a + 1/n_b) at the pool's degrees of freedom
        if (a.pool >= 0 && a.pool == b.pool) return {std::sqrt(va + vb), t95(a.se_dof())};
        // Welch–Satterthwaite: dof = (va + vb)² / (va²/dof_a + vb²/dof_b), v = SE²
        const double den = va * va / a.se_dof() + vb * vb / b.se_dof();
        const double dof = den > 0 ? (va + vb) * (va + vb) / den : a.se_dof() + b.se_dof();
        return {std::sqrt(va + vb), t95(dof)};
    }
    // One end a single seed without an SE (no case at its Ad has two): its value scatters like one
    // seed of the other end, SD = SE·√n, so the difference has SE·√(1 + n), at the known end's
    // degrees of freedom.
    if (ka) return {a.se * std::sqrt(1.0 + (b.n == 1 ? a.n : 0)), t95(a.se_dof())};
    if (kb) return {b.se * std::sqrt(1.0 + (a.n == 1 ? b.n : 0)), t95(b.se_dof())};
    return {};
}

}  // namespace sizetopo::compare
