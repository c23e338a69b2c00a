// System: the step, sleeping and waking, and the deterministic force loop (system.hpp).
#include "deposit/system.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/shared_work.hpp"
#include "dem/material.hpp"

namespace sizetopo::deposit {

namespace {
constexpr std::uint32_t floor_index = std::numeric_limits<std::uint32_t>::max();
/// body(0 .. count−1), shared by the team when `shared`, else serially with no parallel region at
/// all (an empty region still costs ~0.3 µs, a tenth of a step on a few awake spheres).
template <class Body> void for_each_index(bool shared, std::size_t count, Body body) {
    if (shared) {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(count); ++k) body(std::size_t(k));
    } else {
        for (std::size_t k = 0; k < count; ++k) body(k);
    }
}
}  // namespace

System::System(const dem::ContactModel& model, const dem::ContactModel& floor_model, const PeriodicBox& box, double dt,
               const Vec3& gravity, double skin, bool floor)
    : model_(model), floor_model_(floor_model), box_(box), integrator_(dt, gravity), skin_(skin), floor_(floor) {
    floor_wall_.point = Vec3::Zero();
    floor_wall_.normal = Vec3::UnitZ();
}

std::size_t System::add_particle(const Vec3& x, const Vec3& v, const Vec3& w, double radius) {
    Vec3 position = x;
    box_.wrap(position);
    const double mass = dem::sphere_mass(radius, model_.particle_material().density);
    const std::size_t index = particles_.add(position, v, w, radius, mass);
    floor_coefficients_.push_back(floor_model_.wall(radius, mass));
    floor_history_.push_back(dem::ContactHistory{});
    contact_count_.push_back(0);
    sleepers_.add();
    quiet_.add();
    // A sphere inserted out of everybody's reach joins the list with no pairs, and the list stays
    // valid: in a fill that saves most of the rebuilds the insertions would cost (one every ~150
    // steps at a dense pour, as often as the falling spheres trigger one).
    if (!list_stale_ && list_.add_if_isolated(box_, position, particles_.radius)) {
        contacts_.add_isolated();
    } else {
        list_stale_ = true;
    }
    awake_stale_ = true;
    return index;
}

void System::rebuild() {
    // Only the spheres that moved more than a quarter of the skin since their reference (and new
    // ones) are searched again: the falling and rebounding ones, not the bed (asleep, or creeping).
    // The candidate set then depends on the rebuild history, the results do not: only touching
    // contacts enter the sums, in partner order.
    if (list_.builds() > 0)
        list_.rebuild_around(box_, particles_.position, particles_.radius, 0.25 * skin_, &particles_.velocity,
                             double(steps_since_build_) * integrator_.dt());
    else
        list_.build(box_, particles_.position, particles_.radius, skin_);
    contacts_.rebuild(list_.pairs(), particles_, model_);
    steps_since_build_ = 0;
    list_stale_ = false;
    awake_stale_ = true;
}

System::ContactState System::contact_state() {
    auto& p = particles_;
    ContactState s{{}, &p.velocity, &p.angular_velocity};
    if (model_.options().synchronized_history) {
        integrator_.synchronized_velocities(p, sync_v_, sync_w_);
        for (std::size_t k = 0; k < p.size(); ++k)
            if (sleepers_.asleep(k)) sync_v_[k].setZero(), sync_w_[k].setZero();  // a sleeper is at rest
        s.v = &sync_v_;
        s.w = &sync_w_;
    }
    s.batch.table = &contacts_.pairs();
    s.batch.position = p.position.data();
    s.batch.velocity = s.v->data();
    s.batch.angular_velocity = s.w->data();
    s.batch.box = box_;
    return s;
}

void System::evaluate_forces() {
    const auto state = contact_state();
    const std::size_t n = particles_.size();
    SharedWork &contacts = contact_work_, &particles = particle_work_;
#pragma omp parallel if (n > dem::parallel_threshold)
    {
        const int t = omp_get_thread_num();
        plan_passes();
        contacts.run(t, [&](std::size_t lo, std::size_t hi) { model_.pair_forces(state.batch, lo, hi, 0.0); });
#pragma omp barrier
        particles.run(t, [&](std::size_t lo, std::size_t hi) {
            for (std::size_t k = lo; k < hi; ++k) sum_particle(k, *state.v, *state.w, 0.0);
        });
    }
}

