// Truncated normal by rejection.
#include "core/samplers.hpp"
#include "core/error.hpp"
#include <string>

namespace sizetopo {

double TruncatedNormalSampler::operator()(Rng& rng) {
    constexpr int max_tries = 1000000;
    for (int i = 0; i < max_tries; ++i) {
        const double x = mean_ + sd_ * normal_(rng);
        if (x > lo_ && x < hi_) return x;
    }
    usage_error("truncated normal: window (" + std::to_string(lo_) + ", " + std::to_string(hi_) +
                ") rejects essentially every draw");
}

double TruncatedNormalSampler::acceptance_probability() const {
    if (sd_ == 0.0) return (mean_ > lo_ && mean_ < hi_) ? 1.0 : 0.0;
    return normal_cdf((hi_ - mean_) / sd_) - normal_cdf((lo_ - mean_) / sd_);
}

}  // namespace sizetopo
