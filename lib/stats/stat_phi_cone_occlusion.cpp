// Statistic "phi_cone_occlusion": phi_cone with the occlusion variant of step (vi) in place of the
// paper's proportional shares (docs/model.md, "The occlusion variant"): the model's cones over
// the cell's own counted neighbours, each cap shadowed by the nearer neighbours' caps. Against
// phi_local it tests the variant's geometry alone, as phi_cone tests the paper's.
#include "stats/model_cones.hpp"

namespace sizetopo::stats {
namespace {
class StatPhiConeOcclusion final : public ParticleStatistic {
public:
    std::string name() const override { return "phi_cone_occlusion"; }
    std::string description() const override {
        return "phi of the model's cones over the cell's own neighbours with the occlusion redistribution (docs/model.md)";
    }
    std::vector<double> compute(const StatsContext& ctx) const override {
        static const model::Granocentric occlusion{[] {
            model::ModelParams p;
            p.redistribution = model::Redistribution::occlusion;
            return p;
        }()};
        return model_cones(ctx, occlusion, [&](std::int64_t k) { return ctx.pairs.omega[std::size_t(k)]; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_phi_cone_occlusion() { return std::make_unique<StatPhiConeOcclusion>(); }
}  // namespace sizetopo::stats
