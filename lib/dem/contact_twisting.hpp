// Twisting slot: linear spring–dashpot–slider for the torque about the contact normal.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// k_Q = k_T a²/2, η_Q = η_T a²/2, θ_t += Ω_t Δt, M_t = −k_Q θ_t − η_Q Ω_t, capped at
/// M_t,crit = c a F_s,crit with c = 3π/16 (seed Eqs. 1, 3; Marshall 2009 eqs. 30–34; LAMMPS
/// `twisting marshall` uses c = 2/3). On slip the spring is reset to match the capped torque,
/// keeping the sign of the trial torque (reference §2.3; LAMMPS uses the sign of Ω_t instead).
struct TwistingMarshall {
    static constexpr const char* keyword = "marshall";
    static constexpr bool needs_sliding_stiffness = true;
    static double evaluate(const ModelCoefficients& c, const NormalState& s, const SlidingState& sliding,
                           double twist_rate, double dt, double& theta, double& energy) {
        const double a2 = s.contact_radius * s.contact_radius;
        const double stiffness = 0.5 * sliding.stiffness * a2;
        const double damping = 0.5 * sliding.damping * a2;
        theta += twist_rate * dt;
        double torque = -stiffness * theta - damping * twist_rate;
        const double limit = c.twisting_prefactor * s.contact_radius * sliding.limit;
        if (std::abs(torque) > limit) {
            torque = std::copysign(limit, torque);
            theta = stiffness > 0.0 ? -(torque + damping * twist_rate) / stiffness : 0.0;
        }
        energy = 0.5 * stiffness * theta * theta;
        return torque;
    }
};

/// No twisting resistance.
struct TwistingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool needs_sliding_stiffness = false;
    static double evaluate(const ModelCoefficients&, const NormalState&, const SlidingState&, double, double,
                           double&, double& energy) {
        energy = 0.0;
        return 0.0;
    }
};

}  // namespace sizetopo::dem
