// Particle size distributions in units of the mean radius r_p0: mono, Gaussian, lognormal,
// with sigma the relative standard deviation and optional truncation bounds.
#pragma once
#include <limits>
#include <string>
#include "core/rng.hpp"
#include "core/samplers.hpp"

namespace sizetopo {

enum class SizeKind { mono, gaussian, lognormal };

/// Parses "mono" | "gaussian" | "lognormal" (also "normal", "N", "LN"); throws a usage error otherwise.
SizeKind parse_size_kind(const std::string& name);
std::string to_string(SizeKind kind);
/// The paper's legend prefix: "N" for Gaussian, "LN" for lognormal, "mono".
std::string legend_prefix(SizeKind kind);

/// r / r_p0 drawn from `kind` with mean 1 and standard deviation `sigma` before truncation,
/// then truncated to the open window (r_min, r_max) by rejection.
///   gaussian:  r ~ N(1, sigma^2)                          [paper, Methodology]
///   lognormal: ln r ~ N(mu, s^2), s^2 = ln(1 + sigma^2), mu = -s^2/2   (moment-matched:
///              mean 1, sd sigma; ../shared/references/granocentric.md §3 (i))
/// Default window (0, inf): only non-positive Gaussian radii are rejected (granocentric.md §5,
/// item 6), which shifts the mean by +0.007 at sigma = 0.4.
struct SizeDistribution {
    SizeKind kind = SizeKind::mono;
    double sigma = 0.0;
    double r_min = 0.0;
    double r_max = std::numeric_limits<double>::infinity();

    /// Throws a usage error for sigma < 0, r_min >= r_max, r_min < 0, a window that rejects
    /// more than half of the draws, or sigma > 0 with kind mono.
    void validate() const;
    /// CDF of the truncated distribution at x (x in units of r_p0).
    double cdf(double x) const;
    /// Probability that an untruncated draw lands inside the window.
    double acceptance() const;
    /// The normal behind the distribution, before truncation: r ~ N(mu, s^2) (Gaussian; mono:
    /// s = 0) or ln r ~ N(mu, s^2) (lognormal, moment-matched: s^2 = ln(1 + sigma^2), mu = -s^2/2).
    void underlying_normal(double& mu, double& s) const;
    /// One-line description, e.g. "lognormal sigma=0.4 window=(0,inf)".
    std::string describe() const;
};

/// Draws r / r_p0 from a SizeDistribution. One sampler per random stream (it caches a normal variate).
class SizeSampler {
public:
    explicit SizeSampler(const SizeDistribution& d);
    double operator()(Rng& rng);
private:
    SizeDistribution d_;
    double mu_ = 0.0, s_ = 0.0;  // parameters of the underlying normal (of r or of ln r)
    TruncatedNormalSampler normal_;
};

}  // namespace sizetopo
