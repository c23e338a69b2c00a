// Trajectories of a deposition: frame count and times, the last frame equal to the packing, the
// XDMF sidecar, resume after an interruption (and after a crash that left later frames) ending
// with the same frames as an uninterrupted run, and clear errors for a missing or foreign file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "deposit/deposition.hpp"
#include "deposit/trajectory.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/trajectory_file.hpp"
#include "small_deposition.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

namespace {
/// The CI deposition of test_deposition.cpp with the default rest checks and bulk margin, stopped
/// by a step limit.
Parameters small(std::int64_t n) {
    Parameters p = fixtures::small_adhesive(n, 8);
    p.rest_checks = Parameters{}.rest_checks;
    p.bulk_margin = Parameters{}.bulk_margin;
    p.max_steps = 6100;  // not a multiple of the frame interval: the last frame is the final step
    return p;
}
std::string temp(const std::string& name) { return testing::TempDir() + name; }

void remove_outputs(const std::string& h5) {
    std::remove(h5.c_str());
    std::remove(io::replace_extension(h5, ".xmf").c_str());
}

/// Runs `d` (new or resumed) to its end with trajectory `t`, then commits the trajectory.
void finish_with_trajectory(Deposition& d, Trajectory& t) {
    RunControl control;
    control.trajectory = &t;
    d.run(control);
    t.commit(d.packing().parameters, io::Provenance());
}

/// Runs `p` to its end with a trajectory every `every` steps into `target` and commits it.
void run_with_trajectory(const Parameters& p, const std::string& target, std::int64_t every) {
    Deposition d(p);
    Trajectory t(target, every, d);
    finish_with_trajectory(d, t);
}

/// Runs `d` with trajectory `t`, checkpointing to `checkpoint`, until it is interrupted after
/// step `stop`, and keeps `t`'s temporary file as a killed run would leave it.
StopReason run_until_interrupted(Deposition& d, Trajectory& t, const std::string& checkpoint, std::int64_t stop) {
    RunControl control;
    control.trajectory = &t;
    control.checkpoint = checkpoint;
    control.stop_after_step = stop;
    const StopReason reason = d.run(control);
    t.keep();
    return reason;
}

/// Every frame of two trajectories equal, bit for bit.
void expect_same_frames(const std::string& a, const std::string& b) {
    const auto ia = io::H5In::open(a), ib = io::H5In::open(b);
    const auto xa = io::read_trajectory_index(ia), xb = io::read_trajectory_index(ib);
    ASSERT_EQ(xa.step, xb.step);
    ASSERT_EQ(xa.count, xb.count);
    ASSERT_EQ(xa.time, xb.time);
    for (std::int64_t k = 0; k < std::int64_t(xa.frames()); ++k) {
        const auto fa = io::read_trajectory_frame(ia, k), fb = io::read_trajectory_frame(ib, k);
        EXPECT_EQ(fa.position, fb.position) << "frame " << k;
        EXPECT_EQ(fa.velocity, fb.velocity) << "frame " << k;
        EXPECT_EQ(fa.angular_velocity, fb.angular_velocity) << "frame " << k;
        EXPECT_EQ(fa.radius, fb.radius) << "frame " << k;
        EXPECT_EQ(fa.edges, fb.edges) << "frame " << k;
    }
}
}  // namespace

TEST(Trajectory, FramesAtTheIntervalAndTheLastFrameIsThePacking) {
    const auto p = small(20);
    const std::string target = temp("trajectory_frames.h5");
    Deposition d(p);
    Trajectory t(target, 500, d);
    RunControl control;
    control.trajectory = &t;
    d.run(control);
    const auto packing = d.packing();
    t.commit(packing.parameters, io::Provenance());
    EXPECT_FALSE(std::filesystem::exists(t.state().temporary));

    const auto in = io::H5In::open(target);
    const auto index = io::read_trajectory_index(in);
    // Steps 500, 1000, ..., 6000 and the final 6100 (step 0 has no sphere yet, so no frame).
    ASSERT_EQ(index.frames(), 13u);
    for (std::size_t k = 0; k + 1 < index.frames(); ++k) {
        EXPECT_EQ(index.step[k], std::int64_t(500 * (k + 1)));
        EXPECT_LT(index.time[k], index.time[k + 1]);
        EXPECT_LE(index.count[k], index.count[k + 1]);
    }
    EXPECT_EQ(index.step.back(), 6100);
    EXPECT_DOUBLE_EQ(index.time.back(), d.time_si());
    EXPECT_EQ(index.capacity, 20u);
    EXPECT_EQ(index.count.back(), 20);

    const auto last = io::read_trajectory_frame(in, -1);
    EXPECT_EQ(last.position, packing.position);
    EXPECT_EQ(last.radius, packing.radius);
    EXPECT_EQ(last.velocity, packing.velocity);
    EXPECT_EQ(last.angular_velocity, packing.angular_velocity);
    EXPECT_EQ(last.id, packing.id);
    EXPECT_EQ(last.edges, packing.edges);
    EXPECT_EQ(last.parameters.number("n"), packing.parameters.number("n"));
    // An earlier frame holds only the spheres inserted by then.
    EXPECT_EQ(io::read_trajectory_frame(in, 0).size(), std::size_t(index.count[0]));

    // The sidecar: one grid per frame, each selecting its frame's particles.
    std::ifstream xmf(io::replace_extension(target, ".xmf"));
    std::stringstream text;
    text << xmf.rdbuf();
    const std::string x = text.str();
    std::size_t grids = 0;
    for (std::size_t at = x.find("<Grid Name=\"frame_"); at != std::string::npos; at = x.find("<Grid Name=\"frame_", at + 1)) ++grids;
    EXPECT_EQ(grids, 13u);
    EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(x.find("NumberOfElements=\"20\""), std::string::npos);
    EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
    remove_outputs(target);
}

