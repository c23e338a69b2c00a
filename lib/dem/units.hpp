// Scaled units of the DEM: lengths ~ r_p0, forces ~ F_C, masses ~ one particle; SI at the edges.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"
#include "dem/material.hpp"

namespace sizetopo::dem {

/// A unit system given by its length, mass and force units in SI; time follows as √(M L/F).
/// Inside the DEM every quantity is divided by its unit, so the hot loop sees numbers near 1.
struct ScaledUnits {
    double length = 1.0;  ///< m
    double mass = 1.0;    ///< kg
    double force = 1.0;   ///< N

    double time() const { return std::sqrt(mass * length / force); }
    double velocity() const { return length / time(); }
    double acceleration() const { return length / (time() * time()); }
    double angular_velocity() const { return 1.0 / time(); }
    double energy() const { return force * length; }
    double torque() const { return force * length; }
    double stiffness() const { return force / length; }
    double pressure() const { return force / (length * length); }
    double surface_energy() const { return force / length; }
    double density() const { return mass / (length * length * length); }
    double damping_coefficient() const { return force / velocity(); }  ///< force per velocity (N·s/m)

    /// The units of a bed of radius-r0 spheres: length r0, mass of one sphere, force the pull-off
    /// force 3πγ(r0/2) of an equal pair — or, without adhesion, the Hertz force E* r0² 10⁻⁴ at
    /// a typical overlap 10⁻³ r0 (reference §3.3).
    static ScaledUnits for_particles(double r0, const Material& m) {
        ScaledUnits u;
        u.length = r0;
        u.mass = sphere_mass(r0, m.density);
        const double e_pair = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
        u.force = m.surface_energy > 0.0 ? 3.0 * std::numbers::pi * m.surface_energy * 0.5 * r0
                                         : 1.0e-4 * e_pair * r0 * r0;
        return u;
    }

    /// A material expressed in these units (E, γ, ρ scaled; ν unchanged; rigid stays rigid).
    Material scale(const Material& si) const {
        Material m = si;
        m.youngs_modulus = si.youngs_modulus / pressure();
        m.surface_energy = si.surface_energy / surface_energy();
        m.density = si.density / density();
        return m;
    }
    /// Contact options expressed in these units (only `rolling sds`'s k_roll and γ_roll carry
    /// units; NaN, "derived", stays NaN).
    ContactOptions scale(const ContactOptions& si) const {
        ContactOptions o = si;
        o.rolling_stiffness = si.rolling_stiffness / stiffness();
        o.rolling_gamma = si.rolling_gamma / damping_coefficient();
        return o;
    }
};

}  // namespace sizetopo::dem
