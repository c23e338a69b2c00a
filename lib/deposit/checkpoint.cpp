// Checkpoints of a deposition: everything that determines the future (state, contact
// histories, RNG, step, insertion and rest bookkeeping), so a resumed run is bitwise identical.
#include <algorithm>
#include <cstring>

#include "core/error.hpp"
#include "core/signals.hpp"
#include "deposit/deposition.hpp"
#include "io/h5.hpp"
#include "io/parameter_set.hpp"

namespace sizetopo::deposit {

namespace {
const std::string C = "/checkpoint";
const std::string format_name = "sizetopo-deposit-checkpoint";
// 2: spheres in closed-form flight, column heights, the sleepers' wake references, work counters
// (a version-1 file has none of them and resumes without).
constexpr double format_version = 2;
}  // namespace

void Deposition::write_checkpoint(const std::string& path, const TrajectoryRecord* trajectory) const {
    io::H5Out out;
    out.group(C);
    out.attr(C, "format", format_name);
    out.attr(C, "format_version", format_version);
    out.attr(C, "step", std::int64_t(step_));
    out.attr(C, "inserted", std::int64_t(inserted_));
    out.attr(C, "step_limit", std::int64_t(step_limit_));
    out.attr(C, "continue_mode", std::int64_t(continue_mode_));
    out.attr(C, "rest_passes", std::int64_t(rest_passes_));
    out.attr(C, "rest_time", rest_time_);
    out.attr(C, "settling_start", settling_start_);
    out.attr(C, "elastic_checks", std::int64_t(elastic_checks_));
    out.attr(C, "lid", system_->lid());
    out.attr(C, "last_insertion_time", last_insertion_time_);
    out.attr(C, "elapsed_wall", elapsed_wall_);
    out.attr(C, "box_lx", system_->box().lx);
    out.attr(C, "box_ly", system_->box().ly);
    out.attr(C, "particle_steps", std::int64_t(particle_steps()));
    out.attr(C, "released_particle_steps", std::int64_t(released_particle_steps_));
    out.attr(C, "skipped_steps", std::int64_t(skipped_steps_));
    out.attr(C, "fill_over", std::int64_t(fill_over_));
    io::ParameterSet record;
    params_.record(record);
    record.write(out, "/parameters");
    // Scaled-unit state, bit for bit.
    const auto& p = system_->particles();
    out.write(C + "/radii", radii_);
    out.write(C + "/position", p.position);
    out.write(C + "/velocity", p.velocity);
    out.write(C + "/angular_velocity", p.angular_velocity);
    out.write(C + "/force", p.force);
    out.write(C + "/torque", p.torque);
    std::vector<std::int64_t> asleep;
    for (std::size_t k = 0; k < system_->asleep().size(); ++k)
        if (system_->asleep()[k]) asleep.push_back(std::int64_t(k));
    out.write(C + "/asleep", asleep);
    out.write(C + "/quiet_checks", std::vector<std::int64_t>(quiet_checks_.begin(), quiet_checks_.end()));
    std::vector<Vec3> sleep_force;
    std::vector<double> sleep_capacity;
    for (const auto& r : system_->sleep_references()) {  // in the order of /asleep
        sleep_force.push_back(r.force);
        sleep_capacity.push_back(r.capacity);
    }
    out.write(C + "/sleep_force", sleep_force);
    out.write(C + "/sleep_capacity", sleep_capacity);
    std::vector<std::int64_t> falling_id, falling_step;
    std::vector<Vec3> falling_start;
    std::vector<double> falling_radius;
    for (const auto& f : falling_.spheres()) {
        falling_id.push_back(f.id);
        falling_step.push_back(f.start_step);
        falling_start.push_back(f.start);
        falling_radius.push_back(f.radius);
    }
    out.write(C + "/falling_id", falling_id);
    out.write(C + "/falling_step", falling_step);
    out.write(C + "/falling_start", falling_start);
    out.write(C + "/falling_radius", falling_radius);
    out.write(C + "/column_centres", columns_.centres());
    out.write(C + "/column_radii", columns_.radii());
    const auto& undamped = system_->undamped_for();
    out.write(C + "/undamped_for", std::vector<std::int64_t>(undamped.begin(), undamped.end()));
    std::vector<std::int64_t> rng(4);
    std::memcpy(rng.data(), insertion_rng_.state(), 4 * sizeof(std::uint64_t));
    out.write(C + "/rng_state", rng);
    const auto contacts = system_->stored_contacts();
    std::vector<std::int64_t> pairs;
    std::vector<Vec3> sliding, rolling;
    std::vector<double> twist, jkr_guess;
    for (const auto& c : contacts) {
        pairs.push_back(c.i);
        pairs.push_back(c.j == std::uint32_t(-1) ? -1 : std::int64_t(c.j));
        sliding.push_back(c.history.sliding);
        rolling.push_back(c.history.rolling);
        twist.push_back(c.history.twist);
        jkr_guess.push_back(c.history.jkr_guess);
    }
    out.write_table(C + "/contact_pairs", pairs, 2);
    out.write(C + "/contact_sliding", sliding);
    out.write(C + "/contact_rolling", rolling);
    out.write(C + "/contact_twist", twist);
    out.write(C + "/contact_jkr_guess", jkr_guess);
    out.write(C + "/obs_time", obs_time_);
    out.write(C + "/obs_kinetic", obs_kinetic_);
    out.write(C + "/obs_inserted", obs_inserted_);
    out.write(C + "/obs_contacts", obs_contacts_);
    out.write(C + "/obs_asleep", obs_asleep_);
    out.write(C + "/obs_bed", obs_bed_);
    if (trajectory) {
        const std::string T = C + "/trajectory";
        out.group(T);
        out.attr(T, "target", trajectory->target);
        out.attr(T, "temporary", trajectory->temporary);
        out.attr(T, "every", std::int64_t(trajectory->every));
        out.attr(T, "frames", std::int64_t(trajectory->frames));
        out.attr(T, "last_step", std::int64_t(trajectory->last_step));
    }
    out.commit(path);
    signals::set_exit_note("deposit: stopped at once by a third signal; kept: the checkpoint " + path + " of step " +
                           std::to_string(step_) + " (continue with --resume " + path + ")");
}

std::unique_ptr<Deposition> Deposition::resume(const std::string& path) {
    const auto in = io::H5In::open(path);
    if (in.attr_string(C, "format").value_or("") != format_name)
        data_error(in.where(C), "not a deposit checkpoint (attribute 'format' is not '" + format_name + "')");
    const double version = in.attr_double(C, "format_version").value_or(-1);
    if (version != format_version && version != 1)
        data_error(in.where(C), "checkpoint format version " + std::to_string(in.attr_double(C, "format_version").value_or(-1)) +
                                    " is not the supported " + std::to_string(format_version));
    auto attr_int = [&](const char* name) {
        const auto v = in.attr_double(C, name);
        if (!v) data_error(in.where(C), std::string("attribute '") + name + "' is missing");
        return std::int64_t(*v);
    };
    auto attr_num = [&](const char* name) {
        const auto v = in.attr_double(C, name);
        if (!v) data_error(in.where(C), std::string("attribute '") + name + "' is missing");
        return *v;
    };
    std::unique_ptr<Deposition> d(new Deposition());
    const Parameters p = Parameters::from_record(io::ParameterSet::read(in, "/parameters"), in.name());
    try {
        p.validate();
    } catch (const Error& e) {
        data_error(in.where("/parameters"), std::string("invalid parameters: ") + e.what());
    }
    d->radii_ = in.read_doubles(C + "/radii", {long(p.n)});
    for (double r : d->radii_)
        if (!(r > 0 && std::isfinite(r))) data_error(in.where(C + "/radii"), "radius not finite and positive");
    d->setup(p);
    const double lx = attr_num("box_lx"), ly = attr_num("box_ly");
    if (lx != d->system_->box().lx || ly != d->system_->box().ly)
        data_error(in.where(C), "box edges do not match the recorded footprint");
    d->step_ = attr_int("step");
    d->inserted_ = attr_int("inserted");
    d->step_limit_ = attr_int("step_limit");
    d->continue_mode_ = attr_int("continue_mode") != 0;
    d->rest_passes_ = int(attr_int("rest_passes"));
    d->rest_time_ = attr_num("rest_time");
    d->settling_start_ = in.attr_double(C, "settling_start").value_or(-1.0);  // absent before settling existed
    d->elastic_checks_ = int(in.attr_double(C, "elastic_checks").value_or(0));
    d->system_->set_lid(attr_num("lid"));
    d->last_insertion_time_ = attr_num("last_insertion_time");
    d->elapsed_wall_ = attr_num("elapsed_wall");
    if (d->step_ < 0 || d->inserted_ < 0 || d->inserted_ > p.n)
        data_error(in.where(C), "step or inserted count out of range");
    d->time_ = double(d->step_) * d->system_->dt();
    d->closed_form_ = p.sleeping && !d->continue_mode_ && version >= 2;
    d->particle_steps_ = std::int64_t(in.attr_double(C, "particle_steps").value_or(0));
    d->released_particle_steps_ = std::int64_t(in.attr_double(C, "released_particle_steps").value_or(0));
    d->skipped_steps_ = std::int64_t(in.attr_double(C, "skipped_steps").value_or(0));
    // Version 1 slept only after the fill: as if it were over once settling had started.
    d->fill_over_ = in.attr_double(C, "fill_over").value_or(d->settling_start_ >= 0 ? 1 : 0) != 0;
    if (d->fill_over_) d->system_->set_quiet_damping(0.0, 0);
    // The spheres still falling are the last ones released; the system holds the others.
    const long falling = version >= 2 ? long(in.read_ints(C + "/falling_id", {-1}).size()) : 0;
    if (falling > d->inserted_) data_error(in.where(C + "/falling_id"), "more falling spheres than released");
    if (falling > 0) {
        const auto id = in.read_ints(C + "/falling_id", {falling});
        const auto step = in.read_ints(C + "/falling_step", {falling});
        const auto start = in.read_vec3(C + "/falling_start", falling);
        const auto radius = in.read_doubles(C + "/falling_radius", {falling});
        for (long f = 0; f < falling; ++f) {
            if (id[f] != d->inserted_ - falling + f || step[f] < 0 || step[f] > d->step_ || !start[f].allFinite() ||
                radius[f] != d->radii_[std::size_t(id[f])])
                data_error(in.where(C + "/falling_id"), "falling sphere " + std::to_string(f) + " is inconsistent with the release record");
            d->falling_.release(id[f], start[f], radius[f], step[f]);
        }
    }
    if (version >= 2) {
        const auto radii = in.read_doubles(C + "/column_radii", {-1});
        const auto centres = in.read_vec3(C + "/column_centres", long(radii.size()));
        for (std::size_t k = 0; k < radii.size(); ++k) {
            if (!centres[k].allFinite() || !(radii[k] > 0))
                data_error(in.where(C + "/column_centres"), "sphere " + std::to_string(k) + " is not finite");
            d->columns_.add(centres[k], radii[k]);
        }
    }
    const long m = long(d->inserted_) - falling;
    const auto position = in.read_vec3(C + "/position", m);
    const auto velocity = in.read_vec3(C + "/velocity", m);
    const auto angular = in.read_vec3(C + "/angular_velocity", m);
    const auto force = in.read_vec3(C + "/force", m);
    const auto torque = in.read_vec3(C + "/torque", m);
    for (long k = 0; k < m; ++k) {
        if (!position[k].allFinite() || !velocity[k].allFinite() || !angular[k].allFinite() || !force[k].allFinite() ||
            !torque[k].allFinite())
            data_error(in.where(C), "state of particle " + std::to_string(k) + " is not finite");
        d->system_->add_particle(position[k], velocity[k], angular[k], d->radii_[std::size_t(k)]);
        auto& parts = d->system_->particles();
        parts.position[std::size_t(k)] = position[k];  // bit for bit (add_particle wraps)
        parts.force[std::size_t(k)] = force[k];
        parts.torque[std::size_t(k)] = torque[k];
    }
    if (version >= 2) {
        std::vector<std::uint32_t> undamped;
        for (const auto k : in.read_ints(C + "/undamped_for", {m})) {
            if (k < 0 || k > std::int64_t(UINT32_MAX)) data_error(in.where(C + "/undamped_for"), "count out of range");
            undamped.push_back(std::uint32_t(k));
        }
        d->system_->restore_undamped_for(undamped);
    }
    const auto rng = in.read_ints(C + "/rng_state", {4});
    std::uint64_t state[4];
    std::memcpy(state, rng.data(), sizeof state);
    d->insertion_rng_.set_state(state);
    const auto pairs = in.read_ints(C + "/contact_pairs", {-1, 2});
    const long nc = long(pairs.size() / 2);
    const auto sliding = in.read_vec3(C + "/contact_sliding", nc);
    const auto rolling = in.read_vec3(C + "/contact_rolling", nc);
    const auto twist = in.read_doubles(C + "/contact_twist", {nc});
    const auto jkr_guess = in.read_doubles(C + "/contact_jkr_guess", {nc});
    std::vector<StoredContact> contacts;
    for (long c = 0; c < nc; ++c) {
        const auto i = pairs[2 * c], j = pairs[2 * c + 1];
        if (i < 0 || i >= m || j < -1 || j >= m || (j >= 0 && j <= i))
            data_error(in.where(C + "/contact_pairs"), "contact " + std::to_string(c) + " (" + std::to_string(i) + ", " +
                                                           std::to_string(j) + ") is not a valid pair of 0.." + std::to_string(m - 1));
        dem::ContactHistory h;
        h.sliding = sliding[c];
        h.rolling = rolling[c];
        h.twist = twist[c];
        h.jkr_guess = jkr_guess[c];
        h.touching = true;
        contacts.push_back({std::uint32_t(i), j < 0 ? std::uint32_t(-1) : std::uint32_t(j), h});
    }
    try {
        d->system_->restore_contacts(contacts);
    } catch (const Error& e) {
        data_error(in.where(C + "/contact_pairs"), e.what());
    }
    if (in.exists(C + "/asleep")) {  // absent before sleeping existed
        std::vector<std::uint32_t> asleep;
        for (const auto k : in.read_ints(C + "/asleep", {-1})) {
            if (k < 0 || k >= m) data_error(in.where(C + "/asleep"), "particle " + std::to_string(k) + " out of range");
            asleep.push_back(std::uint32_t(k));
        }
        d->system_->sleep(asleep);
        if (version >= 2) {
            const long sleepers = long(asleep.size());
            const auto force = in.read_vec3(C + "/sleep_force", sleepers);
            const auto capacity = in.read_doubles(C + "/sleep_capacity", {sleepers});
            std::vector<System::SleepReference> references;
            for (long k = 0; k < sleepers; ++k) references.push_back({asleep[std::size_t(k)], force[k], capacity[k]});
            std::sort(references.begin(), references.end(),
                      [](const auto& a, const auto& b) { return a.particle < b.particle; });
            d->system_->restore_sleep_references(references);
        }
        for (const auto q : in.read_ints(C + "/quiet_checks", {-1})) {
            if (q < 0 || q > 65535) data_error(in.where(C + "/quiet_checks"), "count out of range");
            d->quiet_checks_.push_back(std::uint16_t(q));
        }
    }
    d->obs_time_ = in.read_doubles(C + "/obs_time", {-1});
    const long no = long(d->obs_time_.size());
    d->obs_kinetic_ = in.read_doubles(C + "/obs_kinetic", {no});
    d->obs_inserted_ = in.read_doubles(C + "/obs_inserted", {no});
    d->obs_contacts_ = in.read_doubles(C + "/obs_contacts", {no});
    d->obs_asleep_ = in.exists(C + "/obs_asleep") ? in.read_doubles(C + "/obs_asleep", {no})
                                                  : std::vector<double>(std::size_t(no), 0.0);  // before sleeping
    d->obs_bed_ = in.read_doubles(C + "/obs_bed", {no});
    const std::string T = C + "/trajectory";
    if (in.exists(T)) {
        TrajectoryRecord t;
        t.target = in.attr_string(T, "target").value_or("");
        t.temporary = in.attr_string(T, "temporary").value_or("");
        t.every = std::int64_t(in.attr_double(T, "every").value_or(0));
        t.frames = std::int64_t(in.attr_double(T, "frames").value_or(-1));
        t.last_step = std::int64_t(in.attr_double(T, "last_step").value_or(-2));
        if (t.target.empty() || t.temporary.empty() || t.every <= 0 || t.frames < 0 || t.last_step > d->step_ ||
            (t.frames > 0) != (t.last_step >= 0))
            data_error(in.where(T), "incomplete or inconsistent trajectory record");
        d->resumed_trajectory_ = t;
    }
    return d;
}

}  // namespace sizetopo::deposit
