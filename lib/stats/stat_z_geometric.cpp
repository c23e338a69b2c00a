// Statistic "z_geometric": contacts by the geometric rule d_s < tolerance r_p0, whatever --contact says.
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatZGeometric final : public ParticleStatistic {
public:
    std::string name() const override { return "z_geometric"; }
    std::string description() const override { return "contacts by the geometric rule d_s < tolerance r_p0"; }
    bool integer() const override { return true; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return sum_over_neighbours(ctx.cells, [](auto) { return 1.0; }, [&](auto k) { return ctx.pairs.contact_geometric[k] != 0; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_z_geometric() { return std::make_unique<StatZGeometric>(); }
}  // namespace sizetopo::stats
