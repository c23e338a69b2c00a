// Velocity-Verlet integration of translation and rotation (as LAMMPS fix nve/sphere).
#pragma once
#include <vector>

#include "dem/particles.hpp"

namespace sizetopo::dem {

/// One step is first_half() (kick ½Δt, drift Δt), then the caller recomputes forces and
/// torques at the new positions, then second_half() (kick ½Δt). Forces are evaluated with the
/// half-step velocities, as in LAMMPS; `synchronized_velocities` gives the alternative.
class Integrator {
public:
    Integrator(double dt, const Vec3& gravity) : dt_(dt), gravity_(gravity) {}

    double dt() const { return dt_; }
    const Vec3& gravity() const { return gravity_; }

    /// v += ½Δt (F/m + g), Ω += ½Δt τ/I, x += Δt v.
    void first_half(Particles& p) const;
    /// v += ½Δt (F/m + g), Ω += ½Δt τ/I with the new forces.
    void second_half(Particles& p) const;

    /// Full-step estimates v(t+Δt) ≈ v(t+½Δt) + ½Δt(F(t)/m + g) (and Ω likewise), computed after
    /// first_half() and before forces are cleared, so contact springs and dashpots see
    /// velocities synchronous with the positions (the inconsistency of LAMMPS PR #4351 and Vyas
    /// et al. 2025; reference §2.6). Fixed particles keep their velocities.
    void synchronized_velocities(const Particles& p, std::vector<Vec3>& v, std::vector<Vec3>& w) const;

private:
    double dt_;
    Vec3 gravity_;
};

}  // namespace sizetopo::dem
