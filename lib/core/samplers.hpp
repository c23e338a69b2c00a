// Our own samplers (the standard library's distributions differ between implementations, so
// golden files would not survive a toolchain change): uniform, normal, truncated normal,
// moment-matched lognormal, Rayleigh.
#pragma once
#include <cmath>
#include <limits>
#include "core/rng.hpp"

namespace sizetopo {

/// Uniform on [lo, hi).
inline double sample_uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

/// Standard normal by the Marsaglia polar method (exact; uses both variates of each accepted pair).
class NormalSampler {
public:
    double operator()(Rng& rng) {
        if (has_spare_) { has_spare_ = false; return spare_; }
        double u, v, s;
        do {
            u = 2.0 * rng.uniform() - 1.0;
            v = 2.0 * rng.uniform() - 1.0;
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * f;
        has_spare_ = true;
        return u * f;
    }
    void reset() { has_spare_ = false; }
private:
    double spare_ = 0.0;
    bool has_spare_ = false;
};

/// Normal(mean, sd) truncated to (lo, hi) by rejection. The caller must make sure the window
/// holds a reasonable probability mass (see acceptance_probability()); rejection stops after
/// `max_tries` and throws, so a window in the far tail never hangs.
class TruncatedNormalSampler {
public:
    TruncatedNormalSampler(double mean, double sd, double lo, double hi) : mean_(mean), sd_(sd), lo_(lo), hi_(hi) {}
    double operator()(Rng& rng);
    /// Probability that an untruncated draw falls inside (lo, hi).
    double acceptance_probability() const;
private:
    NormalSampler normal_;
    double mean_, sd_, lo_, hi_;
};

/// Rayleigh with scale s: x = s sqrt(-2 ln U), U in (0, 1]. Mean s sqrt(pi/2).
inline double sample_rayleigh(Rng& rng, double scale) { return scale * std::sqrt(-2.0 * std::log(rng.uniform_pos())); }

/// Standard normal CDF.
inline double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace sizetopo
