// Maximum-likelihood fits of one-parameter gap laws (Rayleigh, uniform, ...) with exact
// confidence intervals and Kolmogorov-Smirnov distances; one file per law plus one registry row.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sizetopo::fit {

/// The result of fitting one law to a sample.
struct DistributionFitResult {
    std::string law;          ///< registry name, e.g. "rayleigh"
    double parameter = 0;     ///< maximum-likelihood estimate (Rayleigh scale, uniform upper bound)
    double ci_low = 0;        ///< confidence interval of `parameter` at the requested level
    double ci_high = 0;
    double confidence = 0;    ///< the level, e.g. 0.95
    double ks_distance = 0;   ///< sup |F_n - F| against the fitted law
    double ks_pvalue = 0;     ///< asymptotic Kolmogorov p-value; optimistic because the parameter is fitted (Lilliefors)
    double log_likelihood = 0;
    std::size_t n = 0;
};

/// A one-parameter law on x >= 0. Implementations live in fit_<law>.cpp and register in
/// distribution_registry.cpp.
class DistributionLaw {
public:
    virtual ~DistributionLaw() = default;
    virtual std::string name() const = 0;
    /// What the parameter is, for documentation and CSV headers (e.g. "scale", "upper").
    virtual std::string parameter_name() const = 0;
    /// CDF of the law with parameter `p` at x.
    virtual double cdf(double x, double p) const = 0;
    /// Maximum-likelihood estimate, its confidence interval at `confidence`, and the log-likelihood,
    /// from a sample sorted ascending with every value > 0 and at least 2 values.
    virtual DistributionFitResult estimate(const std::vector<double>& sorted, double confidence) const = 0;
};

/// Kolmogorov-Smirnov distance of a sorted sample against a CDF.
double ks_distance(const std::vector<double>& sorted, const std::function<double(double)>& cdf);

/// Fits `law` to `sample` (any order; sorted internally): estimate, interval, KS distance and p-value.
/// Throws a data error naming `where` if the sample has fewer than 2 values or a value <= 0 or non-finite.
DistributionFitResult fit_distribution(const DistributionLaw& law, std::vector<double> sample,
                                       double confidence, const std::string& where);

/// The registered laws, in registry order.
const std::vector<std::unique_ptr<DistributionLaw>>& distribution_laws();
/// The law called `name`; a usage error listing the known names otherwise.
const DistributionLaw& distribution_law(const std::string& name);

/// Fits every registered law and returns them in registry order; `best_index` receives the index
/// of the smallest KS distance (the chosen law; ties go to the earlier registry row).
std::vector<DistributionFitResult> fit_all_laws(const std::vector<double>& sample, double confidence,
                                                const std::string& where, std::size_t& best_index);

// Factories, one per law file (registered in distribution_registry.cpp).
std::unique_ptr<DistributionLaw> make_rayleigh_law();
std::unique_ptr<DistributionLaw> make_uniform_law();

}  // namespace sizetopo::fit
