// Deposition: setup in scaled units, the insertion schedule, the run loop, rest detection,
// observables and the SI packing.
#include "deposit/deposition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "core/signals.hpp"
#include "core/size_distribution.hpp"
#include "dem/jkr.hpp"
#include "io/provenance.hpp"

namespace sizetopo::deposit {

const char* to_string(StopReason r) {
    switch (r) {
        case StopReason::rest: return "rest";
        case StopReason::steps: return "steps";
        case StopReason::time_limit: return "time-limit";
        case StopReason::wall_limit: return "wall-limit";
        case StopReason::interrupted: return "interrupted";
    }
    return "?";
}

namespace {
/// Two spheres falling vertically can come within `reach` of each other only if their axes are
/// closer than r_a + r_b + reach.
bool share_column(const dem::PeriodicBox& box, const FallingSphere& a, const FallingSphere& b, double reach) {
    const double near = a.radius + b.radius + reach;
    const double dx = dem::PeriodicBox::nearest_image(a.start.x() - b.start.x(), box.lx),
                 dy = dem::PeriodicBox::nearest_image(a.start.y() - b.start.y(), box.ly);
    return dx * dx + dy * dy < near * near;
}

std::string fmt(double v, int precision = 4) {
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}
}  // namespace

void Deposition::setup(const Parameters& p) {
    params_ = p;
    units_ = dem::ScaledUnits::for_particles(p.r0, p.material);
    const dem::Material particle = units_.scale(p.material);
    dem::Material wall_si = p.material;
    wall_si.youngs_modulus = p.wall_modulus;
    dem::Material wall = std::isfinite(p.wall_modulus) ? units_.scale(wall_si) : dem::Material::rigid(p.material.poisson_ratio);
    model_ = std::make_unique<dem::ContactModel>(units_.scale(p.contact), particle, wall);
    floor_model_ = std::make_unique<dem::ContactModel>(units_.scale(p.floor_contact()), particle, wall);
    const double r_min = *std::min_element(radii_.begin(), radii_.end());
    const double m_min = dem::sphere_mass(r_min, particle.density);
    const auto smallest_pair = model_->pair(r_min, m_min, r_min, m_min);
    const double u0 = p.u0 / units_.velocity();
    time_step_ = dem::bed_time_step(*model_, smallest_pair, r_min, u0, p.dt / units_.time());
    // Stability of velocity Verlet: a fifth of the shortest elastic (Rayleigh) or adhesive (τ_C)
    // time scale of the smallest pair; the accuracy criterion of §2.6 is 4–6× tighter.
    stability_bound_ = time_step_.rayleigh_time / 5.0;
    if (time_step_.jkr_time > 0) stability_bound_ = std::min(stability_bound_, time_step_.jkr_time / 5.0);
    if (time_step_.criterion == "user") {
        if (time_step_.dt > stability_bound_ && !p.force_dt)
            usage_error("--dt " + fmt(p.dt) + " s exceeds the stability bound " + fmt(stability_bound_ * units_.time()) +
                        " s (min(T_R, tau_C)/5 of the smallest pair); use --force-dt to run anyway");
        if (time_step_.dt > stability_bound_)
            std::cerr << "deposit: warning: --dt " << fmt(p.dt) << " s exceeds the stability bound "
                      << fmt(stability_bound_ * units_.time()) << " s (forced)\n";
    }
    const PeriodicBox box{p.footprint, p.footprint};
    system_ = std::make_unique<System>(*model_, *floor_model_, box, time_step_.dt, Vec3(0, 0, -p.gravity / units_.acceleration()),
                                       p.skin, p.floor);
    system_->set_wake_speed(p.wake_speed * p.u0 / units_.velocity());
    system_->set_wake_force(p.sleeping ? p.wake_force : std::numeric_limits<double>::infinity());
    // Before the settling damping: the bed in place is damped, a sphere whose contacts changed in
    // the window in which a sphere must stay quiet to sleep (rest_checks checks) is not.
    system_->set_quiet_damping(p.sleeping ? p.fill_damping : 0.0, std::uint32_t(p.rest_checks * p.check_every));
    // Closed-form flight: a released sphere joins the system once its bottom could come within
    // the Verlet reach (the skin) of something; columns of half an r_p0 (a 20 r_p0 footprint:
    // 1600 cells).
    falling_ = Flights(u0, p.gravity / units_.acceleration(), time_step_.dt);
    const double r_max = *std::max_element(radii_.begin(), radii_.end());
    columns_ = ColumnHeights(box.lx, box.ly, 1.0, r_max);
    double volume = 0, mass = 0;
    for (double r : radii_) {
        volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
        mass += dem::sphere_mass(r, particle.density);
    }
    volume /= double(radii_.size());
    mean_mass_ = mass / double(radii_.size());
    // Feed: a volume flux φ_feed A U0 (docs/deposit.md, Protocol) over the mean particle volume, or a
    // count per second.
    const double rate = p.feed_rate > 0 ? p.feed_rate * units_.time() : p.feed_fraction * box.lx * box.ly * u0 / volume;
    insertion_interval_ = 1.0 / rate;
}

Deposition::Deposition(const Parameters& p) {
    p.validate();
    Rng size_rng(p.seed, 1);
    SizeSampler sampler(p.sizes);
    radii_.resize(std::size_t(p.n));
    for (auto& r : radii_) r = sampler(size_rng);  // r/r_p0 is the scaled radius
    setup(p);
    insertion_rng_ = Rng(p.seed, 2);
    step_limit_ = p.max_steps;
    closed_form_ = p.sleeping;
    system_->start();
}

Deposition::Deposition(const io::Packing& packing, const Parameters& p, std::int64_t steps) {
    Parameters q = p;
    q.n = std::int64_t(packing.size());
    q.footprint = packing.edges[0] / q.r0;
    q.validate();
    if (!packing.periodic[0] || !packing.periodic[1] || packing.periodic[2])
        data_error(packing.source, "deposit needs a box periodic in x and y and open in z");
    if (std::abs(packing.edges[0] - packing.edges[1]) > 1e-9 * packing.edges[0])
        data_error(packing.source, "deposit needs a square footprint, got edges " + fmt(packing.edges[0]) + " x " + fmt(packing.edges[1]) + " m");
    radii_.clear();
    for (double r : packing.radius) radii_.push_back(r / q.r0);
    setup(q);
    continue_mode_ = true;
    fill_over_ = true;  // a continued packing: no fill, no fill damping, everything awake
    system_->set_quiet_damping(0.0, 0);
    inserted_ = q.n;
    step_limit_ = steps;
    const double L = units_.length, V = units_.velocity();
    for (std::size_t k = 0; k < packing.size(); ++k) {
        if (packing.position[k].z() - packing.radius[k] < -0.5 * packing.radius[k] && q.floor)
            data_error(packing.source, "particle " + std::to_string(k) + " lies more than half a radius below the floor z = 0");
        system_->add_particle(packing.position[k] / L, packing.velocity[k] / V,
                              packing.angular_velocity[k] * units_.time(), radii_[k]);
    }
    system_->start();
}

void Deposition::try_insert() {
    const auto& p = system_->particles();
    const auto& counts = system_->contact_count();
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (counts[i] > 0) top = std::max(top, p.position[i].z() + p.radius[i]);
    const double r = radii_[std::size_t(inserted_)];
    const double z = top + params_.insertion_gap + r;
    // The lid rises with the bed, never falls (a sphere is never pushed down by it).
    const double lid = top + params_.insertion_gap + params_.lid_gap;
    if (std::isfinite(lid) && !(lid <= system_->lid() && std::isfinite(system_->lid()))) system_->set_lid(lid);
    const auto& box = system_->box();
    auto overlaps = [&](const Vec3& x, const Vec3& y, double reach) {
        return std::abs(y.z() - x.z()) < reach && box.squared_distance(x, y) < reach * reach;
    };
    for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec3 x(box.lx * insertion_rng_.uniform(), box.ly * insertion_rng_.uniform(), z);
        bool free = true;
        for (std::size_t i = 0; i < p.size() && free; ++i) free = !overlaps(x, p.position[i], p.radius[i] + r);
        for (const auto& f : falling_.spheres())
            if (free) free = !overlaps(x, falling_.position(f, step_), f.radius + r);
        if (!free) continue;
        if (closed_form_)
            falling_.release(inserted_, x, r, step_);
        else
            system_->add_particle(x, Vec3(0, 0, -params_.u0 / units_.velocity()), Vec3::Zero(), r);
        ++inserted_;
        last_insertion_time_ = time_;
        return;
    }
    // No room this step (a crowded insertion plane): the schedule retries on the next step.
}

