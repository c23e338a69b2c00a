// The vectorised array forms of vmath::exp and vmath::log (one variant per SIMD level).
#include "core/vector_math.hpp"
#include <cfloat>
#include <cmath>
#include "core/simd.hpp"

namespace sizetopo::vmath {

namespace {
SIZETOPO_KERNEL void exp_body(const double* x, double* y, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) y[i] = vmath::exp(x[i]);
}
SIZETOPO_KERNEL void log_body(const double* x, double* y, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) y[i] = vmath::log(x[i]);
}
SIZETOPO_VARIANTS(exp_kernel, exp_body, (const double* x, double* y, std::size_t n), (x, y, n))
SIZETOPO_VARIANTS(log_kernel, log_body, (const double* x, double* y, std::size_t n), (x, y, n))
}  // namespace

namespace {
// Whether any x[i] is outside [lo, hi] (or NaN), for 0 <= lo <= hi or for lo = -hi: a read-only
// pass over the bit patterns (unsigned comparisons), which the compiler vectorises.
SIZETOPO_KERNEL bool any_outside_body(const double* x, std::size_t n, double lo, double hi) {
    const bool symmetric = lo < 0;
    const std::uint64_t sign = symmetric ? 0x7fffffffffffffffull : ~0ull;
    const std::uint64_t first = std::bit_cast<std::uint64_t>(symmetric ? 0.0 : lo);
    const std::uint64_t span = std::bit_cast<std::uint64_t>(hi) - first;
    std::uint64_t farthest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t offset = (std::bit_cast<std::uint64_t>(x[i]) & sign) - first;
        farthest = offset > farthest ? offset : farthest;
    }
    return farthest > span;
}
SIZETOPO_KERNEL void outside_body(const double* x, std::size_t n, double lo, double hi, bool* out) { *out = any_outside_body(x, n, lo, hi); }
SIZETOPO_VARIANTS(outside_kernel, outside_body, (const double* x, std::size_t n, double lo, double hi, bool* out), (x, n, lo, hi, out))
bool any_outside(const double* x, std::size_t n, double lo, double hi) {
    bool out;
    SIZETOPO_DISPATCH(outside_kernel, x, n, lo, hi, &out);
    return out;
}
// The rare slow path: the kernel on the in-domain entries, `exact` on the others.
template <class Kernel, class Exact>
void with_fallback(const double* x, double* y, std::size_t n, double lo, double hi, Kernel kernel, Exact exact) {
    for (std::size_t i = 0; i < n; ++i) {
        const double v = x[i];
        y[i] = v >= lo && v <= hi ? (kernel(&v, y + i, 1), y[i]) : exact(v);
    }
}
}  // namespace

void exp_array(const double* x, double* y, std::size_t n) {
    if (any_outside(x, n, -exp_domain, exp_domain)) {
        with_fallback(x, y, n, -exp_domain, exp_domain, [](const double* a, double* b, std::size_t m) { SIZETOPO_DISPATCH(exp_kernel, a, b, m); },
                      [](double v) { return std::exp(v); });
        return;
    }
    SIZETOPO_DISPATCH(exp_kernel, x, y, n);
}

void log_array(const double* x, double* y, std::size_t n) {
    if (any_outside(x, n, DBL_MIN, DBL_MAX)) {
        with_fallback(x, y, n, DBL_MIN, DBL_MAX, [](const double* a, double* b, std::size_t m) { SIZETOPO_DISPATCH(log_kernel, a, b, m); },
                      [](double v) { return std::log(v); });
        return;
    }
    SIZETOPO_DISPATCH(log_kernel, x, y, n);
}

}  // namespace sizetopo::vmath
