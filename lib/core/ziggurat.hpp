// Fast exact samplers for Monte Carlo hot loops: ziggurat normal and exponential (Marsaglia &
// Tsang, J. Stat. Softw. 5(8), 2000, 256 layers, with independent bits for the layer index as
// Doornik 2005 recommends), and size / Rayleigh samplers built on them, one at a time or in
// vectorised batches. They draw only from sizetopo::Rng and LaneRng; the same numbers on every
// CPU. Beside the polar-method samplers (samplers.hpp: simple, 16 ns per lognormal radius) for
// the granocentric Monte Carlo's budget of a few ns per radius. Tests check them against the
// exact CDFs (tests/core/test_samplers.cpp).
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include "core/lane_rng.hpp"
#include "core/rng.hpp"
#include "core/size_distribution.hpp"
#include "core/vector_math.hpp"

namespace sizetopo {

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

/// Standard normal variate. One 64-bit draw: bits 0-7 pick the layer, bits 12-63 the uniform
/// on [-1, 1) (sign included), the same mapping as the batch fill below.
double sample_normal_tail_or_wedge(Rng& rng, std::uint64_t bits);
inline double sample_normal_zig(Rng& rng) {
    const ZigguratTable& t = normal_ziggurat_table;
    const std::uint64_t bits = rng();
    const unsigned layer = unsigned(bits & 0xFF);
    const double u = symmetric_uniform_from_bits(bits);
    if (std::fabs(u) < t.ratio[layer]) return u * t.x[layer];   // inside the rectangle: ~98.8%
    return sample_normal_tail_or_wedge(rng, bits);
}

/// z[i] = standard normal variates for i < n (n a multiple of LaneRng::lanes): the random bits
/// from `lanes`, the rectangle test for all of them at once (vectorised, core/simd.hpp), then
/// the ~1.2% that fall outside their rectangle finished one by one from the same bits with
/// sample_normal_tail_or_wedge(fallback, bits). The same numbers on every CPU.
void fill_normal_zig(LaneRng& lanes, Rng& fallback, double* z, std::size_t n);

/// Exp(1) variate (bits 0-7 the layer, bits 12-63 the uniform on [0, 1)).
double sample_exponential_tail_or_wedge(Rng& rng, std::uint64_t bits);
inline double sample_exponential_zig(Rng& rng) {
    const ZigguratTable& t = exponential_ziggurat_table;
    const std::uint64_t bits = rng();
    const unsigned layer = unsigned(bits & 0xFF);
    const double u = uniform_from_bits(bits);
    if (u < t.ratio[layer]) return u * t.x[layer];
    return sample_exponential_tail_or_wedge(rng, bits);
}

/// Rayleigh with scale s: s sqrt(2 E), E ~ Exp(1) (same law as core's s sqrt(-2 ln U)).
inline double sample_rayleigh_zig(Rng& rng, double scale) { return scale * std::sqrt(2.0 * sample_exponential_zig(rng)); }

/// The law of core's SizeSampler (same SizeDistribution: moment-matched lognormal, Gaussian,
/// truncation by rejection), drawn with the ziggurat normal and vmath::exp; the other kinds
/// (uniform, bimodal, table) by core's SizeSampler itself.
class FastSizeSampler {
public:
    explicit FastSizeSampler(const SizeDistribution& d);
    double operator()(Rng& rng) const {
        if (kind_ == SizeKind::mono) return 1.0;
        if (other_) return (*other_)(rng);
        for (;;) {
            const double r = radius(sample_normal_zig(rng));
            if (r > r_min_ && r < r_max_) return r;
        }
    }
    /// n radii into `out` (n a multiple of LaneRng::lanes), same law: the normals' rectangle
    /// test and the radii of the whole batch at once (vectorised), then the draws left for the
    /// wedge or tail finished with sample_normal_tail_or_wedge(fallback, bits), and radii outside
    /// the truncation window redrawn with operator()(fallback). The same numbers on every CPU.
    void fill(LaneRng& lanes, Rng& fallback, double* out, std::size_t n) const;
    /// The radius of standard normal z: mu + s z (Gaussian) or exp(mu + s z) (lognormal).
    double radius(double z) const { return kind_ == SizeKind::lognormal ? vmath::exp(mu_ + s_ * z) : mu_ + s_ * z; }
    SizeKind kind() const { return kind_; }
private:
    SizeKind kind_;
    double mu_ = 1, s_ = 0, r_min_ = 0, r_max_ = INFINITY;
    mutable std::optional<SizeSampler> other_;  // uniform, bimodal, table: core's sampler, one draw at a time
};

}  // namespace sizetopo
