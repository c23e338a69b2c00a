// exp and log as branch-free straight-line code that a compiler vectorises inside a loop, after
// fdlibm (Sun Microsystems, e_exp.c and e_log.c: the same reductions and polynomials, with the
// special-case branches replaced by a stated domain). Accuracy over the domain: within 1 ulp of
// the correctly rounded result (tests/core/test_vector_math.cpp checks <= 1 ulp against glibc on
// 10^6 points per function). Used by the Monte Carlo kernels for lognormal radii and Rayleigh gaps.
#pragma once
#include <bit>
#include <cstddef>
#include <cstdint>

namespace sizetopo::vmath {

/// Domain of exp(): |x| <= exp_domain (results are normal numbers).
inline constexpr double exp_domain = 708.0;

/// e^x for |x| <= exp_domain (outside it the result is meaningless; exp_array() handles that).
/// fdlibm e_exp.c: x = k ln2 + r, |r| <= ln2/2, with ln2 split in hi + lo (Cody & Waite);
/// e^r = 1 + r + r c / (2 - c), c = r - r^2 (P1 + r^2 (P2 + ... + r^2 P5)) (Remez, error < 2^-59);
/// e^x = 2^k e^r by adding k to the exponent.
[[gnu::always_inline]] inline double exp(double x) {
    constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10,
                     inv_ln2 = 1.44269504088896338700e+00;
    constexpr double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                     P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                     P5 = 4.13813679705723846039e-08;
    constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer, kept in the low bits
    const double shifted = x * inv_ln2 + shifter;
    const double k = shifted - shifter;  // round(x / ln2)
    const std::int64_t k_int = std::int64_t(std::bit_cast<std::uint64_t>(shifted) - std::bit_cast<std::uint64_t>(shifter));
    const double hi = x - k * ln2_hi;  // exact: k ln2_hi has at most 43 significant bits
    const double lo = k * ln2_lo;
    const double r = hi - lo;
    const double t = r * r;
    const double c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(y) + (std::uint64_t(k_int) << 52));
}

/// ln x for positive normal finite x (DBL_MIN <= x <= DBL_MAX; log_array() handles the rest).
/// fdlibm e_log.c: x = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2); s = f / (2 + f);
/// ln(1 + f) = f - (f^2/2 - s (f^2/2 + R(s^2))), R a degree-7 Remez polynomial (error < 2^-58.45);
/// ln x = k ln2_hi - ((f^2/2 - (s (f^2/2 + R) + k ln2_lo)) - f).
[[gnu::always_inline]] inline double log(double x) {
    constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01, Lg3 = 2.857142874366239149e-01,
                     Lg4 = 2.222219843214978396e-01, Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                     Lg7 = 1.479819860511658591e-01;
    constexpr double shifter = 0x1.8p52;
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t high = bits >> 32;
    const std::uint64_t mantissa_high = high & 0x000fffff;
    // 0x100000 when the mantissa is >= sqrt(2) (then 1 + f is halved and k incremented)
    const std::uint64_t carry = (mantissa_high + 0x95f64) & 0x100000;
    const std::uint64_t k_biased = (high >> 20) - 1023 + (carry >> 20) + std::bit_cast<std::uint64_t>(shifter);
    const double k = std::bit_cast<double>(k_biased) - shifter;
    const double m = std::bit_cast<double>(((mantissa_high | (carry ^ 0x3ff00000)) << 32) | (bits & 0xffffffffu));
    const double f = m - 1.0;
    const double hfsq = 0.5 * f * f;
    const double s = f / (2.0 + f);
    const double z = s * s;
    const double w = z * z;
    const double t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
    const double t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
    const double R = t2 + t1;
    return k * ln2_hi - ((hfsq - (s * (hfsq + R) + k * ln2_lo)) - f);
}

/// y[i] = e^x[i] for i < n (in place allowed): exp() vectorised for the CPU (core/simd.hpp), and
/// std::exp for the rare x outside its domain (so any x is fine). The same bits on every CPU.
void exp_array(const double* x, double* y, std::size_t n);
/// y[i] = ln x[i] for i < n (in place allowed), log() vectorised; std::log outside its domain.
void log_array(const double* x, double* y, std::size_t n);

}  // namespace sizetopo::vmath
