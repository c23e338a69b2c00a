// Statistic "z_dem": contacts in the DEM's own list (JKR necks included); only with a contact list.
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatZDem final : public ParticleStatistic {
public:
    std::string name() const override { return "z_dem"; }
    std::string description() const override { return "contacts in the DEM contact list"; }
    bool integer() const override { return true; }
    bool available(const StatsContext& ctx) const override { return ctx.cells.has_dem_contacts; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return sum_over_neighbours(ctx.cells, [](auto) { return 1.0; }, [&](auto k) { return ctx.pairs.contact_dem[k] != 0; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_z_dem() { return std::make_unique<StatZDem>(); }
}  // namespace sizetopo::stats