void System::plan_passes() {
    // Pass 1 (contacts): each thread owns the same fraction of both runs of the table (bonded
    // contacts cost a law each, far ones a distance), so it keeps its contacts, and mostly those
    // of the particles it sums in pass 2, in its own cache from step to step. Bounds on multiples
    // of 8 contacts (one cache line of each output array, pair_table.hpp) and of 8 particles.
    // Pass 2 goes in chunks of 128 particles: a chunk's sums, then its kicks, while it is in L1.
#pragma omp single
    {
        const int team = omp_get_num_threads();
        contact_work_.plan({0, contacts_.touching_end(), contacts_.pairs().size()}, team, 512, 8);
        particle_work_.plan({0, particles_.size()}, team, 128, 8);
    }  // (the single's barrier: the plans are ready for every thread)
}

void System::sum_particle(std::size_t k, const std::vector<Vec3>& v, const std::vector<Vec3>& w, double dt) {
    Vec3 f, t;
    unsigned count = contacts_.sum(k, f, t);
    dem::ContactForces r;
    if (floor_ && floor_model_.wall_forces(floor_coefficients_[k], floor_wall_, particles_.position[k], v[k], w[k],
                                           floor_history_[k], dt, r)) {
        ++count;
        f += r.force_i;
        t += r.torque_i;
    }
    particles_.force[k] = f;
    particles_.torque[k] = t;
    contact_count_[k] = std::uint16_t(count);
}

bool System::finish_particle(std::size_t k, bool next) {
    auto& p = particles_;
    Vec3 f = p.force[k], t = p.torque[k];
    double lambda = settling_damping_;
    if (lambda == 0.0 && quiet_.on()) lambda = quiet_.lambda_for(k);
    if (lambda > 0.0 && contact_count_[k] > 0) {
        integrator_.local_damping(p, k, lambda, f, t);
        p.force[k] = f;
        p.torque[k] = t;
    }
    if (!next) {
        integrator_.second_half(p, k, f, t);
        return false;
    }
    integrator_.between_steps(p, k, f, t);
    return place(k, true);
}

void System::start() {
    rebuild();
    evaluate_forces();
}

bool System::advance(std::size_t k, bool checkable) {
    integrator_.first_half(particles_, k);
    return place(k, checkable);
}

bool System::place(std::size_t k, bool checkable) {
    auto& p = particles_;
    auto& x = p.position;
    box_.wrap(x[k]);
    // The lid: mirror image of the drift across the plane, with v_z reversed (elastic).
    const double above = x[k].z() + p.radius[k] - lid_;
    if (above > 0.0 && p.velocity[k].z() > 0.0) {
        x[k].z() -= 2.0 * above;
        p.velocity[k].z() = -p.velocity[k].z();
    }
    return checkable && list_.moved_far(box_, k, x[k]);
}

void System::step() { steps(1); }

void System::steps(std::size_t count) {
    const std::size_t n = particles_.size();
    bool advanced = false;  // the next step's kick–drift is done (fused into the last pass)
    while (count > 0) {
        // With sleepers, or too few spheres to share (the team's regions and the shares' timing
        // then cost more than the step: ~8 µs against ~1 µs for 50 spheres here), one step at a
        // time over the awake spheres. Sleepers are put to sleep only between calls, so nothing is
        // advanced yet.
        if (sleepers_.count() > 0 || n <= dem::parallel_threshold || quiet_.on()) {
            step_awake();
            particle_steps_ += std::int64_t(awake_.size());
            --count;
            continue;
        }
        const bool checkable = !list_stale_ && list_.covers(n);
        bool moved = advanced;  // a fused pass stops early only when a sphere moved far
        if (!advanced) {
            // Kick–drift, wrap, lid and the list's displacement test in one pass over the particles.
#pragma omp parallel for schedule(static) reduction(|| : moved) if (n > dem::parallel_threshold)
            for (std::size_t k = 0; k < n; ++k)
                if (advance(k, checkable)) moved = true;
        }
        if (!checkable || moved) rebuild();
        const std::size_t done = finish_steps(count);
        particle_steps_ += std::int64_t(done * n);
        count -= done;
        advanced = count > 0;
    }
}

