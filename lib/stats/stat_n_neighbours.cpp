// Statistic "n_neighbours": navigation-map neighbours n_b, cells sharing a face (paper Fig. 3),
// after the face-area threshold if one is set.
#include "stats/stat.hpp"

namespace sizetopo::stats {
namespace {
class StatNeighbours final : public ParticleStatistic {
public:
    std::string name() const override { return "n_neighbours"; }
    std::string description() const override { return "navigation-map neighbours n_b (faces above the area threshold)"; }
    std::string profile_key() const override { return "nb"; }
    bool integer() const override { return true; }
    std::vector<double> compute(const StatsContext& ctx) const override {
        return sum_over_neighbours(ctx.cells, [](auto) { return 1.0; }, [&](auto k) { return ctx.pairs.counted[k] != 0; });
    }
};
}  // namespace
std::unique_ptr<ParticleStatistic> make_stat_n_neighbours() { return std::make_unique<StatNeighbours>(); }
}  // namespace sizetopo::stats