void Deposition::sample_and_check_rest() {
    const auto& p = system_->particles();
    const double kinetic = system_->kinetic_energy();
    const double speed = system_->max_speed();
    obs_time_.push_back(time_);
    obs_kinetic_.push_back(kinetic);
    obs_inserted_.push_back(double(inserted_));
    obs_contacts_.push_back(double(system_->pair_contacts()));
    obs_asleep_.push_back(double(system_->sleeping()));
    obs_bed_.push_back(bed_top(p.position, p.radius, system_->box().lx, system_->box().ly));
    // Settling starts once the network is fixed: everything landed and, for rest_checks
    // consecutive checks, the same number of contacts and none at a sliding, twisting or rolling
    // limit. From then on the motion is the elastic ringing of a network whose equilibrium is set
    // by its springs, which the damping cannot move; before, it would damp the landing of the last
    // spheres (measured: 5 of 450 contacts of a 300-sphere bed never form if it starts as soon as
    // everything touches something).
    // With the "fill" gate it starts as soon as the last sphere has reached the bed: the sway of
    // the whole bed, not the last spheres, is then most of what is left (docs/deposit.md).
    const bool all_landed = landed();
    // The last sphere (the highest index) has reached the bed: it touches something, or it
    // rebounded and is rising (checks are ~10 µs apart, an impact lasts a few µs).
    const std::size_t last = p.size() - 1;
    const bool fill_over = inserted_ == params_.n && falling_.empty() &&
                           (system_->contact_count()[last] > 0 || p.velocity[last].z() > 0);
    if (fill_over && !fill_over_) {
        // The fill's sleepers were quiet at the sleep speed only: everything wakes, and from now
        // on spheres sleep below the rest speed, so "at rest" keeps its meaning.
        fill_over_ = true;
        system_->wake_all();
        system_->set_quiet_damping(0.0, 0);  // the settling damping, if any, takes over
        std::fill(quiet_checks_.begin(), quiet_checks_.end(), 0);
    }
    if (params_.settling_damping > 0 && settling_start_ < 0) {
        if (params_.settling_gate == SettlingGate::fill) {
            if (fill_over) settling_start_ = time_;
        } else {
            const std::size_t n_obs = obs_contacts_.size();
            const bool same = n_obs >= 2 && obs_contacts_[n_obs - 1] == obs_contacts_[n_obs - 2];
            elastic_checks_ = all_landed && same && slipping_contacts() == 0 ? elastic_checks_ + 1 : 0;
            if (elastic_checks_ >= params_.rest_checks) settling_start_ = time_;
        }
    }
    if (continue_mode_ || rest_time_ >= 0) return;
    put_quiet_bed_to_sleep();
    // Rest (docs/deposit.md, Protocol): everything inserted and landed (each sphere touches something),
    // KE < ε_K N ½ m̄ U0² and max|v| < ε_v U0, for rest_checks consecutive checks.
    const double u0 = params_.u0 / units_.velocity();
    const bool quiet = kinetic < params_.rest_kinetic * double(params_.n) * 0.5 * mean_mass_ * u0 * u0 &&
                       speed < params_.rest_speed * u0;
    rest_passes_ = all_landed && quiet ? rest_passes_ + 1 : 0;
    if (rest_passes_ >= params_.rest_checks) rest_time_ = time_;
}

