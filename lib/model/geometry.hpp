// Geometry of one granocentric cell: the solid angle of a neighbour (paper Eq. 4, written in
// core/solid_angle.hpp), the cone half-angle for a redistributed solid angle (Eq. 5), the
// navigation-map sheet (Eq. 6 corrected) and the volume of a cone capped by that sheet (Eq. 7).
// Lengths in units of r_p0.
#pragma once
#include <cmath>
#include <numbers>
#include <cstddef>
#include <cstdint>
#include "core/simd.hpp"
#include "core/solid_angle.hpp"

namespace sizetopo::model {

/// Solid angle of a neighbour (paper Eq. 4): core/solid_angle.hpp, shared with lib/stats.
using sizetopo::solid_angle;

/// Cone half-angle for a solid angle Omega (paper Eq. 5): theta_c = arccos(1 - Omega / (2 pi)).
inline double cone_half_angle(double omega) { return std::acos(1.0 - omega / (2.0 * std::numbers::pi)); }

/// Distance from the central centre to the navigation-map interface along a ray at angle theta
/// from the line of centres (docs/model.md, One cell (vii), the corrected Eq. 6):
///   rho(theta) = (2 r_c + d_s)(2 r_p + d_s) / (2 [D cos theta - (r_c - r_p)]).
/// Returns +inf where the ray never meets the sheet (D cos theta <= r_c - r_p).
inline double sheet_distance(double r_c, double r_p, double d_s, double theta) {
    const double D = r_c + r_p + d_s;
    const double den = 2.0 * (D * std::cos(theta) - (r_c - r_p));
    if (!(den > 0.0)) return INFINITY;
    return (2.0 * r_c + d_s) * (2.0 * r_p + d_s) / den;
}

/// True when a cone of solid angle `omega` around the neighbour's direction stays inside the
/// sheet's asymptotic cone, i.e. r_p - r_c + D cos theta_c > 0 (docs/model.md, "Validity").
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

/// Our occlusion variant of step (vi) (docs/model.md, "The occlusion variant"; not the paper).
/// A neighbour's interface passes closest to the centre along the line of centres, at r_c + d_s/2,
/// so the neighbours shadow one another in the order of their gaps: each keeps the part of its
/// own cap (Eq. 4's Omega_i) that the nearer ones do not cover, were their directions independent
/// and uniform, visible_i = Omega_i prod_{j nearer} (1 - Omega_j / (4 pi)), "nearer" being
/// d_s,j < d_s,i or, on a tie (contacts), j < i. Writes visible[0, n) and returns its sum; the caller
/// then scales the cones to fill 4 pi. O(n^2) without sorting: one fixed order of products, so
/// every SIMD level computes the same bits.
inline double occluded_solid_angles(int n, const double* d_s, const double* omega, double* visible) {
    constexpr double inv_four_pi = 1.0 / (4.0 * std::numbers::pi);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double open = 1.0;
        for (int j = 0; j < n; ++j)
            if (d_s[j] < d_s[i] || (d_s[j] == d_s[i] && j < i)) open *= 1.0 - omega[j] * inv_four_pi;
        visible[i] = omega[i] * open;
        sum += visible[i];
    }
    return sum;
}

/// Eq. 7 exactly as printed (with theta_c), for tests and documentation; no validity check.
inline double capped_cone_volume_eq7(double r_c, double r_p, double d_s, double theta_c) {
    const double D = r_c + r_p + d_s;
    const double b = d_s + 2.0 * r_p;
    const double a = d_s + 2.0 * r_c;
    const double den = r_p - r_c + D * std::cos(theta_c);
    return std::numbers::pi * a * a * a * b / (24.0 * D) * (b * b / (den * den) - 1.0);
}

/// Eq. 4 for n neighbours of one centre: omega[i] = solid_angle(r_c, r_p[i], d_s[i]). A plain
/// loop: where it is compiled for SIMD (core/simd.hpp kernels) the compiler vectorises it, with
/// IEEE square root and division, so the values are those of the scalar function.
inline void solid_angles(double r_c, const double* r_p, const double* d_s, double* omega, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) omega[i] = solid_angle(r_c, r_p[i], d_s[i]);
}

