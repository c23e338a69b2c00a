// The validation case of docs/notes/dem-model-validation.md, "Validation": equal spheres r = 10 µm, SI units.
#pragma once
#include "dem/contact_model.hpp"
#include "dem/material.hpp"

#include "core/vec.hpp"

namespace sizetopo::dem::testing {

inline Material glass_like() {  // ρ = 2500, γ = 0.015, E = 1e8, ν = 0.33 (reference §6)
    Material m;
    m.youngs_modulus = 1.0e8;
    m.poisson_ratio = 0.33;
    m.surface_energy = 0.015;
    m.density = 2500.0;
    return m;
}
inline constexpr double radius = 10e-6;
inline double mass() { return sphere_mass(radius, glass_like().density); }

/// Separation x_j − x_i along +x for overlap δ of the reference pair.
inline Vec3 at_overlap(double delta) { return Vec3(2 * radius - delta, 0, 0); }
inline const Vec3 zero = Vec3::Zero();

inline ContactOptions undamped() {
    ContactOptions o;
    o.damping_alpha = 0.0;
    return o;
}

}  // namespace sizetopo::dem::testing