void Deposition::put_quiet_bed_to_sleep() {
    // A sphere of the bed (joined to the floor by contacts; spheres aloft stay awake) is quiet
    // after rest_checks checks in a row below the rest speed; it sleeps once everything within
    // sleep_hops contacts of it is quiet or asleep too. A bed that still sways therefore does not
    // sleep at all (sleeping scattered quiet spheres would pin it), while the bulk of a bed whose
    // last spheres are still rolling into place on top sleeps around them.
    if (!params_.sleeping) return;
    const auto& p = system_->particles();
    const auto& asleep = system_->asleep();
    const auto bed = system_->grounded();
    const double limit = (fill_over_ ? params_.rest_speed : params_.sleep_speed) * params_.u0 / units_.velocity();
    const std::size_t n = p.size();
    quiet_checks_.resize(n, 0);
    std::vector<std::uint8_t> restless(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        if (asleep[k]) continue;
        const bool still = bed[k] && p.velocity[k].norm() < limit && p.angular_velocity[k].norm() * p.radius[k] < limit;
        quiet_checks_[k] = still ? std::uint16_t(std::min(quiet_checks_[k] + 1, 65535)) : 0;
        restless[k] = quiet_checks_[k] < params_.rest_checks;
    }
    const auto near_motion = system_->within_hops(std::move(restless), params_.sleep_hops);
    std::vector<std::uint32_t> quiet;
    for (std::size_t k = 0; k < n; ++k)
        if (!asleep[k] && !near_motion[k]) quiet.push_back(std::uint32_t(k));
    if (quiet.empty()) return;
    system_->sleep(quiet);
    for (const std::uint32_t k : quiet) columns_.add(p.position[k], p.radius[k]);
}

