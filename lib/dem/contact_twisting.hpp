// Twisting slot: linear spring–dashpot–slider for the torque about the contact normal.
#pragma once
#include <cmath>

#include "dem/contact_state.hpp"

namespace sizetopo::dem {

/// k_Q = k_T a²/2, η_Q = η_T a²/2, θ_t += Ω_t Δt, M_t = −k_Q θ_t − η_Q Ω_t, capped at
/// M_t,crit = c a F_s,crit with c = 3π/16 (seed Eqs. 1, 3; Marshall 2009 eqs. 30–34; LAMMPS
/// `twisting marshall` uses c = 2/3). On slip the spring is reset to match the capped torque,
/// keeping the sign of the trial torque (reference §2.3; LAMMPS uses the sign of Ω_t instead).
struct TwistingMarshall {
    static constexpr const char* keyword = "marshall";
    static constexpr bool needs_sliding_stiffness = true;
    template <class T>
    SIZETOPO_LANE static T evaluate(const ModelCoefficients& c, const NormalState<T>& s, const SlidingState<T>& sliding,
                                    T twist_rate, double dt, T& theta, T& energy, Mask<T>& at_limit) {
        using namespace lanes;
        const T a2 = s.contact_radius * s.contact_radius;
        const T stiffness = 0.5 * sliding.stiffness * a2;
        const T damping = 0.5 * sliding.damping * a2;
        theta = theta + twist_rate * dt;
        T torque = -stiffness * theta - damping * twist_rate;
        const T limit = c.twisting_prefactor * s.contact_radius * sliding.limit;
        const auto slips = lanes::abs(torque) > limit;
        at_limit = both(limit > 0.0, lanes::abs(torque) >= at_limit_fraction * limit);
        if (any(slips)) {
            torque = select(slips, lanes::copysign(limit, torque), torque);
            const T reset = select(stiffness > 0.0, -(torque + damping * twist_rate) / stiffness, splat<T>(0.0));
            theta = select(slips, reset, theta);
        }
        energy = 0.5 * stiffness * theta * theta;
        return torque;
    }
};

/// No twisting resistance.
struct TwistingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool needs_sliding_stiffness = false;
    template <class T>
    SIZETOPO_LANE static T evaluate(const ModelCoefficients&, const NormalState<T>&, const SlidingState<T>&, T, double,
                                    T&, T& energy, Mask<T>& at_limit) {
        energy = lanes::splat<T>(0.0);
        at_limit = energy > energy;
        return lanes::splat<T>(0.0);
    }
};

}  // namespace sizetopo::dem
