// Statistic "r_over_r0": normalised radius r = r_p / r_p0, the paper's abscissa (Figs. 2, 3).
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatRadius final : public ParticleStatistic {
public:
    std::string name() const override { return "r_over_r0"; }
    std::string description() const override { return "normalised radius r_p / r_p0"; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        std::vector<double> out;
        for (double r : ctx.cells.radius) out.push_back(r / ctx.cells.r0);
        return out;
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_r_over_r0() { return std::make_unique<StatRadius>(); }
}  // namespace sizetopo::stats
