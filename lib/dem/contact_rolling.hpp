// Rolling slot: linear spring–slider for the rolling resistance torque.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"
#include "dem/contact_sliding.hpp"

namespace sizetopo::dem {

/// k_R = 4F_C x^{3/2} (torque per rolling displacement), ξ_L += v_L Δt after the tangent-plane
/// projection, M_r,i = k_R n × ξ_L, capped at M_r,crit = k_R θ_crit R, i.e. |ξ_L| ≤ θ_crit R
/// (seed Eqs. 1, 3 — the seed's minus sign is a direction; Marshall 2009; Dominik & Tielens
/// 1995; reference §2.4). No rolling dashpot, as in the seed.
struct RollingMarshall {
    static constexpr const char* keyword = "marshall";
    static constexpr bool needs_cohesion = true;
    static Vec3 evaluate(const ModelCoefficients& c, const PairCoefficients& p, const NormalState& s,
                         const Vec3& n, const Vec3& rolling_velocity, double dt, Vec3& xi, double& energy) {
        const double stiffness = 4.0 * p.pulloff_force * s.radius_ratio_15;
        project_to_tangent_plane(xi, n);
        xi += rolling_velocity * dt;
        const double cap = c.critical_rolling_angle * p.effective_radius;
        const double length2 = xi.squaredNorm();
        if (length2 > cap * cap) xi *= cap / std::sqrt(length2);
        // Work of the torque pair is −M·(Ω_i − Ω_j) = (k_R/R) ξ·v_L, so the stored energy is
        // ½(k_R/R)|ξ_L|².
        energy = 0.5 * stiffness / p.effective_radius * xi.squaredNorm();
        return stiffness * n.cross(xi);
    }
};

/// No rolling resistance.
struct RollingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool needs_cohesion = false;
    static Vec3 evaluate(const ModelCoefficients&, const PairCoefficients&, const NormalState&, const Vec3&,
                         const Vec3&, double, Vec3&, double& energy) {
        energy = 0.0;
        return Vec3::Zero();
    }
};

}  // namespace sizetopo::dem