bool Deposition::landed() const {
    if (inserted_ < params_.n || !falling_.empty()) return false;
    for (auto c : system_->contact_count())
        if (c == 0) return false;
    return true;
}

bool Deposition::settling() const {
    if (settling_start_ < 0 || params_.settling_damping <= 0) return false;
    return params_.settling_gate == SettlingGate::fill || landed();
}

std::size_t contacts_at_limit(const System& system) {
    // Each contact is evaluated by its own law (the floor's by the floor model), and each slot
    // says whether it is at its cap (dem::ContactResult::at_limit).
    std::size_t n = 0;
    for (const auto& k : system.report_contacts()) n += k.result.at_limit();
    return n;
}

std::size_t Deposition::slipping_contacts() const { return contacts_at_limit(*system_); }

std::int64_t Deposition::first_step_at(double t) const {
    const double dt = system_->dt();
    const std::int64_t after = step_ + 1;
    if (!(t < 4e18 * dt)) return std::numeric_limits<std::int64_t>::max();
    std::int64_t s = std::max(after, std::int64_t(std::ceil(t / dt)));
    // The same test as run()'s (double(step) · Δt ≥ t), whatever the rounding of t/Δt.
    while (double(s) * dt < t) ++s;
    while (s > after && double(s - 1) * dt >= t) --s;
    return s;
}

std::int64_t Deposition::next_due_step(const RunControl& control, bool idle) const {
    const std::int64_t after = step_ + 1;
    auto multiple = [&](std::int64_t every) { return (step_ / every + 1) * every; };
    std::int64_t next = multiple(params_.check_every);
    auto at = [&](std::int64_t s) { if (s >= after) next = std::min(next, s); };
    if (!idle) at(multiple(64));  // progress, signals and the wall-clock limit
    if (control.trajectory) at(multiple(control.trajectory->every()));
    if (!control.checkpoint.empty() && control.checkpoint_every > 0) at(multiple(control.checkpoint_every));
    at(control.stop_after_step);
    at(continue_mode_ ? step_limit_ : params_.max_steps);
    at(first_step_at(params_.max_time / units_.time()));
    if (!continue_mode_ && inserted_ < params_.n && !params_.feed_one_at_a_time)
        at(first_step_at(double(inserted_) * insertion_interval_));
    if (settling_start_ >= 0 && params_.settling_gate == SettlingGate::network) at(after);  // the gate follows landed()
    if (idle) {
        const auto& falling = falling_.spheres();
        for (const auto& f : falling) at(admission_step(f));
        // Two falling spheres of one column closing in (admit_falling): the last multiple of the
        // horizon before their gap reaches the reach (it shrinks at a constant rate).
        const auto& box = system_->box();
        for (std::size_t f = 0; f < falling.size(); ++f)
            for (std::size_t e = f + 1; e < falling.size(); ++e) {
                const auto &a = falling[f], &b = falling[e];
                if (!share_column(box, a, b, params_.skin)) continue;
                const double near = a.radius + b.radius + params_.skin;
                const double gap = std::abs(falling_.position(a, step_).z() - falling_.position(b, step_).z()) - near,
                             closing = gap + near - std::abs(falling_.position(a, step_ + 1).z() - falling_.position(b, step_ + 1).z());
                if (closing <= 0) continue;
                const std::int64_t steps = std::int64_t(std::max(0.0, std::floor(gap / closing)));
                at(std::max(after, (step_ + steps) / admission_horizon * admission_horizon));
            }
    }
    return next;
}

