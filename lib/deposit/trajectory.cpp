// Frames of a deposition and the trajectory's checkpoint record.
#include "deposit/trajectory.hpp"
#include "io/xdmf.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "deposit/deposition.hpp"
#include "deposit/bulk_measure.hpp"
#include "io/output_file.hpp"

namespace sizetopo::deposit {

io::TrajectoryLayout trajectory_layout(const Deposition& run) {
    io::TrajectoryLayout layout;
    layout.capacity = std::size_t(run.parameters().n);
    layout.periodic = {true, true, false};
    layout.observables = {{"kinetic_energy", "J"}, {"contacts", ""}, {"bed_height", "m"}};
    return layout;
}

io::TrajectoryFrame trajectory_frame(const Deposition& run) {
    const auto p = run.spheres();  // with the spheres still falling in closed form
    const auto& u = run.units();
    const double L = u.length;
    io::TrajectoryFrame f;
    f.step = run.step();
    f.time = run.time_si();
    double top = 0;
    const std::size_t n = p.radius.size();
    for (std::size_t i = 0; i < n; ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
    f.edges = {run.system().box().lx * L, run.system().box().ly * L, std::max(top, 1e-300) * L};
    f.position.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        f.position.push_back(p.position[i] * L);
        f.radius.push_back(p.radius[i] * L);
        f.velocity.push_back(p.velocity[i] * u.velocity());
        f.angular_velocity.push_back(p.angular_velocity[i] * u.angular_velocity());
    }
    std::vector<char> in_bed(n, 0);
    for (std::size_t i = 0; i < run.system().particles().size(); ++i) in_bed[i] = run.system().contact_count()[i] > 0;
    f.observables = {run.system().kinetic_energy() * u.energy(), double(run.system().pair_contacts()),
                     bed_top(p.position, p.radius, run.system().box().lx, run.system().box().ly, &in_bed) * L};
    return f;
}

Trajectory::Trajectory(const std::string& target, std::int64_t every, const Deposition& run) : every_(every) {
    if (every <= 0) usage_error("--trajectory-every must be > 0 steps, got " + std::to_string(every));
    writer_ = std::make_unique<io::TrajectoryWriter>(target, trajectory_layout(run));
}

Trajectory::Trajectory(const TrajectoryRecord& record, const Deposition& run)
    : writer_(io::TrajectoryWriter::adopt(record.target, record.temporary, trajectory_layout(run), record.frames,
                                          record.last_step)),
      every_(record.every) {
    if (every_ <= 0) internal_error("trajectory record with interval " + std::to_string(every_));
    if (record.frames > 0 && record.last_step > run.step())
        internal_error("the trajectory's last frame lies after the checkpoint");
}

void Trajectory::record(const Deposition& run) {
    if (run.step() == writer_->last_step() || run.inserted() == 0) return;
    writer_->append(trajectory_frame(run));
}

TrajectoryRecord Trajectory::state() const {
    return {writer_->target(), writer_->temporary(), every_, writer_->frames(), writer_->last_step()};
}

void check_trajectory_options(const TrajectoryOptions& o, const std::string& output, bool resuming) {
    if (o.drop && !resuming) usage_error("--no-trajectory applies to --resume only");
    if (o.drop && !o.path.empty()) usage_error("--no-trajectory and --trajectory exclude each other");
    if (o.path.empty()) {
        if ((o.every_given || o.interval_given) && !resuming) usage_error("--trajectory-every/--trajectory-interval need --trajectory FILE");
        return;
    }
    if (o.path == "-") usage_error("--trajectory needs a file (it is written as the run goes), not stdout");
    if (o.path == output) usage_error("--trajectory and -o name the same file " + o.path);
    const std::string sidecar = io::xdmf_sidecar_path(o.path);
    if (output != "-" && sidecar == io::xdmf_sidecar_path(output))
        usage_error("--trajectory " + o.path + " and -o " + output + " would share the XDMF sidecar " + sidecar);
    std::error_code ec;
    if (std::filesystem::exists(o.path, ec) && !std::filesystem::is_regular_file(o.path, ec))
        usage_error("--trajectory " + o.path + " is not a regular file");
    if (o.every_given && o.every <= 0) usage_error("--trajectory-every must be > 0 steps, got " + std::to_string(o.every));
    if (o.interval_given && !(o.interval > 0 && std::isfinite(o.interval)))
        usage_error("--trajectory-interval must be > 0 s, got " + std::to_string(o.interval));
    io::check_writable(o.path);
}

std::unique_ptr<Trajectory> open_trajectory(const Deposition& run, const TrajectoryOptions& o) {
    const auto& record = run.resumed_trajectory();
    if (record && !o.drop && (o.path.empty() || o.path == record->target)) {
        if (o.interval_given || (o.every_given && o.every != record->every))
            usage_error("the resumed trajectory " + record->target + " keeps its interval of " + std::to_string(record->every) + " steps");
        return std::make_unique<Trajectory>(*record, run);
    }
    if (o.path.empty()) {
        if (o.every_given || o.interval_given) usage_error("--trajectory-every/--trajectory-interval need --trajectory FILE");
        return nullptr;
    }
    if (record && !o.drop)
        std::cerr << "deposit: warning: the checkpoint's trajectory " << record->target << " (kept in " << record->temporary
                  << ") is not continued; " << o.path << " starts at step " << run.step() << "\n";
    std::int64_t every = o.every;
    if (o.interval_given) every = std::max<std::int64_t>(1, std::llround(o.interval / (run.time_step().dt * run.units().time())));
    return std::make_unique<Trajectory>(o.path, every, run);
}

}  // namespace sizetopo::deposit
