// Statistic "omega_tot": total solid angle of the neighbours, sum of Eq. 4 over the counted
// neighbours with each pair's actual d_s (paper Fig. 5a, the model's Omega_tot).
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatOmegaTot final : public ParticleStatistic {
public:
    std::string name() const override { return "omega_tot"; }
    std::string description() const override { return "sum of the neighbours' solid angles, Eq. 4 with actual d_s"; }
    std::string unit() const override { return "sr"; }
    std::string profile_key() const override { return "omega_tot"; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return sum_over_neighbours(ctx.cells, [&](auto k) { return ctx.pairs.omega[k]; },
                                   [&](auto k) { return ctx.pairs.counted[k] != 0; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_omega_tot() { return std::make_unique<StatOmegaTot>(); }
}  // namespace sizetopo::stats
