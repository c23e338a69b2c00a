// Rayleigh gap law, f(x) = x/s^2 exp(-x^2/(2 s^2)): ML scale with its exact chi-square interval.
#include <cmath>
#include "fit/distribution_fit.hpp"
#include "fit/special_functions.hpp"

namespace sizetopo::fit {
namespace {

class RayleighLaw final : public DistributionLaw {
public:
    std::string name() const override { return "rayleigh"; }
    std::string parameter_name() const override { return "scale"; }
    double cdf(double x, double s) const override { return x <= 0 ? 0.0 : -std::expm1(-x * x / (2 * s * s)); }

    // ML: s^2 = sum x^2 / (2n). Since x^2/s^2 ~ chi2(2) per value, S/s^2 ~ chi2(2n) with S = sum x^2,
    // so s^2 lies in [S/chi2_{2n}(1-a/2), S/chi2_{2n}(a/2)] with probability 1-a (exact).
    DistributionFitResult estimate(const std::vector<double>& sorted, double confidence) const override {
        const double n = double(sorted.size());
        double sum_sq = 0, sum_log = 0;
        for (double x : sorted) { sum_sq += x * x; sum_log += std::log(x); }
        DistributionFitResult r;
        r.parameter = std::sqrt(sum_sq / (2 * n));
        const double alpha = 1 - confidence;
        r.ci_low = std::sqrt(sum_sq / chi_square_quantile(1 - alpha / 2, 2 * n));
        r.ci_high = std::sqrt(sum_sq / chi_square_quantile(alpha / 2, 2 * n));
        const double s2 = r.parameter * r.parameter;
        r.log_likelihood = sum_log - n * std::log(s2) - sum_sq / (2 * s2);
        return r;
    }
};

}  // namespace

std::unique_ptr<DistributionLaw> make_rayleigh_law() { return std::make_unique<RayleighLaw>(); }

}  // namespace sizetopo::fit