/// Sum over n neighbours of capped_cone_volume(r_c, r_p[i], d_s[i], mul * omega[i] + add)
/// (Eqs. 5 and 7 with Omega' = mul Omega + add), summed in eight interleaved partial sums (lane
/// i mod 8) combined pairwise: one fixed order, so every W (lanes per SIMD register,
/// core/simd.hpp; 1 = scalar) gives the same bits. `inside` becomes false when any cone has a
/// non-positive solid angle or passes the sheet's asymptote (the sum is then meaningless).
/// With `padded`, the arrays must be readable (finite) up to n rounded up to a multiple of 8, and
/// the last group is evaluated whole with its extra lanes masked.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // always inlined: no vector crosses a call
template <int W = 1, bool padded = false>
[[gnu::always_inline]] inline double capped_cone_volumes(double r_c, const double* r_p, const double* d_s, const double* omega, int n,
                                  double mul, double add, bool& inside) {
    using P = simd::Pack<W>;
    using F = typename P::F;
    using M = typename P::M;
    constexpr int group = 8, K = group / W;  // K packs of W lanes make one group of 8
    constexpr double pi_24 = std::numbers::pi / 24.0, inv_two_pi = 1.0 / (2.0 * std::numbers::pi);
    F part[K];
    M outside[K];
    for (int k = 0; k < K; ++k) { part[k] = F{} + 0.0; outside[k] = M{} + 0; }
    // Eq. 7 as in capped_cone_volume(): V = pi a^3 b w (b + den) / (24 den^2), w = Omega' / (2 pi)
    // (Eq. 5's 1 - cos theta_c), den = b - D w = r_p - r_c + D cos theta_c; lanes not in use add 0.
    auto add_pack = [&](const double* rp_at, const double* ds_at, const double* omega_at, int k, M used) __attribute__((always_inline)) {
        const F rp = P::load(rp_at), ds = P::load(ds_at);
        const F cone = mul * P::load(omega_at) + add;
        const F w = cone * inv_two_pi;
        const F D = r_c + rp + ds;
        const F a = ds + 2.0 * r_c, b = ds + 2.0 * rp;
        const F den = b - D * w;
        const F v = pi_24 * (a * a * a) * ((b * w) * (b + den)) / (den * den);
        part[k] += P::keep(used, v);
        // den <= 0 or cone <= 0 <=> x - 2^-1074 has its sign bit set (a NaN makes the sum non-finite)
        outside[k] |= used & (P::bits(den - 0x1p-1074) | P::bits(cone - 0x1p-1074));
    };
    int i = 0;
    for (; i + group <= n; i += group)
        for (int k = 0; k < K; ++k) add_pack(r_p + i + W * k, d_s + i + W * k, omega + i + W * k, k, P::lanes_below(W));
    if (i < n) {  // the last, partial group: its extra lanes masked
        const double* rp = r_p + i;
        const double* ds = d_s + i;
        const double* om = omega + i;
        double copy[3][group];
        if constexpr (!padded) {  // not readable past n: a padded copy
            for (int l = 0; l < group; ++l) {
                copy[0][l] = i + l < n ? r_p[i + l] : 1.0;
                copy[1][l] = i + l < n ? d_s[i + l] : 0.0;
                copy[2][l] = i + l < n ? omega[i + l] : 0.0;
            }
            rp = copy[0]; ds = copy[1]; om = copy[2];
        }
        for (int k = 0; k < K; ++k) add_pack(rp + W * k, ds + W * k, om + W * k, k, P::lanes_below(n - i - W * k));
    }
    bool any_outside = false;
    double lanes[group];
    for (int k = 0; k < K; ++k) {
        any_outside |= P::any_sign(outside[k]);
        P::store(lanes + W * k, part[k]);
    }
    inside = !any_outside;
    return ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
}
#pragma GCC diagnostic pop

}  // namespace sizetopo::model
