// Sliding slot: linear spring–dashpot–slider for the tangential force.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// Rotates a stored tangential displacement into the current tangent plane keeping its length
/// (Luding 2008 eq. 17, as LAMMPS does; reference §2.2 step 1).
inline void project_to_tangent_plane(Vec3& xi, const Vec3& n) {
    const double old_length2 = xi.squaredNorm();
    if (old_length2 == 0.0) return;
    xi -= xi.dot(n) * n;
    const double new_length2 = xi.squaredNorm();
    if (new_length2 > 0.0) xi *= std::sqrt(old_length2 / new_length2);
}

/// Mindlin stiffness k_T = 8G*a, η_T = η_N, stored displacement ξ_s, Coulomb cap
/// F_s,crit = μ|F_ne + w·F_C x^{3/2} + 2F_C| with w = 0 (Marshall 2009 eq. 43, Thornton 1991)
/// or w = 3 (the seed's printed Eq. 2: 4x³ − x^{3/2} = 4x³ − 4x^{3/2} + 3x^{3/2}). On slip the
/// spring is reset to match the capped force (Luding 2008 eq. 20). Reference §2.2.
struct SlidingMindlin {
    static constexpr const char* keyword = "mindlin";
    static constexpr bool has_stiffness = true;
    static void evaluate(const ModelCoefficients& c, const PairCoefficients& p, const NormalState& s,
                         double eta, const Vec3& n, const Vec3& slip_velocity, double dt, Vec3& xi,
                         SlidingState& out) {
        out.stiffness = 8.0 * p.effective_shear_modulus * s.contact_radius;
        out.damping = eta;
        project_to_tangent_plane(xi, n);
        xi += slip_velocity * dt;
        Vec3 force = -out.stiffness * xi - eta * slip_velocity;
        out.limit = c.friction * std::abs(s.elastic_force + c.seed_limit_weight * p.pulloff_force * s.radius_ratio_15 +
                                          2.0 * p.pulloff_force);
        const double magnitude2 = force.squaredNorm();
        if (magnitude2 > out.limit * out.limit) {
            force *= out.limit / std::sqrt(magnitude2);
            if (out.stiffness > 0.0)
                xi = -(force + eta * slip_velocity) / out.stiffness;
            else
                xi.setZero();
        }
        out.force = force;
        out.energy = 0.5 * out.stiffness * xi.squaredNorm();
    }
};

/// No tangential force.
struct SlidingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool has_stiffness = false;
    static void evaluate(const ModelCoefficients&, const PairCoefficients&, const NormalState&, double eta,
                         const Vec3&, const Vec3&, double, Vec3&, SlidingState& out) {
        out = SlidingState{};
        out.damping = eta;
    }
};

}  // namespace sizetopo::dem
