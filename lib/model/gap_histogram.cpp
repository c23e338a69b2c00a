// Empirical gap law: a piecewise-constant density over histogram bins (a measured d_s PDF with
// the contact peak removed, as `localstats` writes it), sampled by its exact inverse CDF.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include "core/error.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {
namespace {
class HistogramGap final : public GapLaw {
public:
    HistogramGap(std::vector<double> edges, std::vector<double> weights, std::string source)
        : edges_(std::move(edges)), source_(std::move(source)) {
        cumulative_.resize(weights.size() + 1, 0.0);
        std::partial_sum(weights.begin(), weights.end(), cumulative_.begin() + 1);
        const double total = cumulative_.back();
        for (double& c : cumulative_) c /= total;
        cumulative_.back() = 1.0;
        mean_ = 0;
        for (std::size_t i = 0; i < weights.size(); ++i)
            mean_ += (cumulative_[i + 1] - cumulative_[i]) * 0.5 * (edges_[i] + edges_[i + 1]);
    }
    double sample(Rng& rng) const override { return quantile(rng.uniform()); }
    double quantile(double u) const override {
        // Inverse of the piecewise-linear CDF: u picks the bin and the place inside it.
        const auto it = std::upper_bound(cumulative_.begin() + 1, cumulative_.end(), u);
        const std::size_t i = std::min<std::size_t>(it - cumulative_.begin() - 1, cumulative_.size() - 2);
        const double p = cumulative_[i + 1] - cumulative_[i];
        const double t = p > 0 ? std::min(1.0, (u - cumulative_[i]) / p) : 0.0;
        return edges_[i] + t * (edges_[i + 1] - edges_[i]);
    }
    double cdf(double x) const override {
        if (x <= edges_.front()) return 0.0;
        if (x >= edges_.back()) return 1.0;
        const std::size_t i = std::upper_bound(edges_.begin(), edges_.end(), x) - edges_.begin() - 1;
        const double t = (x - edges_[i]) / (edges_[i + 1] - edges_[i]);
        return cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    }
    double mean() const override { return mean_; }
    std::string spec() const override { return "hist:" + source_; }
private:
    std::vector<double> edges_, cumulative_;
    std::string source_;
    double mean_ = 0;
};
}  // namespace

std::unique_ptr<GapLaw> make_histogram_gap(std::vector<double> edges, std::vector<double> weights,
                                           const std::string& source) {
    if (weights.empty() || edges.size() != weights.size() + 1)
        data_error(source, "a gap histogram needs n >= 1 bins and n + 1 edges, got " + std::to_string(weights.size()) +
                               " bins and " + std::to_string(edges.size()) + " edges");
    if (!(edges.front() >= 0.0))
        data_error(source, "gap histogram edges must be >= 0 (d_s / r_p0), got " + std::to_string(edges.front()));
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
        if (!(edges[i + 1] > edges[i]) || !std::isfinite(edges[i + 1]))
            data_error(source, "gap histogram bins must be finite and strictly increasing (bin " + std::to_string(i) + ")");
    double total = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
            data_error(source, "gap histogram weight of bin " + std::to_string(i) + " must be finite and >= 0");
        total += weights[i];
    }
    if (!(total > 0.0)) data_error(source, "gap histogram is empty (all weights are zero)");
    return std::make_unique<HistogramGap>(std::move(edges), std::move(weights), source);
}

}  // namespace sizetopo::model
