// Fast exact samplers for the Monte Carlo hot loop: ziggurat normal and exponential (Marsaglia
// & Tsang, J. Stat. Softw. 5(8), 2000, 256 layers, with independent bits for the layer index as
// Doornik 2005 recommends), and size / Rayleigh samplers built on them. They draw only from
// sizetopo::Rng. They live here as a local stand-in until lib/core offers batch-speed samplers:
// the lib/core polar-method samplers cost 16 ns per lognormal radius, which alone exceeds the
// 3e6 cells/s budget. Tests check them against the exact CDFs (tests/model/test_ziggurat.cpp).
#pragma once
#include <cmath>
#include <cstdint>
#include "core/rng.hpp"
#include "core/size_distribution.hpp"

namespace sizetopo::model {

/// Ziggurat tables of one density: x[0..256] (x[0] the base strip's virtual width, x[1] = r,
/// x[256] = 0), ratio[i] = x[i+1] / x[i], f[i] = density at x[i] (unnormalised).
struct ZigguratTable {
    double x[257], ratio[256], f[257];
};
/// exp(-x^2/2), r = 3.6541528853610088. Filled during static initialisation (do not use the
/// samplers from other static initialisers).
extern const ZigguratTable normal_ziggurat_table;
/// exp(-x), r = 7.69711747013104972.
extern const ZigguratTable exponential_ziggurat_table;

/// Standard normal variate.
double sample_normal_tail_or_wedge(Rng& rng, std::uint64_t bits);
inline double sample_normal_zig(Rng& rng) {
    const ZigguratTable& t = normal_ziggurat_table;
    const std::uint64_t bits = rng();
    const unsigned layer = unsigned(bits & 0xFF);
    const double u = double(bits >> 11) * 0x1.0p-52 - 1.0;  // uniform on [-1, 1), sign included
    if (std::fabs(u) < t.ratio[layer]) return u * t.x[layer];   // inside the rectangle: ~98.8%
    return sample_normal_tail_or_wedge(rng, bits);
}

/// Exp(1) variate.
double sample_exponential_tail_or_wedge(Rng& rng, std::uint64_t bits);
inline double sample_exponential_zig(Rng& rng) {
    const ZigguratTable& t = exponential_ziggurat_table;
    const std::uint64_t bits = rng();
    const unsigned layer = unsigned(bits & 0xFF);
    const double u = double(bits >> 11) * 0x1.0p-53;  // uniform on [0, 1)
    if (u < t.ratio[layer]) return u * t.x[layer];
    return sample_exponential_tail_or_wedge(rng, bits);
}

/// x[i] = exp(x[i]) for i < n: glibc's libmvec 4-wide exp (< 4 ulp) where the CPU has AVX2,
/// std::exp otherwise. Deterministic on a given machine.
void exp_in_place(double* x, std::size_t n);

/// Rayleigh with scale s: s sqrt(2 E), E ~ Exp(1) (same law as core's s sqrt(-2 ln U)).
inline double sample_rayleigh_zig(Rng& rng, double scale) { return scale * std::sqrt(2.0 * sample_exponential_zig(rng)); }

/// The law of core's SizeSampler (same SizeDistribution: moment-matched lognormal, Gaussian,
/// truncation by rejection), drawn with the ziggurat normal.
class FastSizeSampler {
public:
    explicit FastSizeSampler(const SizeDistribution& d);
    double operator()(Rng& rng) {
        if (kind_ == SizeKind::mono) return 1.0;
        for (;;) {
            const double t = mu_ + s_ * sample_normal_zig(rng);
            const double r = kind_ == SizeKind::lognormal ? std::exp(t) : t;
            if (r > r_min_ && r < r_max_) return r;
        }
    }
    /// n radii into `out`, same law: the normals first, then one vectorised exp over the batch
    /// (lognormal), then rejected entries redrawn one by one.
    void fill(Rng& rng, double* out, std::size_t n);
private:
    SizeKind kind_;
    double mu_ = 1, s_ = 0, r_min_ = 0, r_max_ = INFINITY;
};

}  // namespace sizetopo::model
