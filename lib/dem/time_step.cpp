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

TimeStep default_time_step(const ContactModel& model, const PairCoefficients& pc, double smallest_radius,
                           double speed, double user_dt) {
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
        consider(t.jkr_time / 30.0, "jkr");
        if (speed > 0.0) {
            t.approach_time = pc.critical_overlap / speed;
            consider(0.05 * t.approach_time, "approach");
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

}  // namespace sizetopo::dem
