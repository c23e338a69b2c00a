// Statistic "phi_local": local packing fraction (4/3) pi r_p^3 / V_c (paper, Results, Fig. 2 top).
#include <cmath>
#include <limits>
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatPhiLocal final : public ParticleStatistic {
public:
    std::string name() const override { return "phi_local"; }
    std::string description() const override { return "local packing fraction 4 pi r^3 / (3 V_c); NaN for unbounded cells"; }
    std::string profile_key() const override { return "phi"; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        constexpr double four_thirds_pi = 4.18879020478639098462;
        std::vector<double> out(ctx.cells.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
            const double r = ctx.cells.radius[i], v = ctx.cells.cell_volume[i];
            out[i] = (ctx.cells.status[i] & cell_unbounded) || !(v > 0) ? std::numeric_limits<double>::quiet_NaN()
                                                                        : four_thirds_pi * r * r * r / v;
        }
        return out;
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_phi_local() { return std::make_unique<StatPhiLocal>(); }
}  // namespace sizetopo::stats
