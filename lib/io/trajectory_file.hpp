// Trajectories: H5MD 1.1 time series of a set of spheres that grows from frame to frame, written
// frame by frame to a temporary on disk and renamed into place when complete, with an XDMF
// temporal collection beside it (docs/formats.md, "trajectory.h5").
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/vec.hpp"
#include "io/h5_stream.hpp"
#include "io/packing.hpp"

namespace sizetopo::io {

/// What a trajectory holds besides the particles: its capacity (the largest particle count, the
/// second axis of every per-particle `value`), the box's periodicity, and scalar observables
/// sampled with each frame (name, unit).
struct TrajectoryLayout {
    std::size_t capacity = 0;
    std::array<bool, 3> periodic{true, true, false};
    std::vector<std::pair<std::string, std::string>> observables;
};

/// One frame in SI. Particles are rows 0..count-1 (their ids); the count may grow between frames.
struct TrajectoryFrame {
    std::int64_t step = 0;
    double time = 0;                  ///< s
    std::array<double, 3> edges{};    ///< m
    std::vector<Vec3> position;       ///< m
    std::vector<double> radius;       ///< m
    std::vector<Vec3> velocity;       ///< m/s
    std::vector<Vec3> angular_velocity;  ///< rad/s
    std::vector<double> observables;  ///< in the layout's order and units
};

/// Writes a trajectory to TARGET.tmp.PID, one frame at a time (each flushed to disk), and on
/// commit() adds parameters and provenance, renames it to TARGET and writes TARGET.xmf. Memory does
/// not grow with the number of frames. The destructor removes the temporary unless it was
/// committed or kept.
class TrajectoryWriter {
public:
    /// A new trajectory. I/O error naming the target when the temporary cannot be created.
    TrajectoryWriter(const std::string& target, const TrajectoryLayout& layout);
    /// Adopts the temporary `kept` of an interrupted run: checks that it is a trajectory of this
    /// layout whose frame `frames − 1` is at step `last_step`, drops any later frames, and moves it
    /// to TARGET.tmp.PID of this process. Bad-data errors name the file; I/O error when missing.
    static std::unique_ptr<TrajectoryWriter> adopt(const std::string& target, const std::string& kept,
                                                   const TrajectoryLayout& layout, std::int64_t frames,
                                                   std::int64_t last_step);
    TrajectoryWriter(const TrajectoryWriter&) = delete;
    TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;
    ~TrajectoryWriter();

    /// Appends a frame (its particle count ≤ capacity; steps increasing).
    void append(const TrajectoryFrame& frame);
    std::int64_t frames() const { return frames_; }
    /// Step of the last frame written (−1 before the first).
    std::int64_t last_step() const { return last_step_; }
    const std::string& target() const { return target_; }
    const std::string& temporary() const { return temporary_; }
    /// Writes `parameters` and `provenance`, closes, renames into place, writes the XDMF sidecar.
    void commit(const ParameterSet& parameters, const Provenance& provenance);
    /// Closes and leaves the temporary for a later adopt() (an interrupted run with a checkpoint).
    void keep();

private:
    TrajectoryWriter() = default;
    void create_layout();
    std::string target_, temporary_;
    TrajectoryLayout layout_;
    std::unique_ptr<H5Stream> file_;
    std::int64_t frames_ = 0, last_step_ = -1;
    bool done_ = false;
};

/// The time axis of a trajectory file: per frame its step, time (s) and particle count.
struct TrajectoryIndex {
    std::vector<std::int64_t> step, count;
    std::vector<double> time;
    std::size_t capacity = 0;
    std::size_t frames() const { return step.size(); }
};
TrajectoryIndex read_trajectory_index(const H5In& in);
/// Frame k (−1: the last) as a packing: positions, radii, velocities, angular velocities, ids
/// and the frame's box; `parameters` and `provenance` are the file's.
Packing read_trajectory_frame(const H5In& in, std::int64_t k);

}  // namespace sizetopo::io
