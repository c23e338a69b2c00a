// Uniform gap law on [0, u] (the paper's Ad <= 0.48 case): ML upper bound with its exact interval.
#include <cmath>
#include <limits>
#include "fit/distribution_fit.hpp"

namespace sizetopo::fit {
namespace {

class UniformLaw final : public DistributionLaw {
public:
    std::string name() const override { return "uniform"; }
    std::string parameter_name() const override { return "upper"; }
    double cdf(double x, double u) const override { return x <= 0 ? 0.0 : (x >= u ? 1.0 : x / u); }

    // ML: u = max x. P(max <= t) = (t/u)^n, so [max, max * alpha^(-1/n)] covers u with
    // probability exactly 1 - alpha (the shortest such interval, since u >= max always).
    DistributionFitResult estimate(const std::vector<double>& sorted, double confidence) const override {
        const double n = double(sorted.size());
        DistributionFitResult r;
        r.parameter = sorted.back();
        r.ci_low = r.parameter;
        r.ci_high = r.parameter * std::pow(1 - confidence, -1.0 / n);
        r.log_likelihood = -n * std::log(r.parameter);
        return r;
    }
};

}  // namespace

std::unique_ptr<DistributionLaw> make_uniform_law() { return std::make_unique<UniformLaw>(); }

}  // namespace sizetopo::fit