void Deposition::admit_falling() {
    // Tested at multiples of the horizon only, so where the run is cut (checkpoints, frames,
    // checks) never changes the step a sphere joins at.
    if (falling_.empty() || step_ % admission_horizon != 0) return;
    const auto& box = system_->box();
    const double reach = params_.skin, horizon = double(admission_horizon) * system_->dt();
    const auto& awake = system_->awake();
    const auto& p = system_->particles();
    const auto& falling = falling_.spheres();
    // The highest top an awake sphere reaches within the horizon. An awake sphere raises `below`
    // to at most z + rise + (r_s + r_k + reach), so a falling sphere still higher than
    // awake_top + r_s + reach (with a margin far above the rounding of either sum) is decided
    // without visiting the awake spheres one by one: the decision is the same, the cost
    // O(awake + falling) instead of O(awake × falling) (8 % of a study run's time before).
    // Awake sphere k's centre height raised by what it can rise within the horizon.
    auto raised = [&](std::uint32_t k) { return p.position[k].z() + std::max(0.0, p.velocity[k].z()) * horizon; };
    double awake_top = -std::numeric_limits<double>::infinity();
    for (const std::uint32_t k : awake) awake_top = std::max(awake_top, raised(k) + p.radius[k]);
    std::size_t join = 0;  // spheres [0, join) join now
    for (std::size_t f = 0; f < falling.size(); ++f) {
        const auto& s = falling[f];
        const double z_then = falling_.position(s, step_ + admission_horizon).z();
        // Below it: the column's spheres at rest, and any awake sphere whose axis is near enough,
        // raised by what it can rise within the horizon (ColumnHeights::below's geometry).
        double below = columns_.below(box, s.start, s.radius, reach);
        const bool clear_of_awake = awake_top + s.radius + reach < z_then - 1e-9 * (std::abs(z_then) + 1.0);
        if (!clear_of_awake)
            for (const std::uint32_t k : awake) {
                if (z_then <= below) break;  // decided: it joins
                const double near = s.radius + p.radius[k] + reach;
                const double dx = dem::PeriodicBox::nearest_image(p.position[k].x() - s.start.x(), box.lx),
                             dy = dem::PeriodicBox::nearest_image(p.position[k].y() - s.start.y(), box.ly),
                             d2 = dx * dx + dy * dy;
                if (d2 < near * near)
                    below = std::max(below, raised(k) + std::sqrt(near * near - d2));
            }
        if (z_then <= below) join = f + 1;
    }
    // Two falling spheres in one column closing in on each other (the later one released lower,
    // while the bed top was higher) both join before they could touch.
    for (std::size_t f = join; f < falling.size(); ++f)
        for (std::size_t e = 0; e < falling.size(); ++e) {
            if (e == f) continue;
            const auto &a = falling[f], &b = falling[e];
            if (!share_column(box, a, b, reach)) continue;
            const double now = std::abs(falling_.position(a, step_).z() - falling_.position(b, step_).z()),
                         then = std::abs(falling_.position(a, step_ + admission_horizon).z() -
                                         falling_.position(b, step_ + admission_horizon).z());
            // Their gap changes at a constant rate (the same g): if it does not shrink they never meet.
            if (then < now && then - a.radius - b.radius <= reach) join = std::max(join, std::max(e, f) + 1);
        }
    for (std::size_t f = 0; f < join; ++f)
        system_->add_particle(falling_.position(falling[f], step_), falling_.velocity(falling[f], step_), Vec3::Zero(),
                              falling[f].radius);
    falling_.spheres().erase(falling_.spheres().begin(), falling_.spheres().begin() + std::ptrdiff_t(join));
}

std::int64_t Deposition::admission_step(const FallingSphere& s) const {
    // admit_falling()'s test with nothing awake, solved for the step.
    const double below = columns_.below(system_->box(), s.start, s.radius, params_.skin);
    auto joins = [&](std::int64_t step) { return falling_.position(s, step + admission_horizon).z() <= below; };
    std::int64_t step = std::max(step_ + 1, falling_.step_reaching(s, below - s.radius, 0) - admission_horizon);
    step = (step + admission_horizon - 1) / admission_horizon * admission_horizon;  // a multiple of the horizon
    while (!joins(step)) step += admission_horizon;  // the solution's rounding: once at most
    return step;
}

