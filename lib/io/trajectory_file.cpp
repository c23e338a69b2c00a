// Trajectory writer (H5MD step/time/value elements with an id fill value for absent particles,
// written frame by frame to disk) and reader.
#include "io/trajectory_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "core/signals.hpp"
#include "core/version.hpp"
#include "io/output_file.hpp"
#include "io/xdmf.hpp"

namespace sizetopo::io {

namespace {
const std::string P = "/particles/all";
const std::string STEP = P + "/position/step", TIME = P + "/position/time";
constexpr const char* format_name = "sizetopo-trajectory";
constexpr hsize_t particle_chunk = 1024;  // particles per chunk: absent particles cost no storage
const double nan_fill = std::numeric_limits<double>::quiet_NaN();
const std::int64_t id_fill = -1;           // H5MD 1.1: an id equal to the fill value is no particle

/// Per-particle elements: name, components, unit.
struct Element {
    const char* name;
    int components;
    const char* unit;
};
constexpr Element elements[] = {{"position", 3, "m"}, {"velocity", 3, "m s-1"}, {"angular_velocity", 3, "rad s-1"}, {"radius", 1, "m"}};

std::string value_of(const std::string& element) { return P + "/" + element + "/value"; }
std::string observable(const std::string& name) { return "/observables/" + name; }

/// Every dataset whose first axis is the frame (resized together; step/time are shared links).
std::vector<std::string> series_paths(const TrajectoryLayout& layout) {
    std::vector<std::string> paths{STEP, TIME, P + "/id/value", P + "/box/edges/value", observable("particle_count") + "/value"};
    for (const auto& e : elements) paths.push_back(value_of(e.name));
    for (const auto& [name, unit] : layout.observables) paths.push_back(observable(name) + "/value");
    return paths;
}

std::string temporary_for(const std::string& target) { return target + ".tmp." + std::to_string(::getpid()); }

void flatten(const std::vector<Vec3>& v, std::vector<double>& out) {
    out.resize(3 * v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) out[3 * i + std::size_t(k)] = v[i][k];
}

/// Reads row `row` (the first `count` particles) of a [T][C] or [T][C][3] dataset of `in`.
template <class T>
std::vector<T> read_row(const H5In& in, const std::string& path, hid_t mem_type, std::size_t row, std::size_t count) {
    const auto dims = in.shape(path);
    if (dims.size() < 2 || row >= dims[0] || count > dims[1]) data_error(in.where(path), "frame " + std::to_string(row) + " is not in the dataset");
    Handle ds(H5Dopen2(in.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
    Handle file_space(H5Dget_space(ds.get()), H5Sclose);
    std::vector<hsize_t> start(dims.size(), 0), n = dims;
    start[0] = row;
    n[0] = 1;
    n[1] = count;
    std::size_t total = 1;
    for (auto d : n) total *= d;
    std::vector<T> out(total);
    if (total == 0) return out;
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, n.data(), nullptr);
    Handle mem_space(H5Screate_simple(int(n.size()), n.data(), nullptr), H5Sclose);
    if (H5Dread(ds.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, out.data()) < 0)
        data_error(in.where(path), "cannot read frame " + std::to_string(row));
    return out;
}
}  // namespace

TrajectoryWriter::TrajectoryWriter(const std::string& target, const TrajectoryLayout& layout)
    : target_(target), temporary_(temporary_for(target)), layout_(layout) {
    if (layout.capacity == 0) usage_error("a trajectory needs at least one particle");
    signals::install();
    signals::register_temporary(temporary_);
    try {
        file_ = std::make_unique<H5Stream>(H5Stream::create(temporary_));
        create_layout();
        file_->flush();
    } catch (...) {
        file_.reset();
        ::unlink(temporary_.c_str());
        signals::unregister_temporary(temporary_);
        done_ = true;
        throw;
    }
}

void TrajectoryWriter::create_layout() {
    auto& f = *file_;
    // H5MD 1.1 metadata, as in packing.h5.
    f.group("/h5md");
    f.attr("/h5md", "version", std::vector<std::int64_t>{1, 1});
    f.group("/h5md/author");
    f.attr("/h5md/author", "name", std::string("sizetopo user"));
    f.group("/h5md/creator");
    f.attr("/h5md/creator", "name", std::string("sizetopo"));
    f.attr("/h5md/creator", "version", std::string(version_string()));
    f.attr("/h5md", "sizetopo_format", std::string(format_name));
    const hsize_t C = layout_.capacity;
    const hsize_t chunk = std::min<hsize_t>(C, particle_chunk);
    f.create_series(STEP, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, {}, nullptr);
    f.create_series(TIME, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, {}, nullptr, "s");
    for (const auto& e : elements) {
        const std::string g = P + "/" + e.name;
        if (e.components == 3)
            f.create_series(g + "/value", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {C, 3}, {chunk, 3}, &nan_fill, e.unit);
        else
            f.create_series(g + "/value", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {C}, {chunk}, &nan_fill, e.unit);
        if (g + "/step" != STEP) {
            f.hard_link(STEP, g + "/step");
            f.hard_link(TIME, g + "/time");
        }
    }
    f.create_series(P + "/id/value", H5T_STD_I64LE, H5T_NATIVE_INT64, {C}, {chunk}, &id_fill);
    f.hard_link(STEP, P + "/id/step");
    f.hard_link(TIME, P + "/id/time");
    // The box: x and y periodic with fixed edges; z open, its edge the top of the highest sphere of
    // the frame (a placeholder for H5MD). Time-dependent, so step/time are position's (H5MD 1.1).
    f.group(P + "/box");
    f.attr(P + "/box", "dimension", std::int64_t(3));
    std::vector<std::string> boundary;
    for (bool periodic : layout_.periodic) boundary.push_back(periodic ? "periodic" : "none");
    f.attr(P + "/box", "boundary", boundary);
    f.create_series(P + "/box/edges/value", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}, {3}, nullptr, "m");
    f.hard_link(STEP, P + "/box/edges/step");
    f.hard_link(TIME, P + "/box/edges/time");
    f.create_series(observable("particle_count") + "/value", H5T_STD_I64LE, H5T_NATIVE_INT64, {}, {}, nullptr);
    f.hard_link(STEP, observable("particle_count") + "/step");
    f.hard_link(TIME, observable("particle_count") + "/time");
    for (const auto& [name, unit] : layout_.observables) {
        f.create_series(observable(name) + "/value", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, {}, nullptr, unit);
        f.hard_link(STEP, observable(name) + "/step");
        f.hard_link(TIME, observable(name) + "/time");
    }
}

std::unique_ptr<TrajectoryWriter> TrajectoryWriter::adopt(const std::string& target, const std::string& kept,
                                                          const TrajectoryLayout& layout, std::int64_t frames,
                                                          std::int64_t last_step) {
    std::unique_ptr<TrajectoryWriter> w(new TrajectoryWriter());
    w->target_ = target;
    w->temporary_ = temporary_for(target);
    w->layout_ = layout;
    w->done_ = true;  // until the kept file is ours: an error before that must not delete it
    {
        H5Stream f = H5Stream::open(kept);
        if (f.attr_text("/h5md", "sizetopo_format") != format_name)
            data_error(kept, "not a sizetopo trajectory (attribute /h5md/sizetopo_format is not '" + std::string(format_name) + "')");
        const auto dims = f.shape(value_of("position"));
        if (dims.size() != 3 || dims[1] != layout.capacity || dims[2] != 3)
            data_error(kept + ": " + value_of("position"), "expected [*][" + std::to_string(layout.capacity) + "][3] for this run");
        const auto steps = f.read_ints(STEP);
        if (std::int64_t(steps.size()) < frames)
            data_error(kept + ": " + STEP, "holds " + std::to_string(steps.size()) + " frames, the checkpoint counts " +
                                               std::to_string(frames));
        if (frames > 0 && steps[std::size_t(frames - 1)] != last_step)
            data_error(kept + ": " + STEP, "frame " + std::to_string(frames - 1) + " is at step " +
                                               std::to_string(steps[std::size_t(frames - 1)]) + ", the checkpoint says " +
                                               std::to_string(last_step));
        // Frames written after the checkpoint (a run killed later) are dropped.
        for (const auto& path : series_paths(layout)) {
            if (!f.exists(path)) data_error(kept, "dataset " + path + " is missing");
            f.resize(path, hsize_t(frames));
        }
        f.close();
    }
    if (kept != w->temporary_ && std::rename(kept.c_str(), w->temporary_.c_str()) != 0)
        io_error(kept, std::string("cannot move the kept trajectory to ") + w->temporary_ + ": " + std::strerror(errno));
    w->done_ = false;
    signals::install();
    signals::register_temporary(w->temporary_);
    w->file_ = std::make_unique<H5Stream>(H5Stream::open(w->temporary_));
    w->frames_ = frames;
    w->last_step_ = frames > 0 ? last_step : -1;
    return w;
}

TrajectoryWriter::~TrajectoryWriter() {
    if (done_) return;
    try {
        if (file_) file_->close();
    } catch (...) {
    }
    file_.reset();
    ::unlink(temporary_.c_str());
    signals::unregister_temporary(temporary_);
}

void TrajectoryWriter::append(const TrajectoryFrame& frame) {
    if (done_ || !file_) internal_error("trajectory " + target_ + " is closed");
    const std::size_t n = frame.radius.size();
    if (n > layout_.capacity || frame.position.size() != n || frame.velocity.size() != n || frame.angular_velocity.size() != n)
        internal_error("trajectory frame of " + std::to_string(n) + " particles does not fit the layout");
    if (frame.observables.size() != layout_.observables.size()) internal_error("trajectory frame: wrong number of observables");
    if (frame.step <= last_step_) internal_error("trajectory frames must have increasing steps");
    auto& f = *file_;
    const hsize_t row = hsize_t(frames_);
    // The per-particle values first, step/time last: a frame counts once its step is written.
    std::vector<double> flat;
    flatten(frame.position, flat);
    f.write_row(value_of("position"), row, H5T_NATIVE_DOUBLE, flat.data(), n);
    flatten(frame.velocity, flat);
    f.write_row(value_of("velocity"), row, H5T_NATIVE_DOUBLE, flat.data(), n);
    flatten(frame.angular_velocity, flat);
    f.write_row(value_of("angular_velocity"), row, H5T_NATIVE_DOUBLE, flat.data(), n);
    f.write_row(value_of("radius"), row, H5T_NATIVE_DOUBLE, frame.radius.data(), n);
    std::vector<std::int64_t> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = std::int64_t(i);
    f.write_row(P + "/id/value", row, H5T_NATIVE_INT64, ids.data(), n);
    f.write_row(P + "/box/edges/value", row, H5T_NATIVE_DOUBLE, frame.edges.data(), 3);
    const std::int64_t count = std::int64_t(n);
    f.write_row(observable("particle_count") + "/value", row, H5T_NATIVE_INT64, &count, 1);
    for (std::size_t k = 0; k < layout_.observables.size(); ++k)
        f.write_row(observable(layout_.observables[k].first) + "/value", row, H5T_NATIVE_DOUBLE, &frame.observables[k], 1);
    f.write_row(TIME, row, H5T_NATIVE_DOUBLE, &frame.time, 1);
    f.write_row(STEP, row, H5T_NATIVE_INT64, &frame.step, 1);
    f.flush();
    ++frames_;
    last_step_ = frame.step;
}

void TrajectoryWriter::commit(const ParameterSet& parameters, const Provenance& provenance) {
    if (done_ || !file_) internal_error("trajectory " + target_ + " is closed");
    auto& f = *file_;
    f.group("/parameters");
    parameters.write(f, "/parameters");
    provenance.write(f);
    // The sidecar is streamed from the time axis, read in blocks (flat memory), before the close.
    OutputStream sidecar(xdmf_sidecar_path(target_));
    constexpr std::size_t block = 4096;
    std::vector<std::int64_t> counts;
    std::vector<double> times;
    std::size_t first = 0;
    const std::size_t frames = std::size_t(frames_);
    auto frame = [&](std::size_t k) {
        if (counts.empty() || k < first || k >= first + counts.size()) {
            first = k;
            const std::size_t n = std::min(block, frames - k);
            counts = f.read_ints(observable("particle_count") + "/value", k, n);
            times = f.read_doubles(TIME, k, n);
        }
        return XdmfFrame{times[k - first], k, std::size_t(counts[k - first])};
    };
    write_xdmf_time_series(sidecar, target_, frames, layout_.capacity, frame, value_of("position"),
                           {{"radius", value_of("radius"), 1, false},
                            {"velocity", value_of("velocity"), 3, false},
                            {"angular_velocity", value_of("angular_velocity"), 3, false},
                            {"id", P + "/id/value", 1, true}});
    f.close();
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
        const int e = errno;
        ::unlink(temporary_.c_str());
        signals::unregister_temporary(temporary_);
        done_ = true;
        io_error(target_, std::string("cannot rename the trajectory into place: ") + std::strerror(e));
    }
    signals::unregister_temporary(temporary_);
    done_ = true;
    sidecar.commit();
}

