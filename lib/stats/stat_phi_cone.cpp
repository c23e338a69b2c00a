// Statistic "phi_cone": the local packing fraction the granocentric model's cone construction
// gives for this cell's own neighbours (Liu et al., arXiv:1805.12391, steps (vi)-(vii): the
// proportional redistribution of 4 pi - Omega_tot and Eqs. 5 and 7), with each counted
// neighbour's actual r_p, d_s and Omega (Eq. 4). Against phi_local it isolates the model's
// geometry from its statistics (docs/notes/2026-12-21-model-gap.md). The same code as the model:
// model::Granocentric::close_cell.
#include <cmath>
#include <limits>
#include <vector>
#include "model/granocentric.hpp"
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatPhiCone final : public ParticleStatistic {
public:
    std::string name() const override { return "phi_cone"; }
    std::string description() const override {
        return "phi of the model's cones (steps vi-vii, Eqs. 5, 7) over the cell's own neighbours; NaN where a cone passes the asymptote";
    }
    std::vector<double> compute(const StatsContext& ctx) const override {
        static const model::Granocentric paper{model::ModelParams{}};  // its redistribution: proportional (the paper)
        const auto& cells = ctx.cells;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::vector<double> out(cells.size(), nan), r_p, d_s, omega;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (cells.status[i] & cell_unbounded) continue;
            r_p.clear(); d_s.clear(); omega.clear();
            for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
                if (!ctx.pairs.counted[k]) continue;
                r_p.push_back(cells.radius[std::size_t(cells.neighbours[k])] / cells.r0);
                d_s.push_back(ctx.pairs.ds_over_r0[k]);
                omega.push_back(ctx.pairs.omega[k]);
            }
            model::Cell c;
            c.r_c = cells.radius[i] / cells.r0;
            c.n_b = int(r_p.size());
            paper.close_cell(c, r_p.data(), d_s.data(), omega.data());
            if (c.valid) out[i] = c.phi_local;
        }
        return out;
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_phi_cone() { return std::make_unique<StatPhiCone>(); }
}  // namespace sizetopo::stats