Deposition::SphereState Deposition::spheres() const {
    const auto& p = system_->particles();
    SphereState out{p.position, p.velocity, p.angular_velocity, p.radius};
    for (const auto& f : falling_.spheres()) {
        out.position.push_back(falling_.position(f, step_));
        out.velocity.push_back(falling_.velocity(f, step_));
        out.angular_velocity.push_back(Vec3::Zero());
        out.radius.push_back(f.radius);
    }
    return out;
}

StopReason Deposition::run(const RunControl& control) {
    using Clock = std::chrono::steady_clock;
    const auto wall_start = Clock::now();
    auto last_checkpoint = wall_start;
    const double dt = system_->dt();
    const bool counting_steps = continue_mode_;
    Progress progress("deposit", counting_steps ? double(step_limit_) : double(params_.n), control.progress);
    std::int64_t rate_step = step_;
    auto rate_time = wall_start;
    double steps_per_second = 0;
    auto wall_seconds = [&] { return std::chrono::duration<double>(Clock::now() - wall_start).count(); };
    // A checkpoint carries the wall time so far, this segment included, so a run killed after it
    // (a signal or not) and resumed still reports all of its segments.
    auto checkpoint = [&] {
        if (control.checkpoint.empty()) return;
        const auto trajectory = control.trajectory ? std::optional(control.trajectory->state()) : std::nullopt;
        const double before = elapsed_wall_;
        elapsed_wall_ += wall_seconds();
        write_checkpoint(control.checkpoint, trajectory ? &*trajectory : nullptr);
        elapsed_wall_ = before;
    };
    auto frame = [&] {
        if (control.trajectory && control.trajectory->due(step_)) control.trajectory->record(*this);
    };
    frame();
    for (;;) {
        if (continue_mode_ && step_ >= step_limit_) { stop_ = StopReason::steps; break; }
        if (!continue_mode_ && rest_time_ >= 0) { stop_ = StopReason::rest; break; }
        if (!continue_mode_ && step_ >= params_.max_steps) { stop_ = StopReason::steps; break; }
        if (time_ * units_.time() >= params_.max_time) { stop_ = StopReason::time_limit; break; }
        if (elapsed_wall_ + wall_seconds() >= params_.max_wall) { stop_ = StopReason::wall_limit; break; }
        if ((control.cooperative_signals && signals::interrupted()) || step_ == control.stop_after_step) {
            checkpoint();
            elapsed_wall_ += wall_seconds();
            stop_ = StopReason::interrupted;
            return stop_;
        }
        if (params_.feed_one_at_a_time) {
            // Tested at the checks only (every run is cut there), so the release steps do not
            // depend on where checkpoints and frames cut the run.
            if (!continue_mode_ && inserted_ < params_.n && step_ % params_.check_every == 0 &&
                system_->awake_count() == 0 && falling_.empty())
                try_insert();
        } else {
            while (!continue_mode_ && inserted_ < params_.n && time_ >= double(inserted_) * insertion_interval_) {
                const auto before = inserted_;
                try_insert();
                if (inserted_ == before) break;
            }
        }
        admit_falling();
        if (settling_start_ >= 0) system_->set_settling_damping(settling() ? params_.settling_damping : 0.0);
        // With nothing awake nothing moves until the next event: the clock jumps to it.
        const bool idle = closed_form_ && system_->awake_count() == 0;
        const std::int64_t span = next_due_step(control, idle) - step_;
        if (idle)
            skipped_steps_ += span;
        else
            system_->steps(std::size_t(span));
        released_particle_steps_ += span * inserted_;
        step_ += span;
        time_ = double(step_) * dt;
        if (step_ % params_.check_every == 0) sample_and_check_rest();
        frame();
        if (!control.checkpoint.empty()) {
            const bool by_steps = control.checkpoint_every > 0 && step_ % control.checkpoint_every == 0;
            const bool by_wall = control.checkpoint_wall > 0 &&
                                 std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= control.checkpoint_wall;
            if (by_steps || by_wall) {
                checkpoint();
                last_checkpoint = Clock::now();
            }
        }
        if (progress.due()) {
            const auto now = Clock::now();
            const double span = std::chrono::duration<double>(now - rate_time).count();
            if (span > 0) steps_per_second = double(step_ - rate_step) / span;
            rate_step = step_;
            rate_time = now;
            const double kinetic = system_->kinetic_energy() * units_.energy();
            progress.update(counting_steps ? double(step_) : double(inserted_),
                            "inserted " + std::to_string(inserted_) + "/" + std::to_string(params_.n) + " t=" +
                                fmt(time_si()) + " s KE=" + fmt(kinetic) + " J contacts=" +
                                std::to_string(system_->pair_contacts()) + " awake=" +
                                std::to_string(system_->awake_count()) + " falling=" +
                                std::to_string(falling_.spheres().size()) + " steps/s=" + fmt(steps_per_second, 3));
        }
    }
    elapsed_wall_ += wall_seconds();
    if (control.trajectory) control.trajectory->record(*this);  // the last frame is the packing
    progress.finish("stopped by " + std::string(to_string(stop_)) + " after " + std::to_string(step_) + " steps");
    return stop_;
}