TEST(Trajectory, InterruptedThenResumedHasTheSameFrames) {
    const auto p = small(30);
    const std::string whole = temp("trajectory_whole.h5"), cut = temp("trajectory_cut.h5");
    const std::string checkpoint = temp("trajectory_cut.ckpt.h5");
    run_with_trajectory(p, whole, 400);

    TrajectoryRecord record;
    {
        Deposition first(p);
        Trajectory t(cut, 400, first);
        ASSERT_EQ(run_until_interrupted(first, t, checkpoint, 2345), StopReason::interrupted);
        record = t.state();
    }
    ASSERT_TRUE(std::filesystem::exists(record.temporary));
    EXPECT_FALSE(std::filesystem::exists(cut));
    auto resumed = Deposition::resume(checkpoint);
    ASSERT_TRUE(resumed->resumed_trajectory());
    EXPECT_EQ(resumed->resumed_trajectory()->frames, 5);  // steps 400 ... 2000
    EXPECT_EQ(resumed->resumed_trajectory()->last_step, 2000);
    Trajectory t(*resumed->resumed_trajectory(), *resumed);
    finish_with_trajectory(*resumed, t);
    expect_same_frames(whole, cut);
    remove_outputs(whole);
    remove_outputs(cut);
    std::remove(checkpoint.c_str());
}

TEST(Trajectory, FramesWrittenAfterTheCheckpointAreDroppedOnResume) {
    // A run killed after its last checkpoint leaves a temporary with more frames than the
    // checkpoint counts; resuming from that checkpoint must drop them, not repeat them.
    const auto p = small(30);
    const std::string whole = temp("trajectory_whole2.h5"), cut = temp("trajectory_crash.h5");
    const std::string early = temp("trajectory_early.ckpt.h5"), late = temp("trajectory_late.ckpt.h5");
    run_with_trajectory(p, whole, 300);
    {
        Deposition first(p);
        Trajectory t(cut, 300, first);
        ASSERT_EQ(run_until_interrupted(first, t, early, 2000), StopReason::interrupted);
    }
    {
        auto again = Deposition::resume(early);
        Trajectory t(*again->resumed_trajectory(), *again);
        // frames 2100 ... 3300 go to the temporary
        ASSERT_EQ(run_until_interrupted(*again, t, late, 3500), StopReason::interrupted);
        EXPECT_EQ(t.frames(), 11);
    }
    auto resumed = Deposition::resume(early);  // the older checkpoint: 6 frames
    EXPECT_EQ(resumed->resumed_trajectory()->frames, 6);
    Trajectory t(*resumed->resumed_trajectory(), *resumed);
    EXPECT_EQ(t.frames(), 6);
    finish_with_trajectory(*resumed, t);
    expect_same_frames(whole, cut);
    remove_outputs(whole);
    remove_outputs(cut);
    std::remove(early.c_str());
    std::remove(late.c_str());
}

TEST(Trajectory, AdoptingAMissingOrForeignFileIsAClearError) {
    const auto p = small(5);
    Deposition d(p);
    TrajectoryRecord record{temp("trajectory_missing.h5"), temp("trajectory_missing.h5.tmp.1"), 100, 0, -1};
    try {
        Trajectory t(record, d);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::io);
        EXPECT_NE(std::string(e.what()).find("trajectory_missing.h5.tmp.1"), std::string::npos);
    }
    // A packing is an HDF5 file but not a trajectory; it must be left untouched.
    const std::string foreign = temp("trajectory_foreign.h5");
    io::Packing packing;
    packing.edges = {1e-4, 1e-4, 1e-4};
    packing.position = {Vec3(5e-5, 5e-5, 1e-5)};
    packing.radius = {1e-5};
    io::write_packing(packing, foreign, io::Provenance());
    record.temporary = foreign;
    try {
        Trajectory t(record, d);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("not a sizetopo trajectory"), std::string::npos);
    }
    EXPECT_TRUE(std::filesystem::exists(foreign));
    remove_outputs(foreign);
}

TEST(Trajectory, UnfinishedTrajectoryLeavesNoFile) {
    const auto p = small(5);
    const std::string target = temp("trajectory_abandoned.h5");
    std::string temporary;
    {
        Deposition d(p);
        Trajectory t(target, 100, d);
        RunControl control;
        control.trajectory = &t;
        control.stop_after_step = 700;
        d.run(control);
        temporary = t.state().temporary;
        EXPECT_TRUE(std::filesystem::exists(temporary));
    }  // neither committed nor kept: an error path
    EXPECT_FALSE(std::filesystem::exists(temporary));
    EXPECT_FALSE(std::filesystem::exists(target));
}
