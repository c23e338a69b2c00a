// JKR contact in normalised form: closed-form contact radius a(δ), force, elastic energy, key points.
#pragma once
#include <cmath>

#include "dem/lanes.hpp"

namespace sizetopo::dem::jkr {

// Normalised variables (Johnson, Kendall & Roberts 1971; docs/dem-model.md, "Normal slot"): x = a/a0, D = δ/δ_C, force in units of
// F_C = 3πγR, energy in units of F_C δ_C.

/// 6^{1/3}, the constant of the normalised overlap law.
inline const double cbrt6 = std::cbrt(6.0);
/// 6^{−1/3} as a literal, so that multiplying by it folds into the code (tests check it).
constexpr double inverse_cbrt6 = 0.55032120814910444;

/// Overlap δ/δ_C of a contact of radius x = a/a0: 6^{1/3}(2x² − (4/3)x^{1/2})
/// (seed Eq. 1 with JKR 1971; reference §1.2).
inline double overlap_ratio(double x) { return cbrt6 * (2.0 * x * x - (4.0 / 3.0) * std::sqrt(x)); }

/// Elastic normal force F_ne/F_C = 4(x³ − x^{3/2}), positive repulsive (seed Eq. 1; Marshall 2009).
inline double force_ratio(double x) { return 4.0 * (x * x * x - x * std::sqrt(x)); }

/// Contact radius x = a/a0 at overlap D = δ/δ_C, stable branch (x ≥ 6^{−2/3}), valid for D ≥ −1.
/// Closed form of the depressed quartic z⁴ − 4z − 3D = 0 with x = 6^{−2/3}z² (Ferrari; reference
/// §1.4): no iteration, no cancellation, exact at the turning point D = −1.
double contact_radius_ratio(double D);
/// √x of the same root, by the closed form (x = z²·6^{−2/3}, so √x = z·6^{−1/3}).
double contact_radius_root(double D);

/// q = x^{1/4} at overlap D by Newton's method on q, for which the overlap law is the polynomial
/// g(q) = 6^{1/3}(2q⁸ − (4/3)q²) = D, started from `guess` (the previous time step's q). Every
/// power the contact law needs (x = q⁴, x^{3/2} = q⁶, and the x^{1/2}, x^{3/4} of the dashpots)
/// is then a product, with no root taken. g is convex and increasing on the stable branch
/// q > 6^{−1/6} = 0.742, so Newton converges monotonically after at most one overshoot to the
/// right, to machine precision in 1–3 steps for the change of D in one time step. Without a
/// guess (0), near the turning point (D = −1, where g' = 0; guess or result below 0.77, i.e.
/// D < −0.98) or if 4 steps do not converge, it uses the closed form. Stopping at
/// |Δq| < 1e-8 q leaves an error ≤ (g''/2g')Δq² < 1e-15 q.
/// Lane-wise (lanes.hpp) for the lanes in `wanted`; each lane stops on its own test, so a lane
/// gets the bits the scalar call gives. Other lanes: unspecified.
template <class T> [[gnu::always_inline]] inline T contact_radius_quarter(T D, T guess, lanes::Mask<T> wanted) {
    using namespace lanes;
    T q = guess, result = splat<T>(0.0);
    auto pending = both(wanted, guess > 0.77);
    auto closed_form = both(wanted, negate(guess > 0.77));
    for (int k = 0; k < 4 && any(pending); ++k) {
        const T q2 = q * q, q6 = q2 * q2 * q2;
        const T step = (2.0 * q6 * q2 - (4.0 / 3.0) * q2 - D * inverse_cbrt6) / (16.0 * q6 * q - (8.0 / 3.0) * q);
        const T next = q - step;
        q = select(pending, next, q);
        const auto converged = both(pending, abs(step) < 1e-8 * next);
        result = select(both(converged, next > 0.77), next, result);
        closed_form = either(closed_form, both(converged, negate(next > 0.77)));
        pending = both(pending, negate(converged));
    }
    closed_form = either(closed_form, pending);
    if (any(closed_form))
        for (int l = 0; l < width<T>; ++l)
            if (on(closed_form, l)) lane(result, l) = std::sqrt(contact_radius_root(lane(D, l)));
    return result;
}
inline double contact_radius_quarter(double D, double guess) { return contact_radius_quarter(D, guess, true); }

/// Elastic energy W(x)/(F_C δ_C) = ∫F_ne dδ = 4·6^{1/3}[(4/5)x⁵ − (4/3)x^{7/2} + x²/3] (our
/// integration of §1.2's parametric law; dW/dδ = F_ne). Defined up to a constant.
inline double energy_ratio(double x) {
    const double x2 = x * x;
    return 4.0 * cbrt6 * (0.8 * x2 * x2 * x - (4.0 / 3.0) * x2 * x * std::sqrt(x) + x2 / 3.0);
}

/// x at first touch, δ = 0: (2/3)^{2/3}; the force there is −8/9 F_C (the snap-in).
inline const double x_touch = std::cbrt(4.0 / 9.0);
/// x at the displacement-controlled rupture δ = −δ_C (Marshall 2009): 6^{−2/3}; F = −5/9 F_C.
inline const double x_rupture_marshall = 1.0 / std::cbrt(36.0);
/// x at the force minimum −F_C (load-control pull-off, where LAMMPS breaks): 2^{−2/3}.
inline const double x_force_minimum = 1.0 / std::cbrt(4.0);
/// Overlap ratio at the force minimum: −9^{−1/3} = −0.480750 (reference §1.3).
inline const double overlap_ratio_force_minimum = -1.0 / std::cbrt(9.0);
/// Overlap ratio at zero force (a contact at rest): 2·6^{1/3}/3 = 1.211414 (reference §1.1).
inline const double overlap_ratio_zero_force = 2.0 * std::cbrt(6.0) / 3.0;

}  // namespace sizetopo::dem::jkr