double Deposition::relaxation_time_si() const {
    return rest_time_ >= 0 ? (rest_time_ - last_insertion_time_) * units_.time() : -1.0;
}

BulkMeasure Deposition::bulk() const {
    const auto& p = system_->particles();
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<double> overlap;
    for (const auto& c : system_->report_contacts()) {
        if (c.j == std::uint32_t(-1)) continue;
        pairs.emplace_back(c.i, c.j);
        overlap.push_back(c.result.overlap);
    }
    return measure_bulk(p.position, p.radius, system_->box().lx, system_->box().ly, pairs, overlap, params_.bulk_margin);
}

io::Packing Deposition::packing() const {
    io::Packing out;
    const auto& p = system_->particles();
    const auto all = spheres();  // with any still falling (a run stopped by a limit)
    const double L = units_.length;
    double top = 0;
    for (std::size_t i = 0; i < all.radius.size(); ++i) top = std::max(top, all.position[i].z() + all.radius[i]);
    out.edges = {system_->box().lx * L, system_->box().ly * L, std::max(top, 1e-300) * L};
    out.periodic = {true, true, false};
    for (std::size_t i = 0; i < all.radius.size(); ++i) {
        out.position.push_back(all.position[i] * L);
        out.radius.push_back(all.radius[i] * L);
        out.velocity.push_back(all.velocity[i] * units_.velocity());
        out.angular_velocity.push_back(all.angular_velocity[i] * units_.angular_velocity());
        out.id.push_back(std::int64_t(i));
    }
    std::size_t floor_contacts = 0;
    double max_overlap_ratio = 0;
    for (const auto& c : system_->report_contacts()) {
        if (c.j == std::uint32_t(-1)) { ++floor_contacts; continue; }
        auto& k = out.contacts;
        k.pairs.push_back({std::int64_t(c.i), std::int64_t(c.j)});
        k.overlap.push_back(c.result.overlap * L);
        k.contact_radius.push_back(c.result.contact_radius * L);
        k.normal_force.push_back(c.result.normal_force * units_.force);
        k.tangential_force.push_back(c.result.sliding_force * units_.force);
        k.rolling_torque.push_back(c.result.rolling_torque * units_.torque());
        const auto pc = model_->pair(p.radius[c.i], p.mass[c.i], p.radius[c.j], p.mass[c.j]);
        if (pc.critical_overlap > 0)
            max_overlap_ratio = std::max(max_overlap_ratio, c.result.overlap / (pc.critical_overlap * dem::jkr::overlap_ratio_zero_force));
    }
    params_.record(out.parameters);
    auto& q = out.parameters;
    if (continue_mode_) q.set("distribution", "from-packing");
    q.set("dt_used", time_step_.dt * units_.time());
    q.set("dt_criterion", time_step_.criterion);
    q.set("rayleigh_time", time_step_.rayleigh_time * units_.time());
    q.set("jkr_time", time_step_.jkr_time * units_.time());
    q.set("dt_stability_bound", stability_bound_si());
    q.set("mode", continue_mode_ ? "continue" : "deposit");
    q.set("steps", double(step_));
    q.set("simulated_time", time_si());
    q.set("stop_reason", to_string(stop_));
    q.set("at_rest", rest_time_ >= 0 ? "true" : "false");
    q.set("relaxation_time", relaxation_time_si());
    q.set("settling_start", settling_start_si());
    // One at a time: no fixed interval (NaN); the release times follow the bed.
    q.set("insertion_interval", params_.feed_one_at_a_time ? std::numeric_limits<double>::quiet_NaN() : insertion_interval_ * units_.time());
    q.set("inserted", double(inserted_));
    q.set("wall_time", elapsed_wall_);
    q.set("particle_steps", double(particle_steps()));
    q.set("released_particle_steps", double(released_particle_steps_));
    q.set("skipped_steps", double(skipped_steps_));
    const auto b = bulk();
    q.set("bed_top", b.bed_top * L);
    q.set("phi_bulk", b.phi);
    q.set("z_bulk", b.z_mean);
    q.set("necks_bulk", b.neck_mean);
    q.set("bulk_particles", double(b.bulk_particles));
    q.set("floor_contacts", double(floor_contacts));
    q.set("max_overlap_over_delta0", max_overlap_ratio);
    q.set("contact_model", dem::describe(params_.contact));
    // The observables are sampled at every rest check: a study run has tens of thousands of
    // samples, which were half of its packing file. The packing keeps every k-th of them (at most
    // --observable-samples) and the last, the state at rest; the checkpoint keeps them all.
    const std::size_t n_obs = obs_time_.size(), most = std::size_t(params_.observable_samples);
    // stride s keeps floor((n - 1)/s) + 1 samples and perhaps the last: s = ceil((n - 1)/(most - 2)).
    const std::size_t stride = most > 0 && n_obs > most ? (n_obs - 1 + most - 3) / (most - 2) : 1;
    q.set("observables_every", double(stride * std::size_t(params_.check_every)));
    auto series = [&](const std::vector<double>& v, double unit) {
        std::vector<double> s;
        for (std::size_t i = 0; i < v.size(); i += stride) s.push_back(v[i] * unit);
        if (!v.empty() && (v.size() - 1) % stride) s.push_back(v.back() * unit);
        return s;
    };
    out.observables["time"] = series(obs_time_, units_.time());
    out.observables["kinetic_energy"] = series(obs_kinetic_, units_.energy());
    out.observables["inserted"] = series(obs_inserted_, 1.0);
    out.observables["contacts"] = series(obs_contacts_, 1.0);
    out.observables["asleep"] = series(obs_asleep_, 1.0);
    out.observables["bed_height"] = series(obs_bed_, L);
    return out;
}

