// The trajectory of a deposition: its state every K steps as frames of io/trajectory_file, and what a
// checkpoint records of it so that a resumed run continues the same file.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "io/trajectory_file.hpp"

namespace sizetopo::deposit {

class Deposition;

/// A trajectory in progress, as a checkpoint stores it: the kept temporary holds `frames` frames,
/// the last at `last_step`.
struct TrajectoryRecord {
    std::string target, temporary;
    std::int64_t every = 0, frames = 0, last_step = -1;
};

class Trajectory {
public:
    /// A new trajectory of `run` into `target`, a frame at every step that is a multiple of `every`.
    Trajectory(const std::string& target, std::int64_t every, const Deposition& run);
    /// Continues the trajectory of a checkpoint from its kept temporary (io::TrajectoryWriter::adopt).
    Trajectory(const TrajectoryRecord& record, const Deposition& run);

    std::int64_t every() const { return every_; }
    bool due(std::int64_t step) const { return step % every_ == 0; }
    /// Appends the current state, unless it already is the last frame or no sphere is present yet.
    void record(const Deposition& run);
    /// Where the trajectory stands (for a checkpoint); its frames are on disk.
    TrajectoryRecord state() const;
    std::int64_t frames() const { return writer_->frames(); }
    const std::string& target() const { return writer_->target(); }
    /// Renames it into place with `parameters` and `provenance`, and writes the XDMF sidecar.
    void commit(const io::ParameterSet& parameters, const io::Provenance& provenance) { writer_->commit(parameters, provenance); }
    /// Leaves the temporary for --resume (an interrupted run whose checkpoint records it).
    void keep() { writer_->keep(); }

private:
    std::unique_ptr<io::TrajectoryWriter> writer_;
    std::int64_t every_ = 1;
};

/// The trajectory options of `deposit`.
struct TrajectoryOptions {
    std::string path;            ///< --trajectory ("": none)
    std::int64_t every = 10000;  ///< --trajectory-every, steps
    double interval = 0;         ///< --trajectory-interval, s (rounded to whole steps)
    bool every_given = false, interval_given = false;
    bool drop = false;           ///< --no-trajectory: with --resume, drop the checkpoint's trajectory
};
/// Refuses options that cannot work (usage errors), before any expensive work: stdout, the
/// output's own file or XDMF sidecar, a device, an unwritable directory, options without a file.
void check_trajectory_options(const TrajectoryOptions& options, const std::string& output, bool resuming);
/// The run's trajectory: the resumed checkpoint's, continued (unless dropped, or --trajectory names
/// another file: then a new one starts at the resumed step, with a warning); a new one when a path
/// is given; none otherwise.
std::unique_ptr<Trajectory> open_trajectory(const Deposition& run, const TrajectoryOptions& options);

/// The layout of `run`'s trajectory: capacity N, the box's periodicity, the observables
/// kinetic_energy (J), contacts and bed_height (m).
io::TrajectoryLayout trajectory_layout(const Deposition& run);
/// The current state in SI, converted exactly as Deposition::packing() converts it.
io::TrajectoryFrame trajectory_frame(const Deposition& run);

}  // namespace sizetopo::deposit
