// Registry of gap laws (one row per law) and the generic fit driver: sorting, checks, KS distance.
#include <algorithm>
#include <cmath>
#include "core/error.hpp"
#include "fit/distribution_fit.hpp"
#include "fit/special_functions.hpp"

namespace sizetopo::fit {

const std::vector<std::unique_ptr<DistributionLaw>>& distribution_laws() {
    static const std::vector<std::unique_ptr<DistributionLaw>> laws = [] {
        std::vector<std::unique_ptr<DistributionLaw>> v;
        v.push_back(make_rayleigh_law());
        v.push_back(make_uniform_law());
        return v;
    }();
    return laws;
}

const DistributionLaw& distribution_law(const std::string& name) {
    std::string known;
    for (const auto& law : distribution_laws()) {
        if (law->name() == name) return *law;
        known += (known.empty() ? "" : ", ") + law->name();
    }
    usage_error("unknown gap law '" + name + "' (known: " + known + ")");
}

double ks_distance(const std::vector<double>& sorted, const std::function<double(double)>& cdf) {
    const double n = double(sorted.size());
    double d = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double f = cdf(sorted[i]);
        d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
    }
    return d;
}

DistributionFitResult fit_distribution(const DistributionLaw& law, std::vector<double> sample,
                                       double confidence, const std::string& where) {
    if (!(confidence > 0 && confidence < 1)) usage_error("confidence level must lie in (0, 1)");
    if (sample.size() < 2)
        data_error(where, "fitting a " + law.name() + " law needs at least 2 gaps, found " + std::to_string(sample.size()));
    for (double x : sample)
        if (!std::isfinite(x) || x <= 0) data_error(where, "gap sample holds a value <= 0 or non-finite (" + std::to_string(x) + ")");
    std::sort(sample.begin(), sample.end());
    DistributionFitResult r = law.estimate(sample, confidence);
    r.law = law.name();
    r.confidence = confidence;
    r.n = sample.size();
    const double p = r.parameter;
    r.ks_distance = ks_distance(sample, [&](double x) { return law.cdf(x, p); });
    const double root_n = std::sqrt(double(r.n));
    r.ks_pvalue = kolmogorov_survival((root_n + 0.12 + 0.11 / root_n) * r.ks_distance);
    return r;
}

std::vector<DistributionFitResult> fit_all_laws(const std::vector<double>& sample, double confidence,
                                                const std::string& where, std::size_t& best_index) {
    std::vector<DistributionFitResult> results;
    best_index = 0;
    for (const auto& law : distribution_laws()) {
        results.push_back(fit_distribution(*law, sample, confidence, where));
        if (results.back().ks_distance < results[best_index].ks_distance) best_index = results.size() - 1;
    }
    return results;
}

}  // namespace sizetopo::fit