std::string Deposition::summary() const {
    const auto b = bulk();
    std::ostringstream s;
    s << "deposit: " << inserted_ << "/" << params_.n << " spheres, Ad = " << fmt(params_.ad) << " (r_p0 = "
      << fmt(params_.r0) << " m, U0 = " << fmt(params_.u0) << " m/s), dt = " << fmt(time_step_.dt * units_.time())
      << " s (" << time_step_.criterion << "); stopped by " << to_string(stop_) << " after " << step_ << " steps, "
      << fmt(time_si()) << " s simulated";
    if (rest_time_ >= 0) s << ", at rest " << fmt(relaxation_time_si()) << " s after the last insertion";
    if (settling_start_ >= 0)
        s << " (settling damping " << fmt(params_.settling_damping) << " from t = " << fmt(settling_start_si()) << " s)";
    if (b.empty)
        s << "; no bulk: the slab z in [" << fmt(b.slab_low * units_.length) << ", " << fmt(b.slab_high * units_.length)
          << "] m (--bulk-margin above the floor and below the bed top " << fmt(b.bed_top * units_.length)
          << " m) holds no particle centre, so phi and Z are undefined (NaN)";
    else
        s << "; bulk z in [" << fmt(b.slab_low * units_.length) << ", " << fmt(b.slab_high * units_.length) << "] m: phi = "
          << fmt(b.phi) << ", Z = " << fmt(b.z_mean) << " (+" << fmt(b.neck_mean) << " JKR necks) over "
          << b.bulk_particles << " particles";
    s << "; " << system_->pair_contacts() << " contacts, "
      << system_->floor_contacts() << " on the floor; " << system_->list_builds()
      << " neighbour-list builds; " << fmt(double(particle_steps()), 3) << " particle-steps integrated of "
      << fmt(double(released_particle_steps_), 3) << " (" << skipped_steps_ << " steps skipped with nothing awake); wall time "
      << fmt(elapsed_wall_, 3) << " s (" << fmt(elapsed_wall_ > 0 ? double(step_) / elapsed_wall_ : 0, 3) << " steps/s).";
    return s.str();
}

}  // namespace sizetopo::deposit