std::size_t System::finish_steps(std::size_t count) {
    auto& p = particles_;
    const std::size_t n = p.size();
    const double dt = integrator_.dt();
    const bool synchronized = model_.options().synchronized_history;
    const auto state = contact_state();
    SharedWork &contacts = contact_work_, &particles = particle_work_;
    std::atomic<std::size_t> moved{0};
    std::size_t finished = 0;
    // One parallel region for all of them: per step, a barrier after the contacts (pass 1) and one
    // after the particles (pass 2, fused with the next kick–drift), instead of three regions.
#pragma omp parallel if (n > dem::parallel_threshold)
    {
        const int t = omp_get_thread_num();
        plan_passes();
        for (std::size_t s = 0;; ++s) {
            contacts.run(t, [&](std::size_t lo, std::size_t hi) { model_.pair_forces(state.batch, lo, hi, dt); });
#pragma omp barrier
            // Pass 2, per particle: its sum, settling damping and second kick, and unless this is
            // the last step the next one's kick–drift (and full-step velocity estimate) right
            // away; in each particle's own order, so the bits are those of separate passes.
            const bool last = s + 1 == count;
            std::size_t far = 0;
            particles.run(t, [&](std::size_t lo, std::size_t hi) {
                // Two loops over the chunk (it stays in L1): the sums of one particle do not wait
                // for the kicks of the one before.
                for (std::size_t k = lo; k < hi; ++k) sum_particle(k, *state.v, *state.w, dt);
                for (std::size_t k = lo; k < hi; ++k) {
                    if (finish_particle(k, !last)) ++far;
                    if (last) continue;
                    if (synchronized) integrator_.synchronized_velocity(p, k, sync_v_[k], sync_w_[k]);
                }
            });
            if (far > 0) moved.fetch_add(far, std::memory_order_relaxed);
#pragma omp barrier
            // Every thread reads `moved` after this barrier, and it changes again only after the
            // next one, so all leave together.
            if (last || moved.load(std::memory_order_relaxed) > 0) {
#pragma omp master
                finished = s + 1;
                break;
            }
        }
    }
    steps_since_build_ += finished;
    return finished;
}

void System::sleep(const std::vector<std::uint32_t>& which) {
    auto& p = particles_;
    std::vector<std::uint32_t> fresh;
    for (const std::uint32_t k : which) {
        if (!sleepers_.fall_asleep(k)) continue;
        p.velocity[k].setZero();
        p.angular_velocity[k].setZero();
        fresh.push_back(k);
    }
    awake_stale_ = true;
    if (fresh.empty() || !contacts_.covers(p.size())) return;  // no table yet: no contacts
    // Contacts between two sleepers keep the force of an evaluation at rest.
    evaluate_at_rest_with_sleepers(fresh, contact_state().batch, true);
    const double weight = integrator_.gravity().norm();
    const auto& pairs = contacts_.pairs();
    for (const std::uint32_t k : fresh) {
        Vec3 force, torque;
        contacts_.sum(k, force, torque);
        double capacity = p.mass[k] * weight;
        contacts_.for_each_contact(k, [&](std::uint32_t c, std::uint32_t) {
            if (pairs.touching[c] != 0.0) capacity += pairs.force(c).norm() + pairs.pulloff_force[c];
        });
        sleepers_.set_reference(k, force, capacity);
    }
}

void System::wake_all() {
    if (sleepers_.count() == 0) return;
    sleepers_.wake_all();
    awake_stale_ = true;
}

void System::evaluate_at_rest_with_sleepers(const std::vector<std::uint32_t>& group, const dem::PairBatch& batch,
                                            bool touching_only) {
    // Each contact once: from its i, or from its j when i is not in the group itself.
    std::vector<std::uint8_t> in_group(particles_.size(), 0);
    for (const std::uint32_t k : group) in_group[k] = 1;
    const auto& pairs = contacts_.pairs();
    for (const std::uint32_t k : group)
        contacts_.for_each_contact(k, [&](std::uint32_t c, std::uint32_t other) {
            const bool counted_from_other = other < k && in_group[other];
            if ((!touching_only || pairs.touching[c] != 0.0) && sleepers_.asleep(other) && !counted_from_other)
                model_.pair_forces(batch, c, c + 1, 0.0);
        });
}

std::vector<std::uint8_t> System::grounded() const {
    std::vector<std::uint8_t> on_floor(particles_.size(), 0);
    for (std::size_t k = 0; k < on_floor.size(); ++k) on_floor[k] = floor_ && floor_history_[k].touching;
    return within_hops(std::move(on_floor), -1);
}

