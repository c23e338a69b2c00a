// Run-to-run scatter pooled over groups (pooled_scatter.hpp).
#include "fit/pooled_scatter.hpp"
#include <algorithm>
#include "fit/special_functions.hpp"

namespace sizetopo::fit {

PooledScatter pool_scatter(const std::vector<GroupSpread>& groups) {
    PooledScatter p;
    double ss = 0, inverse_dof = 0, log_terms = 0;
    bool any_zero = false;
    for (const GroupSpread& g : groups) {
        if (g.n < 2 || !std::isfinite(g.sd)) continue;
        const double var = g.sd * g.sd;
        ++p.groups;
        p.dof += g.n - 1;
        ss += (g.n - 1) * var;
        inverse_dof += 1.0 / (g.n - 1);
        if (var > 0) log_terms += (g.n - 1) * std::log(var);
        else any_zero = true;
    }
    if (p.dof == 0) return p;
    const double pooled = ss / p.dof;
    p.sd = std::sqrt(pooled);
    if (p.groups >= 2 && !any_zero && pooled > 0) {
        const double k1 = p.groups - 1;
        const double t = (p.dof * std::log(pooled) - log_terms) / (1 + (inverse_dof - 1 / p.dof) / (3 * k1));
        p.equal_variance_p = chi_square_survival(std::max(t, 0.0), k1);  // (t < 0 only by rounding)
    }
    return p;
}

}  // namespace sizetopo::fit
