// Statistic "id": the particle's id from the packing (so rows can be joined back).
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatId final : public ParticleStatistic {
public:
    std::string name() const override { return "id"; }
    std::string description() const override { return "particle id from the packing"; }
    bool integer() const override { return true; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return std::vector<double>(ctx.cells.id.begin(), ctx.cells.id.end());
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_id() { return std::make_unique<StatId>(); }
}  // namespace sizetopo::stats
