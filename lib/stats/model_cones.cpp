#include "stats/model_cones.hpp"
#include <limits>

namespace sizetopo::stats {

std::vector<double> model_cones(const StatsContext& ctx, const model::Granocentric& model,
                                const std::function<double(std::int64_t)>& omega_of) {
    const auto& cells = ctx.cells;
    std::vector<double> out(cells.size(), std::numeric_limits<double>::quiet_NaN()), r_p, d_s, omega;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells.status[i] & cell_unbounded) continue;
        r_p.clear(); d_s.clear(); omega.clear();
        for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
            if (!ctx.pairs.counted[std::size_t(k)]) continue;
            r_p.push_back(cells.radius[std::size_t(cells.neighbours[std::size_t(k)])] / cells.r0);
            d_s.push_back(ctx.pairs.ds_over_r0[std::size_t(k)]);
            omega.push_back(omega_of(k));
        }
        model::Cell c;
        c.r_c = cells.radius[i] / cells.r0;
        c.n_b = int(r_p.size());
        model.close_cell(c, r_p.data(), d_s.data(), omega.data());
        if (c.valid) out[i] = c.phi_local;
    }
    return out;
}

}  // namespace sizetopo::stats
