// Ziggurat tables and the slow branches (base-strip tail, wedges) of the ziggurat samplers.
#include "model/ziggurat.hpp"
#include <immintrin.h>
#include <numbers>
#include "core/error.hpp"

namespace sizetopo::model {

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
        const double u = double(bits >> 11) * 0x1.0p-52 - 1.0;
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
        const double u = double(bits >> 11) * 0x1.0p-53;
        if (u < t.ratio[layer]) return offset + u * t.x[layer];
        if (layer == 0) offset += t.x[1];
        else {
            const double x = u * t.x[layer];
            if (t.f[layer] + rng.uniform() * (t.f[layer + 1] - t.f[layer]) < std::exp(-x)) return offset + x;
        }
        bits = rng();
    }
}

// glibc's libmvec (linked through libm.so's AS_NEEDED clause): exp of 4 doubles, AVX2 variant.
extern "C" __m256d _ZGVdN4v_exp(__m256d x);

namespace {
__attribute__((target("avx2"))) void exp_in_place_avx2(double* x, std::size_t n) {
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) _mm256_storeu_pd(x + i, _ZGVdN4v_exp(_mm256_loadu_pd(x + i)));
    for (; i < n; ++i) x[i] = std::exp(x[i]);
}
const bool cpu_has_avx2 = __builtin_cpu_supports("avx2");
}  // namespace

void exp_in_place(double* x, std::size_t n) {
    if (cpu_has_avx2) { exp_in_place_avx2(x, n); return; }
    for (std::size_t i = 0; i < n; ++i) x[i] = std::exp(x[i]);
}

void FastSizeSampler::fill(Rng& rng, double* out, std::size_t n) {
    if (kind_ == SizeKind::mono) {
        for (std::size_t i = 0; i < n; ++i) out[i] = 1.0;
        return;
    }
    for (std::size_t i = 0; i < n; ++i) out[i] = mu_ + s_ * sample_normal_zig(rng);
    if (kind_ == SizeKind::lognormal) exp_in_place(out, n);
    for (std::size_t i = 0; i < n; ++i)
        if (!(out[i] > r_min_ && out[i] < r_max_)) out[i] = (*this)(rng);  // truncation by rejection
}

FastSizeSampler::FastSizeSampler(const SizeDistribution& d) : kind_(d.kind), r_min_(d.r_min), r_max_(d.r_max) {
    d.validate();
    if (d.kind == SizeKind::mono || d.sigma == 0.0) { kind_ = SizeKind::mono; return; }
    if (d.kind == SizeKind::lognormal) {
        // moment-matched: s^2 = ln(1 + sigma^2), mu = -s^2/2 (granocentric.md §3 (i)), as core's SizeSampler
        s_ = std::sqrt(std::log1p(d.sigma * d.sigma));
        mu_ = -0.5 * s_ * s_;
    } else {
        mu_ = 1.0;
        s_ = d.sigma;
    }
}

}  // namespace sizetopo::model
