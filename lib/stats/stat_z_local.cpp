// Statistic "z_local": local coordination number, neighbours in contact by the chosen criterion
// (paper, Results: "the distance between the two particles [is] smaller than the sum of their radii").
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatZLocal final : public ParticleStatistic {
public:
    std::string name() const override { return "z_local"; }
    std::string description() const override { return "contacts among the neighbours (--contact criterion)"; }
    std::string profile_key() const override { return "z"; }
    bool integer() const override { return true; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return sum_over_neighbours(ctx.cells, [](auto) { return 1.0; }, [&](auto k) { return ctx.pairs.in_contact[k] != 0; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_z_local() { return std::make_unique<StatZLocal>(); }
}  // namespace sizetopo::stats
