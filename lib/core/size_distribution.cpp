// Size distributions: parsing, validation, exact CDFs, sampling.
#include "core/size_distribution.hpp"
#include <algorithm>
#include <cmath>
#include <sstream>
#include "core/error.hpp"

namespace sizetopo {

SizeKind parse_size_kind(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
    if (n == "mono" || n == "monodisperse") return SizeKind::mono;
    if (n == "gaussian" || n == "normal" || n == "n") return SizeKind::gaussian;
    if (n == "lognormal" || n == "ln") return SizeKind::lognormal;
    usage_error("unknown size distribution '" + name + "' (expected mono, gaussian or lognormal)");
}

std::string to_string(SizeKind kind) {
    switch (kind) {
        case SizeKind::mono: return "mono";
        case SizeKind::gaussian: return "gaussian";
        case SizeKind::lognormal: return "lognormal";
    }
    return "?";
}

std::string legend_prefix(SizeKind kind) {
    switch (kind) {
        case SizeKind::mono: return "mono";
        case SizeKind::gaussian: return "N";
        case SizeKind::lognormal: return "LN";
    }
    return "?";
}

void SizeDistribution::underlying_normal(double& mu, double& s) const {
    if (kind == SizeKind::lognormal) {
        s = std::sqrt(std::log1p(sigma * sigma));
        mu = -0.5 * s * s;
    } else {
        mu = 1.0;
        s = kind == SizeKind::mono ? 0.0 : sigma;
    }
}

namespace {
// Maps a radius window onto the underlying normal's axis.
double to_axis(const SizeDistribution& d, double x) {
    if (d.kind != SizeKind::lognormal) return x;
    if (x <= 0.0) return -std::numeric_limits<double>::infinity();
    return std::log(x);
}
double untruncated_cdf(const SizeDistribution& d, double x) {
    double mu, s;
    d.underlying_normal(mu, s);
    const double t = to_axis(d, x);
    if (s == 0.0) return t >= mu ? 1.0 : 0.0;
    return normal_cdf((t - mu) / s);
}
}  // namespace

double SizeDistribution::acceptance() const {
    if (kind == SizeKind::mono || sigma == 0.0) return (1.0 > r_min && 1.0 < r_max) ? 1.0 : 0.0;
    return untruncated_cdf(*this, r_max) - untruncated_cdf(*this, r_min);
}

double SizeDistribution::cdf(double x) const {
    if (x <= r_min) return 0.0;
    if (x >= r_max) return 1.0;
    const double lo = untruncated_cdf(*this, r_min);
    const double hi = untruncated_cdf(*this, r_max);
    if (hi <= lo) return x >= 1.0 ? 1.0 : 0.0;
    return std::clamp((untruncated_cdf(*this, x) - lo) / (hi - lo), 0.0, 1.0);
}

void SizeDistribution::validate() const {
    if (!(sigma >= 0.0) || !std::isfinite(sigma))
        usage_error("size distribution: sigma must be a finite number >= 0, got " + std::to_string(sigma));
    if (kind == SizeKind::mono && sigma != 0.0)
        usage_error("size distribution: mono takes sigma = 0, got " + std::to_string(sigma));
    if (!(r_min >= 0.0) || !(r_max > r_min))
        usage_error("size distribution: truncation window must satisfy 0 <= r_min < r_max, got (" +
                    std::to_string(r_min) + ", " + std::to_string(r_max) + ")");
    const double p = acceptance();
    if (p < 0.5)
        usage_error("size distribution: " + describe() + " keeps only " + std::to_string(p) +
                    " of the draws; widen the truncation window or lower sigma");
}

std::string SizeDistribution::describe() const {
    std::ostringstream o;
    o << to_string(kind) << " sigma=" << sigma << " window=(" << r_min << "," << r_max << ")";
    return o.str();
}

SizeSampler::SizeSampler(const SizeDistribution& d) : d_(d), normal_(0, 0, 0, 0) {
    d_.validate();
    d_.underlying_normal(mu_, s_);
    normal_ = TruncatedNormalSampler(mu_, s_, to_axis(d_, d_.r_min), to_axis(d_, d_.r_max));
}

double SizeSampler::operator()(Rng& rng) {
    if (s_ == 0.0) return 1.0;
    const double t = normal_(rng);
    return d_.kind == SizeKind::lognormal ? std::exp(t) : t;
}

}  // namespace sizetopo
