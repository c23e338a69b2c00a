// The solid angle a neighbour occupies as seen from the centre of a sphere (paper Eq. 4): the one
// formula the DEM analysis (lib/stats: Ω_i of every pair of a tessellated packing) and the
// granocentric model (lib/model: step (iv) of every cell) share, so it is written once, here.
#pragma once
#include <cmath>
#include <numbers>

namespace sizetopo {

/// Solid angle of the cone tangent to a neighbour of radius r_p whose surface lies d_s from the
/// surface of the central sphere of radius r_c (paper Eq. 4):
///   Ω = 2π (1 − √(D² − r_p²)/D),  D = r_c + r_p + d_s,
/// i.e. 2π(1 − cos asin x) with x = r_p/D. Evaluated as 2π r_p² / (D (D + √((D − r_p)(D + r_p)))),
/// the same quantity multiplied through by D² + D√(D² − r_p²): no cancellation of 1 − √(1 − x²)
/// at small x (a far neighbour), one division, and (D − r_p)(D + r_p) instead of D² − r_p².
///
/// Edge case, one rule for both users: a neighbour that reaches the central centre (D ≤ r_p, a
/// gap d_s ≤ −r_c, an overlap no valid packing or gap law gives) has no tangent cone; it is given
/// the hemisphere 2π, the formula's own value at D = r_p, so Ω is continuous and never exceeds
/// 2π. NaN inputs give NaN. Negative gaps above −r_c (JKR overlaps) are ordinary: the formula
/// holds for every D > r_p.
[[gnu::always_inline]] inline double solid_angle(double r_c, double r_p, double d_s) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const double D = r_c + r_p + d_s;
    if (D <= r_p) return two_pi;
    return two_pi * (r_p * r_p) / (D * (D + std::sqrt((D - r_p) * (D + r_p))));
}

}  // namespace sizetopo
