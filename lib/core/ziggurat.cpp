// Ziggurat tables, the slow branches (base-strip tail, wedges) of the ziggurat samplers, and the
// batch fills (their vectorised part one variant per SIMD level, core/simd.hpp).
#include "core/ziggurat.hpp"
#include <algorithm>
#include <cstring>
#include <numbers>
#include "core/error.hpp"
#include "core/simd.hpp"

namespace sizetopo {

namespace {
// Builds the 256-layer table of density f with base-strip boundary r and tail mass `tail`
// (the integral of f beyond r): every layer has area v = r f(r) + tail (Marsaglia & Tsang 2000).
template <class F, class FInv>
ZigguratTable build_table(double r, double tail, F f, FInv f_inverse) {
    ZigguratTable t{};
    const double v = r * f(r) + tail;
    t.x[0] = v / f(r);
    t.x[1] = r;
    for (int i = 1; i < 255; ++i) t.x[i + 1] = f_inverse(v / t.x[i] + f(t.x[i]));
    t.x[256] = 0.0;
    for (int i = 0; i <= 256; ++i) t.f[i] = f(t.x[i]);
    t.f[0] = f(r);  // the base strip's density level is f(r), its width virtual
    for (int i = 0; i < 256; ++i) t.ratio[i] = t.x[i + 1] / t.x[i];
    return t;
}
}  // namespace

const ZigguratTable normal_ziggurat_table = [] {
    constexpr double r = 3.6541528853610088;
    const double tail = std::sqrt(std::numbers::pi / 2) * std::erfc(r / std::numbers::sqrt2);
    return build_table(r, tail, [](double x) { return std::exp(-0.5 * x * x); },
                       [](double y) { return std::sqrt(-2.0 * std::log(y)); });
}();

const ZigguratTable exponential_ziggurat_table = [] {
    constexpr double r = 7.69711747013104972;
    return build_table(r, std::exp(-r), [](double x) { return std::exp(-x); },
                       [](double y) { return -std::log(y); });
}();

double sample_normal_tail_or_wedge(Rng& rng, std::uint64_t bits) {
    const ZigguratTable& t = normal_ziggurat_table;
    for (;;) {
        const unsigned layer = unsigned(bits & 0xFF);
        const double u = symmetric_uniform_from_bits(bits);
        if (std::fabs(u) < t.ratio[layer]) return u * t.x[layer];
        if (layer == 0) {
            // Tail beyond r (Marsaglia 1964): x = -ln(U1)/r, y = -ln(U2), accept when 2y > x^2.
            double x, y;
            do {
                x = -std::log(rng.uniform_pos()) / t.x[1];
                y = -std::log(rng.uniform_pos());
            } while (2 * y < x * x);
            return u < 0 ? -(t.x[1] + x) : t.x[1] + x;
        }
        // Wedge between layers: accept x with probability (f(x) - f(x[i])) / (f(x[i+1]) - f(x[i])).
        const double x = u * t.x[layer];
        if (t.f[layer] + rng.uniform() * (t.f[layer + 1] - t.f[layer]) < std::exp(-0.5 * x * x)) return x;
        bits = rng();
    }
}

double sample_exponential_tail_or_wedge(Rng& rng, std::uint64_t bits) {
    const ZigguratTable& t = exponential_ziggurat_table;
    double offset = 0;  // memorylessness: the tail beyond r is r + Exp(1)
    for (;;) {
        const unsigned layer = unsigned(bits & 0xFF);
        const double u = uniform_from_bits(bits);
        if (u < t.ratio[layer]) return offset + u * t.x[layer];
        if (layer == 0) offset += t.x[1];
        else {
            const double x = u * t.x[layer];
            if (t.f[layer] + rng.uniform() * (t.f[layer + 1] - t.f[layer]) < std::exp(-x)) return offset + x;
        }
        bits = rng();
    }
}

namespace {
// The rectangle test of the normal ziggurat for one draw: u * x[layer] when it lies inside its
// layer's rectangle (~98.8%), else NaN (left for the wedge/tail branch). Both table entries are
// loaded and the product computed for every draw, so that a loop of it vectorises (gathers).
SIZETOPO_KERNEL double normal_rectangle(std::uint64_t bits, const double* ratio, const double* width) {
    const std::uint64_t layer = bits & 0xFF;
    const double u = symmetric_uniform_from_bits(bits);
    const double inside = u * width[layer];
    return std::fabs(u) < ratio[layer] ? inside : NAN;
}
SIZETOPO_KERNEL void normals_body(const std::uint64_t* __restrict bits, double* __restrict z, std::size_t n) {
    const double* ratio = normal_ziggurat_table.ratio;
    const double* width = normal_ziggurat_table.x;
    for (std::size_t i = 0; i < n; ++i) z[i] = normal_rectangle(bits[i], ratio, width);
}
SIZETOPO_VARIANTS(normals_kernel, normals_body, (const std::uint64_t* bits, double* z, std::size_t n), (bits, z, n))

// Radii of the draws that pass the rectangle test: mu + s z (Gaussian) or exp(mu + s z)
// (lognormal), z = u x[layer] as in normal_rectangle(); bad[i] = 1 where the draw failed the
// test or the radius lies outside the window (r_min, r_max), else 0.
template <bool lognormal>
SIZETOPO_KERNEL void radii_body(const std::uint64_t* __restrict bits, double* __restrict r, unsigned char* __restrict bad,
                                std::size_t n, double mu, double s, double r_min, double r_max) {
    const double* ratio = normal_ziggurat_table.ratio;
    const double* width = normal_ziggurat_table.x;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t layer = bits[i] & 0xFF;
        const double u = symmetric_uniform_from_bits(bits[i]);
        const bool inside = std::fabs(u) < ratio[layer];
        const double t = mu + s * (u * width[layer]);
        const double radius = lognormal ? vmath::exp(t) : t;
        r[i] = radius;
        bad[i] = !(inside & (radius > r_min) & (radius < r_max));
    }
}
#define SIZETOPO_RADII_PARAMS (const std::uint64_t* bits, double* r, unsigned char* bad, std::size_t n, double mu, double s, double r_min, double r_max)
SIZETOPO_VARIANTS(gaussian_radii, radii_body<false>, SIZETOPO_RADII_PARAMS, (bits, r, bad, n, mu, s, r_min, r_max))
SIZETOPO_VARIANTS(lognormal_radii, radii_body<true>, SIZETOPO_RADII_PARAMS, (bits, r, bad, n, mu, s, r_min, r_max))
#undef SIZETOPO_RADII_PARAMS

constexpr std::size_t slice = 512;  // draws per pass (the random bits live on the stack)

// Calls fix(i) for every i < n (a multiple of 8) with bad[i] set, reading the flags eight at a time.
template <class Fix>
void fix_flagged(const unsigned char* bad, std::size_t n, Fix fix) {
    for (std::size_t g = 0; g < n; g += 8) {
        std::uint64_t eight;
        std::memcpy(&eight, bad + g, 8);
        for (; eight != 0; eight &= eight - 1) fix(g + std::size_t(__builtin_ctzll(eight)) / 8);
    }
}
}  // namespace

