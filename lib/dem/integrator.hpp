// Velocity-Verlet integration of translation and rotation (as LAMMPS fix nve/sphere).
#pragma once
#include <cstdint>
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
    /// The same for particle i alone, for a caller that fuses them with its own per-particle loop
    /// (deposit's System: one pass over the particles instead of two). Fixed particles stay.
    /// Always inlined: they are most of a step's per-particle pass.
    [[gnu::always_inline]] void first_half(Particles& p, std::size_t i) const {
        first_half(p, i, p.force[i], p.torque[i]);
    }
    [[gnu::always_inline]] void second_half(Particles& p, std::size_t i) const {
        second_half(p, i, p.force[i], p.torque[i]);
    }
    /// The same with the force f and torque t given (the caller's registers, not reloaded).
    [[gnu::always_inline]] void first_half(Particles& p, std::size_t i, const Vec3& f, const Vec3& t) const {
        if (p.fixed[i]) return;
        const double half = 0.5 * dt_;
        const Vec3 v = p.velocity[i] + half * (f * p.inverse_mass[i] + gravity_);
        p.velocity[i] = v;
        p.angular_velocity[i] += (half * p.inverse_inertia[i]) * t;
        p.position[i] += dt_ * v;
    }
    [[gnu::always_inline]] void second_half(Particles& p, std::size_t i, const Vec3& f, const Vec3& t) const {
        if (p.fixed[i]) return;
        const double half = 0.5 * dt_;
        p.velocity[i] += half * (f * p.inverse_mass[i] + gravity_);
        p.angular_velocity[i] += (half * p.inverse_inertia[i]) * t;
    }
    /// second_half then the next step's first_half with the same f and t, each value loaded and
    /// stored once; the same operations in the same order, so the same bits.
    [[gnu::always_inline]] void between_steps(Particles& p, std::size_t i, const Vec3& f, const Vec3& t) const {
        if (p.fixed[i]) return;
        const double half = 0.5 * dt_;
        const Vec3 kick = half * (f * p.inverse_mass[i] + gravity_);
        const Vec3 spin = (half * p.inverse_inertia[i]) * t;
        const Vec3 v = (p.velocity[i] + kick) + kick;
        p.velocity[i] = v;
        p.angular_velocity[i] = (p.angular_velocity[i] + spin) + spin;
        p.position[i] += dt_ * v;
    }

    /// Full-step estimates v(t+Δt) ≈ v(t+½Δt) + ½Δt(F(t)/m + g) (and Ω likewise), computed after
    /// first_half() and before forces are cleared, so contact springs and dashpots see
    /// velocities synchronous with the positions (the inconsistency of LAMMPS PR #4351 and Vyas
    /// et al. 2025; reference §2.6). Fixed particles keep their velocities.
    void synchronized_velocities(const Particles& p, std::vector<Vec3>& v, std::vector<Vec3>& w) const;
    /// The same for particle i alone.
    void synchronized_velocity(const Particles& p, std::size_t i, Vec3& v, Vec3& w) const {
        if (p.fixed[i]) {
            v = p.velocity[i];
            w = p.angular_velocity[i];
            return;
        }
        const double half = 0.5 * dt_;
        v = p.velocity[i] + half * (p.force[i] * p.inverse_mass[i] + gravity_);
        w = p.angular_velocity[i] + (half * p.inverse_inertia[i]) * p.torque[i];
    }

    /// Cundall's local non-viscous damping (Cundall 1987; Itasca PFC "local damping"; Yade
    /// NewtonIntegrator `damping`, after Chareyre 2005; Aspherix `cundall_damping`), in the
    /// rotation-invariant form of Aspherix: the unbalanced force F + mg of particle k becomes
    /// (F + mg)(1 − λ sgn((F + mg)·v)), the torque T becomes T(1 − λ sgn(T·Ω)), with v, Ω the
    /// on-step estimates v + ½Δt(F/m + g), Ω + ½Δt T/I (as Yade). Applied, after the forces of a
    /// step are computed and before its second kick, to the particles with engaged[k] > 0 only.
    /// It vanishes at static equilibrium (F + mg = 0, T = 0), so it cannot move the equilibrium;
    /// on a conservative 1-D oscillation it keeps U(A')/U(A) = (1 − λ)/(1 + λ) between successive
    /// turning points A, A' (the force does (1 − λ) of the work while it accelerates, (1 + λ)
    /// while it decelerates), for any stiffness and any mass: it damps the slow, heavy collective
    /// modes of a bed as strongly as the fast ones.
    void local_damping(Particles& p, double lambda, const std::vector<std::uint16_t>& engaged) const;
    /// The same for particle i (engaged).
    void local_damping(Particles& p, std::size_t i, double lambda) const {
        local_damping(p, i, lambda, p.force[i], p.torque[i]);
    }
    /// The same on the force f and torque t given (particle i's, not yet stored).
    void local_damping(const Particles& p, std::size_t i, double lambda, Vec3& f, Vec3& t) const;

private:
    double dt_;
    Vec3 gravity_;
};

}  // namespace sizetopo::dem
