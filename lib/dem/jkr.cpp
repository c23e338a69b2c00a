// Closed-form JKR contact radius (docs/dem-model.md, "Normal slot": the root of z^4 - 4z - 3D = 0).
#include "dem/jkr.hpp"

#include <algorithm>

namespace sizetopo::dem::jkr {

double contact_radius_root(double D) {
    // Ferrari's method for z⁴ − 4z − 3D = 0; m is the real root of the resolvent cubic
    // m³ + 3Dm − 2 = 0 written as 2/(k + D + D²/k), which avoids the cancellation of Cardano's
    // u − D/u for small and for large D (reference §1.4, steps 1–5).
    const double s = std::sqrt(std::max(0.0, 1.0 + D * D * D));
    const double k = std::cbrt((1.0 + s) * (1.0 + s));
    const double m = 2.0 / (k + D + D * D / k);
    const double q = std::sqrt(2.0 * m);
    const double z = 0.5 * (q + std::sqrt(std::max(0.0, 8.0 / q - 2.0 * m)));
    static const double inv_cbrt6 = 1.0 / std::cbrt(6.0);
    return z * inv_cbrt6;
}

double contact_radius_ratio(double D) {
    const double root = contact_radius_root(D);
    return root * root;
}

}  // namespace sizetopo::dem::jkr
