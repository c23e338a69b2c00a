// What the slots of the contact law read and write, one contact per lane (lanes.hpp): the pair's
// coefficients, its history, and the intermediate states one slot passes to the next.
#pragma once
#include "dem/contact_model.hpp"
#include "dem/lanes.hpp"
#include "dem/pair_table.hpp"

namespace sizetopo::dem {

using lanes::Mask;
using lanes::V3;

/// The PairCoefficients a step reads (SIZETOPO_STEP_COEFFICIENTS) and the lever factor of the
/// contact plane: 1 for a pair (half the overlap from each centre), 2 for a wall (the plane is the
/// wall itself).
template <class T> struct CoefficientLanes {
#define SIZETOPO_FIELD(name) T name;
    SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
    T wall_factor;
};
/// ContactHistory by lane.
template <class T> struct HistoryLanes {
    V3<T> sliding, rolling;
    T twist, jkr_guess;
    Mask<T> touching;
};

/// A slot reports its contact "at its limit" (sliding, twisting or rolling) when the trial force,
/// torque or displacement reaches this fraction of its cap (and the cap is positive). Not exactly
/// 1: a report re-evaluates the dashpots with the full-step velocities (System::report_contacts),
/// so a spring the step capped can read slightly below its cap there.
inline constexpr double at_limit_fraction = 0.999;

/// Quantities of the normal law at one overlap; filled by the normal slot, read by the others.
template <class T> struct NormalState {
    T overlap;
    T radius_ratio;     ///< x = a/a0 (0 without adhesion)
    T radius_ratio_15;  ///< x^{3/2}, shared by the force, sliding limit and rolling stiffness
    T radius_ratio_34;  ///< x^{3/4}, for the rolling dashpot
    T contact_radius;   ///< a
    T elastic_force;    ///< F_ne
    T stiffness;        ///< k_N = (4/3)E*a
    T sqrt_stiffness;   ///< √k_N, for the dashpot
    T energy;
};
/// Output of the sliding slot, read by twisting.
template <class T> struct SlidingState {
    V3<T> force;   ///< on i
    T stiffness;   ///< k_T
    T damping;     ///< η_T
    T limit;       ///< F_s,crit
    T energy;
    Mask<T> at_limit;  ///< the force is at its cap (at_limit_fraction)
};
/// Relative kinematics of a contact (docs/dem-model.md, "Kinematics"; Marshall 2009).
template <class T> struct KinematicsLanes {
    V3<T> slip_velocity;     ///< v_s, tangential part of the contact-point velocity of i rel. to j
    V3<T> rolling_velocity;  ///< v_L
    T twist_rate;            ///< Ω_t = (Ω_i − Ω_j)·n
    T normal_velocity;       ///< (v_i − v_j)·n, positive approaching
    T lever_i, lever_j;      ///< lever arms of the sliding torques
};

/// One contact's coefficients and history as scalar lanes (the report path and the floor).
inline CoefficientLanes<double> coefficient_lanes(const PairCoefficients& pc) {
    CoefficientLanes<double> c;
#define SIZETOPO_FIELD(name) c.name = pc.name;
    SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
    c.wall_factor = pc.wall ? 2.0 : 1.0;
    return c;
}
inline HistoryLanes<double> history_lanes(const ContactHistory& h) {
    return {lanes::from(h.sliding), lanes::from(h.rolling), h.twist, h.jkr_guess, h.touching};
}
inline ContactHistory to_history(const HistoryLanes<double>& h) {
    ContactHistory r;
    r.sliding = lanes::to_vec(h.sliding);
    r.rolling = lanes::to_vec(h.rolling);
    r.twist = h.twist;
    r.jkr_guess = h.jkr_guess;
    r.touching = h.touching;
    return r;
}

}  // namespace sizetopo::dem
