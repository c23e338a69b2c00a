// Material properties and the pair mixing rules of the contact model (E*, G*).
#pragma once
#include <cmath>
#include <limits>
#include <numbers>

namespace sizetopo::dem {

/// Elastic and adhesive properties of one material, in one consistent unit system.
struct Material {
    double youngs_modulus = 1.0e8;   ///< E; +infinity means rigid (a wall)
    double poisson_ratio = 0.33;     ///< ν
    double surface_energy = 0.015;   ///< γ (work of adhesion w = 2γ)
    double density = 2500.0;         ///< ρ

    double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
    static Material rigid(double poisson_ratio) {
        Material m;
        m.youngs_modulus = std::numeric_limits<double>::infinity();
        m.poisson_ratio = poisson_ratio;
        return m;
    }
};

/// Effective modulus: 1/E* = (1−ν_i²)/E_i + (1−ν_j²)/E_j (reference, notation; Johnson 1985).
inline double effective_modulus(const Material& a, const Material& b) {
    return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                  (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

/// Effective shear modulus: 1/G* = 2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j (reference,
/// notation; equals LAMMPS mix_stiffnessG).
inline double effective_shear_modulus(const Material& a, const Material& b) {
    return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                  2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// Mass of a sphere of radius r.
inline double sphere_mass(double radius, double density) {
    return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

}  // namespace sizetopo::dem
