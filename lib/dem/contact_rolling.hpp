// Rolling slot: linear spring(–dashpot)–slider laws for the rolling resistance torque.
#pragma once
#include <cmath>

#include "dem/contact_sliding.hpp"
#include "dem/contact_state.hpp"

namespace sizetopo::dem {

/// k_R = 4F_C x^{3/2} (torque per rolling displacement), ξ_L += v_L Δt after the tangent-plane
/// projection, M_r,i = k_R n × ξ_L, capped at M_r,crit = k_R θ_crit R, i.e. |ξ_L| ≤ θ_crit R
/// (seed Eqs. 1, 3 — the seed's minus sign is a direction; Marshall 2009; Dominik & Tielens
/// 1995; reference §2.4).
/// Optional dashpot (not in the seed), the viscous partner of the spring as LAMMPS `rolling sds`
/// γ_roll: M_i += c n × v_L with c = β√(I* k_R/R), i.e. β/2 of critical damping of the rolling
/// mode I* θ'' = −k_R R θ. Without it the rolling modes of a deposited adhesive network oscillate
/// without loss and a bed never comes to rest (measured: the kinetic energy of a 30-sphere bed
/// stays at 1e-4 of the injected energy for 0.5 ms with β = 0 and decays exponentially with
/// β = 0.5). The dashpot is not capped; the cap bounds the spring.
struct RollingMarshall {
    static constexpr const char* keyword = "marshall";
    static constexpr bool needs_radius_ratio = true;
    template <class T>
    SIZETOPO_LANE static V3<T> evaluate(const ModelCoefficients& c, const CoefficientLanes<T>& p, const NormalState<T>& s,
                                        const V3<T>& n, const V3<T>& rolling_velocity, double dt, V3<T>& xi, T& energy,
                                        Mask<T>& at_limit) {
        using namespace lanes;
        const T stiffness = 4.0 * p.pulloff_force * s.radius_ratio_15;
        project_to_tangent_plane(xi, n);
        xi = xi + rolling_velocity * splat<T>(dt);
        const T cap = c.critical_rolling_angle * p.effective_radius;
        const T length2 = norm2(xi);
        const auto capped = length2 > cap * cap;
        at_limit = both(cap > 0.0, length2 >= (at_limit_fraction * at_limit_fraction) * (cap * cap));
        if (any(capped)) xi = select(capped, xi * (cap / lanes::sqrt(length2)), xi);
        // Work of the torque pair is −M·(Ω_i − Ω_j) = (k_R/R) ξ·v_L, so the stored energy is
        // ½(k_R/R)|ξ_L|².
        energy = 0.5 * stiffness / p.effective_radius * norm2(xi);
        if (c.rolling_damping > 0.0) {
            const T damping = c.rolling_damping * p.sqrt_rolling_inertia * s.radius_ratio_34;
            return cross(n, stiffness * xi + damping * rolling_velocity);
        }
        return stiffness * cross(n, xi);
    }
};

/// LAMMPS `pair granular` / `fix wall/gran granular` `rolling sds k_roll γ_roll μ_roll` (LAMMPS
/// documentation, pair_style granular, "rolling"; Wang et al., Particuology 23 (2015) 49, whose
/// rolling velocity it uses; algorithm as read in the 2021 src/GRANULAR/pair_granular.cpp, the
/// installed 29 Sep 2021 build; reference §5.1–5.2). A spring–dashpot–slider on the rolling
/// displacement with constant coefficients, in force units (N/m, N·s/m):
///   1. ξ_L is rotated into the current tangent plane keeping its length (Luding 2008 eq. 17),
///      skipped as LAMMPS does when k_roll|ξ_L·n| ≤ 1e-10 F_r,crit; then ξ_L += v_L Δt.
///   2. Trial force F_r = −k_roll ξ_L − γ_roll v_L.
///   3. Limit F_r,crit = μ_roll F_n,crit with F_n,crit = |F_ne + 2F_C|, the sliding slot's normal
///      force (F_ne elastic, F_C = 3πγR for JKR, 4πγR for DMT; LAMMPS uses |F_ne + F_damp| for
///      non-adhesive laws, here |F_ne|). Spring and dashpot are limited together: when |F_r| >
///      F_r,crit, F_r is scaled to F_r,crit and the spring reset to match, ξ_L = −(F_r +
///      γ_roll v_L)/k_roll (Luding 2008 eq. 20); with ξ_L = 0 the force is 0, as in LAMMPS.
///   4. Torque on i: M_r = R (−n) × F_r with R = r_i r_j/(r_i + r_j) (r_i on a wall); LAMMPS's
///      normal points from j to i, ours from i to j. So |M_r| ≤ R μ_roll F_n,crit.
/// Against Marshall's law (RollingMarshall): k_roll R plays k_R = 4F_C x^{3/2} (equal at x = 1
/// for k_roll = 4F_C/R = 12πγ), and the cap R μ_roll F_C|4x³ − 4x^{3/2} + 2| plays k_R θ_crit R
/// (equal at x = 1 for μ_roll = 2θ_crit). Defaults: ContactOptions. Stored energy ½k_roll|ξ_L|².
struct RollingSDS {
    static constexpr const char* keyword = "sds";
    static constexpr bool needs_radius_ratio = false;
    template <class T>
    SIZETOPO_LANE static V3<T> evaluate(const ModelCoefficients& c, const CoefficientLanes<T>& p, const NormalState<T>& s,
                                        const V3<T>& n, const V3<T>& rolling_velocity, double dt, V3<T>& xi, T& energy,
                                        Mask<T>& at_limit) {
        using namespace lanes;
        const T stiffness = splat<T>(c.rolling_stiffness), damping = p.rolling_gamma;
        const T limit = c.rolling_friction * lanes::abs(s.elastic_force + 2.0 * p.pulloff_force);
        V3<T> projected = xi;
        project_to_tangent_plane(projected, n);
        xi = select(stiffness * lanes::abs(dot(xi, n)) > 1e-10 * limit, projected, xi);
        xi = xi + rolling_velocity * splat<T>(dt);
        V3<T> force = -stiffness * xi - damping * rolling_velocity;
        const T magnitude2 = norm2(force);
        const auto over = magnitude2 > limit * limit;
        at_limit = both(limit > 0.0, magnitude2 >= (at_limit_fraction * at_limit_fraction) * (limit * limit));
        if (any(over)) {
            const T zero = splat<T>(0.0);
            const auto sprung = norm2(xi) > 0.0;
            const V3<T> capped = force * (limit / lanes::sqrt(magnitude2));
            xi = select(both(over, sprung), -(capped + damping * rolling_velocity) / stiffness, xi);
            force = select(over, select(sprung, capped, V3<T>{zero, zero, zero}), force);
        }
        energy = 0.5 * stiffness * norm2(xi);
        return p.effective_radius * cross(force, n);  // R (−n) × F_r
    }
};

/// No rolling resistance.
struct RollingNone {
    static constexpr const char* keyword = "none";
    static constexpr bool needs_radius_ratio = false;
    template <class T>
    SIZETOPO_LANE static V3<T> evaluate(const ModelCoefficients&, const CoefficientLanes<T>&, const NormalState<T>&,
                                        const V3<T>&, const V3<T>&, double, V3<T>&, T& energy, Mask<T>& at_limit) {
        const T zero = lanes::splat<T>(0.0);
        energy = zero;
        at_limit = zero > zero;
        return {zero, zero, zero};
    }
};

}  // namespace sizetopo::dem