void TrajectoryWriter::keep() {
    if (done_) return;
    if (file_) file_->close();
    file_.reset();
    signals::unregister_temporary(temporary_);
    done_ = true;
}

// ---------------------------------------------------------------------------------------------
TrajectoryIndex read_trajectory_index(const H5In& in) {
    if (in.attr_string("/h5md", "sizetopo_format").value_or("") != format_name)
        data_error(in.name(), "not a sizetopo trajectory (attribute /h5md/sizetopo_format is missing)");
    TrajectoryIndex t;
    t.step = in.read_ints(STEP, {-1});
    const long n = long(t.step.size());
    t.time = in.read_doubles(TIME, {n});
    t.count = in.read_ints(observable("particle_count") + "/value", {n});
    const auto dims = in.shape(value_of("position"));
    if (dims.size() != 3 || long(dims[0]) != n || dims[2] != 3)
        data_error(in.where(value_of("position")), "expected [" + std::to_string(n) + "][*][3]");
    t.capacity = dims[1];
    for (long k = 0; k < n; ++k)
        if (t.count[std::size_t(k)] < 0 || std::size_t(t.count[std::size_t(k)]) > t.capacity)
            data_error(in.where(observable("particle_count") + "/value"), "frame " + std::to_string(k) + " has an impossible particle count");
    return t;
}