std::vector<std::uint8_t> System::within_hops(std::vector<std::uint8_t> marked, int hops) const {
    const std::size_t n = particles_.size();
    if (!contacts_.covers(n)) return marked;  // no list yet: no contacts
    // Breadth-first over the touching contacts, one ring of neighbours per hop (the CSR lists of
    // both ends).
    std::vector<std::uint32_t> ring, next;
    for (std::size_t k = 0; k < n; ++k)
        if (marked[k]) ring.push_back(std::uint32_t(k));
    for (int hop = 0; !ring.empty() && (hops < 0 || hop < hops); ++hop) {
        next.clear();
        const auto& touching = contacts_.pairs().touching;
        for (const std::uint32_t k : ring)
            contacts_.for_each_contact(k, [&](std::uint32_t c, std::uint32_t other) {
                if (touching[c] != 0.0 && !marked[other]) marked[other] = 1, next.push_back(other);
            });
        std::swap(ring, next);
    }
    return marked;
}

void System::update_awake() {
    const auto& pairs = contacts_.pairs();
    awake_.clear();
    const auto& asleep = sleepers_.flags();
    for (std::size_t k = 0; k < asleep.size(); ++k)
        if (!asleep[k]) awake_.push_back(std::uint32_t(k));
    // The table is in (i, j) order within each run, so the contacts of an awake i are one run of
    // consecutive indices: evaluated as a range, they go through the SIMD lanes.
    awake_runs_.clear();
    for (std::uint32_t c = 0; c < std::uint32_t(pairs.size()); ++c) {
        if (asleep[pairs.i[c]] && asleep[pairs.j[c]]) continue;
        if (!awake_runs_.empty() && awake_runs_.back().second == c)
            ++awake_runs_.back().second;
        else
            awake_runs_.push_back({c, c + 1});
    }
    awake_stale_ = false;
}

void System::step_awake() {
    const auto& pairs = contacts_.pairs();
    // The same step as step(), on the awake spheres only (their contacts in runs of SIMD lanes); a
    // sleeper keeps its position, zero velocities, forces and contact count. With more awake
    // spheres than the parallel threshold the team shares the per-particle and per-contact
    // passes: each item writes only its own slots, so the bits do not depend on who did which.
    auto& p = particles_;
    auto& x = p.position;
    const std::size_t n = x.size();
    if (awake_stale_) update_awake();
    const bool checkable = !list_stale_ && list_.covers(n);
    std::atomic<bool> moved{false};
    for_each_index(awake_.size() > dem::parallel_threshold, awake_.size(), [&](std::size_t a) {
        if (advance(awake_[a], checkable)) moved.store(true, std::memory_order_relaxed);
    });
    if (!checkable || moved.load()) rebuild();
    if (awake_stale_) update_awake();
    const double dt = integrator_.dt();
    const auto state = contact_state();
    const auto& batch = state.batch;
    const auto &v = *state.v, &w = *state.w;
    touching_before_.clear();
    for (const auto& [first, end] : awake_runs_)
        touching_before_.insert(touching_before_.end(), pairs.touching.begin() + first, pairs.touching.begin() + end);
    for_each_index(awake_.size() > dem::parallel_threshold, awake_runs_.size(),
                   [&](std::size_t r) { model_.pair_forces(batch, awake_runs_[r].first, awake_runs_[r].second, dt); });
    // Sleepers wake now (ascending index), to be summed and kicked with the awake ones from this
    // step on, when an awake sphere touching them is faster than the wake speed, or when one of
    // their contacts with an awake sphere forms or breaks (their contact set is no longer the
    // one they fell asleep with, e.g. the sphere under them rolled away).
    // A sleeper touched by an awake sphere that does neither also wakes when its contact force
    // has moved by more than the wake-force fraction of its capacity since it fell asleep (the sphere landed on
    // it, say, pushes it without a new contact).
    std::vector<std::uint32_t> woken, pressed;
    const double wake2 = sleepers_.wake_speed() * sleepers_.wake_speed();
    const auto& asleep = sleepers_.flags();
    std::size_t e = 0;
    for (const auto& [first, end] : awake_runs_)
        for (std::uint32_t c = first; c < end; ++c, ++e) {
            const bool now = pairs.touching[c] != 0.0, changed = now != (touching_before_[e] != 0.0);
            if (!now && !changed) continue;
            const std::uint32_t i = pairs.i[c], j = pairs.j[c];
            if (changed) quiet_.disturbed(i), quiet_.disturbed(j);
            if (asleep[i]) (changed || p.velocity[j].squaredNorm() > wake2 ? woken : pressed).push_back(i);
            if (asleep[j]) (changed || p.velocity[i].squaredNorm() > wake2 ? woken : pressed).push_back(j);
        }
    if (sleepers_.wakes_by_force() && !pressed.empty()) {
        std::sort(pressed.begin(), pressed.end());
        pressed.erase(std::unique(pressed.begin(), pressed.end()), pressed.end());
        for (const std::uint32_t k : pressed) {
            Vec3 force, torque;
            contacts_.sum(k, force, torque);
            if (sleepers_.pushed(k, force)) woken.push_back(k);
        }
    }
    if (!woken.empty()) {
        std::sort(woken.begin(), woken.end());
        woken.erase(std::unique(woken.begin(), woken.end()), woken.end());
        // Their contacts with spheres that slept through this step were not evaluated: evaluate
        // them at rest (Δt = 0, both ends at v = Ω = 0), so the result depends only on positions
        // and histories, which checkpoints keep bit for bit (results are not kept).
        evaluate_at_rest_with_sleepers(woken, batch, false);
        sleepers_.wake(woken);
        update_awake();
    }
    for_each_index(awake_.size() > dem::parallel_threshold, awake_.size(), [&](std::size_t a) {
        sum_particle(awake_[a], v, w, dt);
        finish_particle(awake_[a], false);
    });
    ++steps_since_build_;
}

