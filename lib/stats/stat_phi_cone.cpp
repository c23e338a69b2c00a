// Statistic "phi_cone": the local packing fraction the granocentric model's cone construction
// gives for this cell's own neighbours (Liu et al., arXiv:1805.12391, steps (vi)-(vii): the
// proportional redistribution of 4 pi - Omega_tot and Eqs. 5 and 7), with each counted
// neighbour's actual r_p, d_s and Omega (Eq. 4). Against phi_local it isolates the model's
// geometry from its statistics (docs/notes/2026-12-21-model-gap.md). The same code as the model:
// model::Granocentric::close_cell, through stats/model_cones.
#include "stats/model_cones.hpp"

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
        return model_cones(ctx, paper, [&](std::int64_t k) { return ctx.pairs.omega[std::size_t(k)]; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_phi_cone() { return std::make_unique<StatPhiCone>(); }
}  // namespace sizetopo::stats
