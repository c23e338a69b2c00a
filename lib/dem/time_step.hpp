// The default DEM time step and the criterion that chose it (docs/dem-model.md, "Integration and time step").
#pragma once
#include <string>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// A time step with the criterion that set it and every candidate, for the output record.
struct TimeStep {
    double dt = 0;
    std::string criterion;       ///< "rayleigh", "jkr", "approach", "hertz" or "user"
    double rayleigh_time = 0;    ///< T_R of the smallest particle
    double jkr_time = 0;         ///< τ_C of the reference pair (0 without adhesion)
    double approach_time = 0;    ///< δ_C/U0 (0 without adhesion or speed)
    double hertz_time = 0;       ///< Hertz contact duration at U0 (only without adhesion)
};

/// Rayleigh time T_R = π r √(ρ/G)/(0.1631ν + 0.8766) (reference §2.6).
double rayleigh_time(double radius, const Material& m);
/// JKR time τ_C = √(m* δ_C/F_C) (reference §2.6).
double jkr_time(const PairCoefficients& pc);
/// Hertz contact duration t_c = 2.868 (m*²/(R E*² v))^{1/5} (Johnson 1985, §11.4).
double hertz_contact_time(const PairCoefficients& pc, double speed);

/// Δt = min(T_R/20, τ_C/30, 0.05 δ_C/U0) — the bound for 1 % accuracy in e near sticking found
/// with LAMMPS (reference §2.6) — using the smallest particle for T_R and the pair `pc` (the
/// smallest pair) for τ_C and δ_C. Without adhesion: min(T_R/20, t_c(U0)/50). A positive
/// `user_dt` overrides it (criterion "user"); the candidates are still recorded.
TimeStep default_time_step(const ContactModel& model, const PairCoefficients& pc, double smallest_radius,
                           double speed, double user_dt = 0.0);
/// The step of a deposition: Δt = min(T_R/20, τ_C/10) without the approach criterion (without
/// adhesion as default_time_step). A bed's outcome depends on the sticking speed and on
/// restitution far from it, which this step reproduces to 0.5 % and 3 % against the collision
/// step, while the approach criterion at U0 would make the step up to 57× smaller where U0 is
/// far above the sticking speed (docs/notes/2026-12-21-protocol.md, the time step).
TimeStep bed_time_step(const ContactModel& model, const PairCoefficients& pc, double smallest_radius, double speed,
                       double user_dt = 0.0);

}  // namespace sizetopo::dem