std::vector<StoredContact> System::stored_contacts() const {
    const auto& pairs = contacts_.pairs();
    std::vector<StoredContact> out;
    for (const std::uint32_t c : contacts_.in_pair_order())
        if (pairs.touching[c] != 0.0) out.push_back({pairs.i[c], pairs.j[c], pairs.history(c)});
    for (std::size_t k = 0; k < floor_history_.size(); ++k)
        if (floor_history_[k].touching) out.push_back({std::uint32_t(k), floor_index, floor_history_[k]});
    return out;
}

void System::restore_contacts(const std::vector<StoredContact>& stored) {
    const auto& p = particles_;
    const std::size_t n = p.size();
    std::fill(floor_history_.begin(), floor_history_.end(), dem::ContactHistory{});
    std::fill(contact_count_.begin(), contact_count_.end(), 0);
    std::vector<StoredContact> pairs;
    for (const auto& s : stored) {
        if (s.i >= n || (s.j != floor_index && (s.j >= n || s.j <= s.i)))
            internal_error("restore_contacts: contact (" + std::to_string(s.i) + ", " + std::to_string(s.j) +
                           ") names particles outside 0.." + std::to_string(n - 1));
        ++contact_count_[s.i];
        if (s.j == floor_index) {
            floor_history_[s.i] = s.history;
            continue;
        }
        ++contact_count_[s.j];
        pairs.push_back(s);
    }
    contacts_.restore(std::move(pairs), p, model_);
    rebuild();
}

std::vector<System::ContactReport> System::report_contacts() const {
    const auto& pairs = contacts_.pairs();
    std::vector<ContactReport> out;
    const auto& p = particles_;
    for (const std::uint32_t c : contacts_.in_pair_order()) {
        if (pairs.touching[c] == 0.0) continue;
        const std::uint32_t i = pairs.i[c], j = pairs.j[c];
        auto history = pairs.history(c);
        const auto r = model_.evaluate_pair(model_.pair(p.radius[i], p.mass[i], p.radius[j], p.mass[j]),
                                            box_.separation(p.position[i], p.position[j]), p.velocity[i],
                                            p.angular_velocity[i], p.velocity[j], p.angular_velocity[j], history, 0.0);
        if (r.active) out.push_back({i, j, r});
    }
    if (floor_)
        for (std::size_t k = 0; k < p.size(); ++k) {
            if (!floor_history_[k].touching) continue;
            auto history = floor_history_[k];
            const auto r = floor_model_.evaluate_wall(floor_coefficients_[k], floor_wall_, p.position[k], p.velocity[k],
                                                p.angular_velocity[k], history, 0.0);
            if (r.active) out.push_back({std::uint32_t(k), floor_index, r});
        }
    return out;
}

std::size_t System::floor_contacts() const {
    std::size_t n = 0;
    for (const auto& h : floor_history_) n += h.touching;
    return n;
}

std::size_t System::pair_contacts() const {
    std::size_t total = 0;
    for (auto c : contact_count_) total += c;
    return (total - floor_contacts()) / 2;
}

double System::kinetic_energy() const {
    const auto& p = particles_;
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() + 0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
    return e;
}

double System::max_speed() const {
    double v2 = 0.0;
    for (const auto& v : particles_.velocity) v2 = std::max(v2, v.squaredNorm());
    return std::sqrt(v2);
}

}  // namespace sizetopo::deposit
