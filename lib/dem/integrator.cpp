// Velocity-Verlet integrator (translation and rotation of spheres, no orientation tracking).
#include "dem/integrator.hpp"

#include "dem/parallel.hpp"

#include <cmath>

namespace sizetopo::dem {

// Each particle is updated on its own, so threads cannot change the result.

void Integrator::first_half(Particles& p) const {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) first_half(p, i);
}

void Integrator::second_half(Particles& p) const {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) second_half(p, i);
}

void Integrator::synchronized_velocities(const Particles& p, std::vector<Vec3>& v, std::vector<Vec3>& w) const {
    v.resize(p.size());
    w.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) synchronized_velocity(p, i, v[i], w[i]);
}

void Integrator::local_damping(Particles& p, double lambda, const std::vector<std::uint16_t>& engaged) const {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
        if (engaged[i] != 0) local_damping(p, i, lambda);
}

void Integrator::local_damping(const Particles& p, std::size_t i, double lambda, Vec3& f, Vec3& t) const {
    if (p.fixed[i]) return;
    const double half = 0.5 * dt_;
    const Vec3 weight = p.mass[i] * gravity_;
    const Vec3 unbalanced = f + weight;
    const double power = unbalanced.dot(p.velocity[i] + (half * p.inverse_mass[i]) * unbalanced);
    if (power != 0.0) f = unbalanced * (1.0 - std::copysign(lambda, power)) - weight;
    const Vec3 torque = t;
    const double spin_power = torque.dot(p.angular_velocity[i] + (half * p.inverse_inertia[i]) * torque);
    if (spin_power != 0.0) t = torque * (1.0 - std::copysign(lambda, spin_power));
}

}  // namespace sizetopo::dem