void fill_normal_zig(LaneRng& lanes, Rng& fallback, double* z, std::size_t n) {
    alignas(64) std::uint64_t bits[slice];
    for (std::size_t start = 0; start < n; start += slice) {
        const std::size_t m = std::min(slice, n - start);
        lanes.fill(bits, m);
        double* out = z + start;
        SIZETOPO_DISPATCH(normals_kernel, bits, out, m);
        for (std::size_t i = 0; i < m; ++i)
            if (std::isnan(out[i])) out[i] = sample_normal_tail_or_wedge(fallback, bits[i]);
    }
}

void FastSizeSampler::fill(LaneRng& lanes, Rng& fallback, double* out, std::size_t n) const {
    if (kind_ == SizeKind::mono) {
        std::fill(out, out + n, 1.0);
        return;
    }
    if (other_) {
        for (std::size_t i = 0; i < n; ++i) out[i] = (*other_)(fallback);
        return;
    }
    alignas(64) std::uint64_t bits[slice];
    alignas(64) unsigned char bad[slice];
    for (std::size_t start = 0; start < n; start += slice) {
        const std::size_t m = std::min(slice, n - start);
        lanes.fill(bits, m);
        double* r = out + start;
        if (kind_ == SizeKind::lognormal) SIZETOPO_DISPATCH(lognormal_radii, bits, r, bad, m, mu_, s_, r_min_, r_max_);
        else SIZETOPO_DISPATCH(gaussian_radii, bits, r, bad, m, mu_, s_, r_min_, r_max_);
        fix_flagged(bad, m, [&](std::size_t i) {
            const std::uint64_t layer = bits[i] & 0xFF;
            if (!(std::fabs(symmetric_uniform_from_bits(bits[i])) < normal_ziggurat_table.ratio[layer]))
                r[i] = radius(sample_normal_tail_or_wedge(fallback, bits[i]));  // the wedge or tail
            if (!(r[i] > r_min_ && r[i] < r_max_)) r[i] = (*this)(fallback);      // truncation by rejection
        });
    }
}

FastSizeSampler::FastSizeSampler(const SizeDistribution& d) : kind_(d.kind), r_min_(d.r_min), r_max_(d.r_max) {
    d.validate();
    if (d.single_size()) { kind_ = SizeKind::mono; return; }
    if (d.kind != SizeKind::gaussian && d.kind != SizeKind::lognormal) { other_.emplace(d); return; }
    d.underlying_normal(mu_, s_);  // as SizeSampler (lognormal moment-matched, docs/size-distributions.md)
}

}  // namespace sizetopo
