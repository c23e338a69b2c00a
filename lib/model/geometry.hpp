// Geometry of one granocentric cell: the solid angle of a neighbour (paper Eq. 4), the cone
// half-angle for a redistributed solid angle (Eq. 5), the navigation-map sheet (Eq. 6 corrected)
// and the volume of a cone capped by that sheet (Eq. 7). Lengths in units of r_p0.
#pragma once
#include <cmath>
#include <numbers>
#include <emmintrin.h>  // SSE2, part of the x86-64 baseline

namespace sizetopo::model {

/// Solid angle of the cone tangent to a neighbour of radius r_p whose surface lies d_s from the
/// surface of the central sphere of radius r_c (paper Eq. 4): Omega = 2 pi (1 - cos asin x),
/// x = r_p / D, D = r_c + r_p + d_s. Written as 2 pi x^2 / (1 + sqrt(1 - x^2)), which is the same
/// quantity without the cancellation of 1 - sqrt(1 - x^2) for small x (granocentric.md §3 (iv));
/// multiplied through by D^2 it is 2 pi r_p^2 / (D (D + sqrt(D^2 - r_p^2))), one division.
inline double solid_angle(double r_c, double r_p, double d_s) {
    const double D = r_c + r_p + d_s;
    const double rp2 = r_p * r_p;
    return 2.0 * std::numbers::pi * rp2 / (D * (D + std::sqrt((D - r_p) * (D + r_p))));
}

/// Cone half-angle for a solid angle Omega (paper Eq. 5): theta_c = arccos(1 - Omega / (2 pi)).
inline double cone_half_angle(double omega) { return std::acos(1.0 - omega / (2.0 * std::numbers::pi)); }

/// Distance from the central centre to the navigation-map interface along a ray at angle theta
/// from the line of centres (granocentric.md §2, the corrected Eq. 6):
///   rho(theta) = (2 r_c + d_s)(2 r_p + d_s) / (2 [D cos theta - (r_c - r_p)]).
/// Returns +inf where the ray never meets the sheet (D cos theta <= r_c - r_p).
inline double sheet_distance(double r_c, double r_p, double d_s, double theta) {
    const double D = r_c + r_p + d_s;
    const double den = 2.0 * (D * std::cos(theta) - (r_c - r_p));
    if (!(den > 0.0)) return INFINITY;
    return (2.0 * r_c + d_s) * (2.0 * r_p + d_s) / den;
}

/// True when a cone of solid angle `omega` around the neighbour's direction stays inside the
/// sheet's asymptotic cone, i.e. r_p - r_c + D cos theta_c > 0 (granocentric.md §2, validity).
/// Past it the capped volume is infinite and the raw Eq. 7 would return a finite wrong number.
inline bool cone_meets_sheet(double r_c, double r_p, double d_s, double omega) {
    const double D = r_c + r_p + d_s;
    const double w = omega / (2.0 * std::numbers::pi);  // 1 - cos theta_c, exact from Eq. 5
    return (2.0 * r_p + d_s) - D * w > 0.0;
}

/// Volume of the cone of solid angle `omega` (half-angle from Eq. 5) from the central centre to
/// the sheet: paper Eq. 7,
///   V = pi (d_s + 2 r_c)^3 (d_s + 2 r_p) / (24 D) * { (d_s + 2 r_p)^2 / [r_p - r_c + D cos theta_c]^2 - 1 }.
/// With b = d_s + 2 r_p, w = 1 - cos theta_c = omega / (2 pi) and den = r_p - r_c + D cos theta_c
/// = b - D w, the brace is D w (b + den) / den^2, so
///   V = pi (d_s + 2 r_c)^3 b w (b + den) / (24 den^2),
/// algebraically identical and free of the cancellation at small theta_c. Returns +inf when the
/// cone passes the sheet's asymptote (see cone_meets_sheet).
inline double capped_cone_volume(double r_c, double r_p, double d_s, double omega) {
    const double D = r_c + r_p + d_s;
    const double a = d_s + 2.0 * r_c;
    const double b = d_s + 2.0 * r_p;
    const double w = omega / (2.0 * std::numbers::pi);
    const double den = b - D * w;
    if (!(den > 0.0)) return INFINITY;
    return std::numbers::pi * a * a * a * b * w * (b + den) / (24.0 * den * den);
}

/// Eq. 7 exactly as printed (with theta_c), for tests and documentation; no validity check.
inline double capped_cone_volume_eq7(double r_c, double r_p, double d_s, double theta_c) {
    const double D = r_c + r_p + d_s;
    const double b = d_s + 2.0 * r_p;
    const double a = d_s + 2.0 * r_c;
    const double den = r_p - r_c + D * std::cos(theta_c);
    return std::numbers::pi * a * a * a * b / (24.0 * D) * (b * b / (den * den) - 1.0);
}

/// Eq. 4 for n neighbours of one centre: omega[i] = solid_angle(r_c, r_p[i], d_s[i]), two at a
/// time with SSE2 (IEEE sqrt and division, so the values are those of the scalar function).
inline void solid_angles(double r_c, const double* r_p, const double* d_s, double* omega, std::size_t n) {
    const __m128d rc = _mm_set1_pd(r_c), two_pi = _mm_set1_pd(2.0 * std::numbers::pi);
    std::size_t i = 0;
    for (; i + 1 < n; i += 2) {
        const __m128d rp = _mm_loadu_pd(r_p + i);
        const __m128d D = _mm_add_pd(_mm_add_pd(rc, rp), _mm_loadu_pd(d_s + i));
        const __m128d root = _mm_sqrt_pd(_mm_mul_pd(_mm_sub_pd(D, rp), _mm_add_pd(D, rp)));
        const __m128d num = _mm_mul_pd(two_pi, _mm_mul_pd(rp, rp));
        _mm_storeu_pd(omega + i, _mm_div_pd(num, _mm_mul_pd(D, _mm_add_pd(D, root))));
    }
    for (; i < n; ++i) omega[i] = solid_angle(r_c, r_p[i], d_s[i]);
}

/// Sum over n neighbours of capped_cone_volume(r_c, r_p[i], d_s[i], mul * omega[i] + add), two
/// at a time with SSE2. `inside` becomes false when any cone has a non-positive solid angle or
/// passes the sheet's asymptote (the sum is then meaningless).
inline double capped_cone_volumes(double r_c, const double* r_p, const double* d_s, const double* omega, int n,
                                  double mul, double add, bool& inside) {
    constexpr double pi = std::numbers::pi;
    const __m128d rc = _mm_set1_pd(r_c), two_rc = _mm_set1_pd(2.0 * r_c), two = _mm_set1_pd(2.0),
                  vmul = _mm_set1_pd(mul), vadd = _mm_set1_pd(add), zero = _mm_setzero_pd(),
                  inv_two_pi = _mm_set1_pd(1.0 / (2.0 * pi)), pi_24 = _mm_set1_pd(pi / 24.0);
    __m128d sum = zero, outside = zero;
    int i = 0;
    for (; i + 1 < n; i += 2) {
        const __m128d rp = _mm_loadu_pd(r_p + i), ds = _mm_loadu_pd(d_s + i);
        const __m128d cone = _mm_add_pd(_mm_mul_pd(vmul, _mm_loadu_pd(omega + i)), vadd);
        const __m128d w = _mm_mul_pd(cone, inv_two_pi);                      // 1 - cos theta_c (Eq. 5)
        const __m128d D = _mm_add_pd(_mm_add_pd(rc, rp), ds);
        const __m128d a = _mm_add_pd(ds, two_rc), b = _mm_add_pd(ds, _mm_mul_pd(two, rp));
        const __m128d den = _mm_sub_pd(b, _mm_mul_pd(D, w));                 // r_p - r_c + D cos theta_c
        const __m128d a3 = _mm_mul_pd(_mm_mul_pd(a, a), a);
        const __m128d num = _mm_mul_pd(_mm_mul_pd(pi_24, a3), _mm_mul_pd(_mm_mul_pd(b, w), _mm_add_pd(b, den)));
        sum = _mm_add_pd(sum, _mm_div_pd(num, _mm_mul_pd(den, den)));      // Eq. 7
        outside = _mm_or_pd(outside, _mm_or_pd(_mm_cmpngt_pd(den, zero), _mm_cmpngt_pd(cone, zero)));
    }
    double lanes[2];
    _mm_storeu_pd(lanes, sum);
    double total = lanes[0] + lanes[1];
    bool ok = _mm_movemask_pd(outside) == 0;
    for (; i < n; ++i) {
        const double cone = mul * omega[i] + add;
        ok = ok && cone > 0.0 && cone_meets_sheet(r_c, r_p[i], d_s[i], cone);
        total += capped_cone_volume(r_c, r_p[i], d_s[i], cone);
    }
    inside = ok;
    return total;
}

}  // namespace sizetopo::model