Packing read_trajectory_frame(const H5In& in, std::int64_t k) {
    const auto index = read_trajectory_index(in);
    const std::int64_t frames = std::int64_t(index.frames());
    if (k < 0) k += frames;
    if (k < 0 || k >= frames) data_error(in.name(), "no frame " + std::to_string(k) + " (the trajectory has " + std::to_string(frames) + ")");
    const std::size_t row = std::size_t(k), n = std::size_t(index.count[row]);
    Packing p;
    p.source = in.name();
    p.sha256 = in.sha256();
    auto vec3 = [&](const std::string& element) {
        const auto flat = read_row<double>(in, value_of(element), H5T_NATIVE_DOUBLE, row, n);
        std::vector<Vec3> v(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
        return v;
    };
    p.position = vec3("position");
    p.velocity = vec3("velocity");
    p.angular_velocity = vec3("angular_velocity");
    p.radius = read_row<double>(in, value_of("radius"), H5T_NATIVE_DOUBLE, row, n);
    p.id = read_row<std::int64_t>(in, P + "/id/value", H5T_NATIVE_INT64, row, n);
    const auto edges = read_row<double>(in, P + "/box/edges/value", H5T_NATIVE_DOUBLE, row, 3);
    for (int a = 0; a < 3; ++a) p.edges[std::size_t(a)] = edges[std::size_t(a)];
    const auto boundary = in.attr_strings(P + "/box", "boundary");
    if (boundary.size() != 3) data_error(in.where(P + "/box"), "attribute 'boundary' must hold 3 strings");
    for (int a = 0; a < 3; ++a) p.periodic[std::size_t(a)] = boundary[std::size_t(a)] == "periodic";
    p.parameters = ParameterSet::read(in, "/parameters");
    p.provenance = read_provenance(in);
    p.validate(in.name() + " frame " + std::to_string(k));
    return p;
}

}  // namespace sizetopo::io
