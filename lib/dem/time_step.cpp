// Default time step from the Rayleigh, JKR and approach time scales.
#include "dem/time_step.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace sizetopo::dem {

double rayleigh_time(double radius, const Material& m) {
    return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus()) /
           (0.1631 * m.poisson_ratio + 0.8766);
}

double jkr_time(const PairCoefficients& pc) {
    if (!(pc.pulloff_force > 0.0)) return 0.0;
    return std::sqrt(pc.effective_mass * pc.critical_overlap / pc.pulloff_force);
}

double hertz_contact_time(const PairCoefficients& pc, double speed) {
    return 2.868 * std::pow(pc.effective_mass * pc.effective_mass /
                                (pc.effective_radius * pc.effective_modulus * pc.effective_modulus * speed),
                            0.2);
}

namespace {

/// The candidates of both rules: T_R/20, τ_C/`jkr_divisor`, with `approach` the approach criterion
/// 0.05 δ_C/v; without adhesion the Hertz contact time t_c(v)/50. Every candidate is recorded.
TimeStep candidates(const ContactModel& model, const PairCoefficients& pc, double smallest_radius, double speed,
                    double user_dt, double jkr_divisor, bool approach) {
    TimeStep t;
    t.rayleigh_time = rayleigh_time(smallest_radius, model.particle_material());
    t.dt = t.rayleigh_time / 20.0;
    t.criterion = "rayleigh";
    auto consider = [&](double candidate, const char* name) {
        if (candidate > 0.0 && candidate < t.dt) {
            t.dt = candidate;
            t.criterion = name;
        }
    };
    if (pc.pulloff_force > 0.0) {
        t.jkr_time = jkr_time(pc);
        consider(t.jkr_time / jkr_divisor, "jkr");
        if (speed > 0.0) {
            t.approach_time = pc.critical_overlap / speed;
            if (approach) consider(0.05 * t.approach_time, "approach");
        }
    } else if (speed > 0.0) {
        t.hertz_time = hertz_contact_time(pc, speed);
        consider(t.hertz_time / 50.0, "hertz");
    }
    if (user_dt > 0.0) {
        t.dt = user_dt;
        t.criterion = "user";
    }
    return t;
}

}  // namespace

TimeStep default_time_step(const ContactModel& model, const PairCoefficients& pc, double smallest_radius,
                           double speed, double user_dt) {
    return candidates(model, pc, smallest_radius, speed, user_dt, 30.0, true);
}

TimeStep bed_time_step(const ContactModel& model, const PairCoefficients& pc, double smallest_radius, double speed,
                       double user_dt) {
    return candidates(model, pc, smallest_radius, speed, user_dt, 10.0, false);
}

}  // namespace sizetopo::dem
