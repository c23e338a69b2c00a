// Sliding slot: linear spring–dashpot–slider for the tangential force.
#pragma once
#include <cmath>

#include "dem/contact_state.hpp"

namespace sizetopo::dem {

/// Rotates a stored tangential displacement into the current tangent plane keeping its length
/// (Luding 2008 eq. 17, as LAMMPS does; reference §2.2 step 1). A zero displacement stays zero.
template <class T> SIZETOPO_LANE void project_to_tangent_plane(V3<T>& xi, const V3<T>& n) {
    using namespace lanes;
    const T old_length2 = norm2(xi);
    xi = xi - dot(xi, n) * n;
    const T new_length2 = norm2(xi);
    const T factor = select(new_length2 > 0.0, lanes::sqrt(old_length2 / new_length2), splat<T>(1.0));
    xi = xi * factor;
}

/// Mindlin stiffness k_T = 8G*a, η_T = η_N, stored displacement ξ_s, Coulomb cap
/// F_s,crit = μ|F_ne + w·F_C x^{3/2} + 2F_C| with w = 0 (Marshall 2009 eq. 43, Thornton 1991)
/// or w = 3 (the seed's printed Eq. 2: 4x³ − x^{3/2} = 4x³ − 4x^{3/2} + 3x^{3/2}). On slip the
/// spring is reset to match the capped force (Luding 2008 eq. 20). Reference §2.2.
struct SlidingMindlin {
    static constexpr const char* keyword = "mindlin";
    static constexpr bool has_stiffness = true;
    template <class T>
    SIZETOPO_LANE static void evaluate(const ModelCoefficients& c, const CoefficientLanes<T>& p, const NormalState<T>& s,
                                       T eta, const V3<T>& n, const V3<T>& slip_velocity, double dt, V3<T>& xi,
                                       SlidingState<T>& out) {
        using namespace lanes;
        out.stiffness = 8.0 * p.effective_shear_modulus * s.contact_radius;
        out.damping = eta;
        project_to_tangent_plane(xi, n);
        xi = xi + slip_velocity * splat<T>(dt);
        V3<T> force = -out.stiffness * xi - eta * slip_velocity;
        out.limit = c.friction * lanes::abs(s.elastic_force + c.seed_limit_weight * p.pulloff_force * s.radius_ratio_15 +
                                            2.0 * p.pulloff_force);
        const T magnitude2 = norm2(force);
        const auto slips = magnitude2 > out.limit * out.limit;
        out.at_limit = both(out.limit > 0.0, magnitude2 >= (at_limit_fraction * at_limit_fraction) * (out.limit * out.limit));
        if (any(slips)) {  // rare in a bed at rest: the root and divisions only then
            force = select(slips, force * (out.limit / lanes::sqrt(magnitude2)), force);
            const T inverse_stiffness = select(out.stiffness > 0.0, 1.0 / out.stiffness, splat<T>(0.0));
            xi = select(slips, -(force + eta * slip_velocity) * inverse_stiffness, xi);
        }
        out.force = force;
        out.energy = 0.5 * out.stiffness * norm2(xi);
    }
};

/// No tangential force.
struct SlidingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool has_stiffness = false;
    template <class T>
    SIZETOPO_LANE static void evaluate(const ModelCoefficients&, const CoefficientLanes<T>&, const NormalState<T>&, T eta,
                                       const V3<T>&, const V3<T>&, double, V3<T>&, SlidingState<T>& out) {
        const T zero = lanes::splat<T>(0.0);
        out = SlidingState<T>{{zero, zero, zero}, zero, eta, zero, zero, zero > zero};
    }
};

}  // namespace sizetopo::dem
