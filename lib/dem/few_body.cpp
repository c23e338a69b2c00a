// FewBodySystem: all-pairs force evaluation and velocity-Verlet stepping.
#include "dem/few_body.hpp"

#include "core/error.hpp"

namespace sizetopo::dem {

FewBodySystem::FewBodySystem(const ContactModel& model, double dt, const Vec3& gravity)
    : model_(model), integrator_(dt, gravity) {}

std::size_t FewBodySystem::add_particle(const Vec3& x, const Vec3& v, const Vec3& w, double radius, bool fixed) {
    if (started_) internal_error("FewBodySystem: add_particle after start()");
    return particles_.add(x, v, w, radius, sphere_mass(radius, model_.particle_material().density), fixed);
}

std::size_t FewBodySystem::add_wall(const Wall& wall) {
    if (started_) internal_error("FewBodySystem: add_wall after start()");
    walls_.push_back(wall);
    walls_.back().normal.normalize();
    return walls_.size() - 1;
}

void FewBodySystem::start() {
    const auto& p = particles_;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            pairs_.push_back({i, j, model_.pair(p.radius[i], p.mass[i], p.radius[j], p.mass[j]), {}, {}});
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < walls_.size(); ++w)
            wall_slots_.push_back({i, w, model_.wall(p.radius[i], p.mass[i]), {}, {}});
    started_ = true;
    // The initial forces are evaluated with Δt = 0 so no spring is advanced twice.
    const double dt = integrator_.dt();
    integrator_ = Integrator(0.0, integrator_.gravity());
    compute_forces();
    integrator_ = Integrator(dt, integrator_.gravity());
}

void FewBodySystem::compute_forces() {
    auto& p = particles_;
    const bool sync = model_.options().synchronized_history;
    if (sync) integrator_.synchronized_velocities(p, sync_v_, sync_w_);
    const auto& v = sync ? sync_v_ : p.velocity;
    const auto& w = sync ? sync_w_ : p.angular_velocity;
    p.clear_forces();
    const double dt = integrator_.dt();
    for (auto& s : pairs_) {
        s.result = model_.evaluate_pair(s.coefficients, p.position[s.j] - p.position[s.i], v[s.i], w[s.i], v[s.j],
                                        w[s.j], s.history, dt);
        if (!s.result.active) continue;
        p.force[s.i] += s.result.force_i;
        p.force[s.j] -= s.result.force_i;
        p.torque[s.i] += s.result.torque_i;
        p.torque[s.j] += s.result.torque_j;
    }
    for (auto& s : wall_slots_) {
        s.result = model_.evaluate_wall(s.coefficients, walls_[s.w], p.position[s.i], v[s.i], w[s.i], s.history, dt);
        if (!s.result.active) continue;
        p.force[s.i] += s.result.force_i;
        p.torque[s.i] += s.result.torque_i;
    }
}

void FewBodySystem::step() {
    if (!started_) start();
    integrator_.first_half(particles_);
    compute_forces();
    integrator_.second_half(particles_);
    time_ += integrator_.dt();
}

std::size_t FewBodySystem::pair_index(std::size_t i, std::size_t j) const {
    const std::size_t n = particles_.size();
    if (!(i < j && j < n)) internal_error("FewBodySystem: pair index needs i < j < N");
    return i * n - i * (i + 1) / 2 + (j - i - 1);
}
const ContactResult& FewBodySystem::pair_contact(std::size_t i, std::size_t j) const { return pairs_[pair_index(i, j)].result; }
ContactHistory& FewBodySystem::pair_history(std::size_t i, std::size_t j) { return pairs_[pair_index(i, j)].history; }
const PairCoefficients& FewBodySystem::pair_coefficients(std::size_t i, std::size_t j) const {
    return pairs_[pair_index(i, j)].coefficients;
}
const ContactResult& FewBodySystem::wall_contact(std::size_t i, std::size_t w) const {
    return wall_slots_[i * walls_.size() + w].result;
}

std::size_t FewBodySystem::active_contacts() const {
    std::size_t n = 0;
    for (const auto& s : pairs_) n += s.result.active;
    for (const auto& s : wall_slots_) n += s.result.active;
    return n;
}

double FewBodySystem::kinetic_energy() const {
    const auto& p = particles_;
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.fixed[i]) continue;
        e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
    }
    return e;
}

double FewBodySystem::contact_energy() const {
    double e = 0.0;
    for (const auto& s : pairs_)
        if (s.result.active) e += s.result.normal_energy + s.result.spring_energy;
    for (const auto& s : wall_slots_)
        if (s.result.active) e += s.result.normal_energy + s.result.spring_energy;
    return e;
}

double FewBodySystem::potential_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        if (!particles_.fixed[i]) e -= particles_.mass[i] * integrator_.gravity().dot(particles_.position[i]);
    return e;
}

Vec3 FewBodySystem::momentum() const {
    Vec3 m = Vec3::Zero();
    for (std::size_t i = 0; i < particles_.size(); ++i) m += particles_.mass[i] * particles_.velocity[i];
    return m;
}

Vec3 FewBodySystem::angular_momentum() const {
    const auto& p = particles_;
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
        l += p.mass[i] * p.position[i].cross(p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
    return l;
}

}  // namespace sizetopo::dem
