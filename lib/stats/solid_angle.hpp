// Solid angle a neighbour occupies as seen from the centre of the central sphere (paper Eq. 4).
#pragma once
#include <cmath>

namespace sizetopo::stats {

/// Omega(r_c, r_p, d_s) = 2 pi (1 - sqrt(D^2 - r_p^2)/D), D = r_c + r_p + d_s (paper Eq. 4; the
/// tangent cone of the neighbour, paper Eq. 4; docs/model.md, One cell (iv)), in the cancellation-free form
/// 2 pi x^2 / (1 + sqrt(1 - x^2)), x = r_p / D. Overlaps deep enough that the central centre lies
/// inside the neighbour (D <= r_p) give the hemisphere limit 2 pi.
inline double solid_angle_eq4(double r_c, double r_p, double d_s) {
    constexpr double two_pi = 6.283185307179586476925;
    const double distance = r_c + r_p + d_s;
    if (distance <= r_p) return two_pi;
    const double x = r_p / distance;
    return two_pi * x * x / (1.0 + std::sqrt(1.0 - x * x));
}

}  // namespace sizetopo::stats
