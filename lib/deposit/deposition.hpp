// The deposition driver: insertion onto a growing bed, stepping, rest detection, observables,
// checkpoints, and conversion of the final state to a packing (SI).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/rng.hpp"
#include "dem/time_step.hpp"
#include "dem/units.hpp"
#include "deposit/bulk_measure.hpp"
#include "deposit/flight.hpp"
#include "deposit/parameters.hpp"
#include "deposit/system.hpp"
#include "deposit/trajectory.hpp"
#include "io/packing.hpp"

namespace sizetopo::deposit {

/// How a run is driven (not physics: never changes the result).
struct RunControl {
    ProgressMode progress = ProgressMode::none;
    std::string checkpoint;           ///< path of the checkpoint file ("" : none)
    std::int64_t checkpoint_every = 0;  ///< steps between checkpoints (0: never)
    double checkpoint_wall = 0;       ///< wall seconds between checkpoints (0: never)
    bool cooperative_signals = false; ///< poll signals::interrupted(), checkpoint and stop
    /// Stop (as if interrupted, writing a checkpoint) after this step; for tests of resume.
    std::int64_t stop_after_step = -1;
    /// Receives a frame at the start, at every step that is a multiple of its interval and at the
    /// end (not when interrupted); checkpoints record where it stands.
    Trajectory* trajectory = nullptr;
};

enum class StopReason { rest, steps, time_limit, wall_limit, interrupted };
const char* to_string(StopReason);

/// Contacts of `system` at a sliding, twisting or rolling limit now: those whose slots report
/// it (dem::ContactResult::at_limit, within 0.1 %), the floor's by the floor's law. The network
/// settling gate waits for none.
std::size_t contacts_at_limit(const System& system);

class Deposition {
public:
    /// A new deposition: draws the N radii (stream 1) and prepares the insertion (stream 2).
    explicit Deposition(const Parameters& p);
    /// Continues `packing` for `steps` steps without insertion (contacts re-form from positions;
    /// stored JKR necks are not in packing.h5 and are lost). Parameters come from the packing's
    /// record when it has one, else from `p` with r_p0 = the mean radius.
    Deposition(const io::Packing& packing, const Parameters& p, std::int64_t steps);
    /// Restores a checkpoint written by write_checkpoint (bad-data errors name the file).
    static std::unique_ptr<Deposition> resume(const std::string& checkpoint_path);

    /// Runs until rest, a limit, or an interruption. Returns why it stopped.
    StopReason run(const RunControl& control);
    /// Writes everything that determines the future, atomically, and where `trajectory` stands.
    void write_checkpoint(const std::string& path, const TrajectoryRecord* trajectory = nullptr) const;
    /// The trajectory recorded in the checkpoint this run was resumed from, if any.
    const std::optional<TrajectoryRecord>& resumed_trajectory() const { return resumed_trajectory_; }

    /// The final state in SI, with contacts, parameters and observables.
    io::Packing packing() const;
    /// The one-paragraph summary for stderr.
    std::string summary() const;
    BulkMeasure bulk() const;
    /// Every sphere released so far, in release order: those in the system, then those still
    /// falling in closed form (at the current step).
    struct SphereState {
        std::vector<Vec3> position, velocity, angular_velocity;
        std::vector<double> radius;
    };
    SphereState spheres() const;
    /// Work done: Σ over the steps of the spheres integrated, of the spheres released (what a
    /// code integrating everything would integrate), and the steps skipped with nothing awake.
    std::int64_t particle_steps() const { return particle_steps_ + system_->particle_steps(); }
    std::int64_t released_particle_steps() const { return released_particle_steps_; }
    std::int64_t skipped_steps() const { return skipped_steps_; }

    const Parameters& parameters() const { return params_; }
    const dem::TimeStep& time_step() const { return time_step_; }
    const System& system() const { return *system_; }
    const dem::ScaledUnits& units() const { return units_; }
    std::int64_t step() const { return step_; }
    double time_si() const { return time_ * units_.time(); }
    std::int64_t inserted() const { return inserted_; }
    bool at_rest() const { return rest_time_ >= 0; }
    /// Simulated time when the settling damping started, s (−1: not started).
    double settling_start_si() const { return settling_start_ >= 0 ? settling_start_ * units_.time() : -1.0; }
    /// Simulated time from the last insertion to rest, s (−1 when not at rest).
    double relaxation_time_si() const;
    /// The stability bound on dt (min(T_R, τ_C)/5 of the smallest pair), s.
    double stability_bound_si() const { return stability_bound_ * units_.time(); }

private:
    Deposition() = default;
    void setup(const Parameters& p);
    void try_insert();
    void sample_and_check_rest();
    /// Everything inserted and every sphere touching something (a contact, a neck or the floor).
    bool landed() const;
    /// Parameters::sleeping: at a check, puts to sleep the spheres of the bed that have been
    /// quiet for rest_checks checks with everything within sleep_hops contacts of them.
    void put_quiet_bed_to_sleep();
    /// Settling damping (Parameters::settling_damping) acts in the next step: it has started
    /// (sample_and_check_rest) and, with the "network" gate, everything is still landed.
    bool settling() const;
    /// The first step after the current one at which run() has something to do between two
    /// steps: a check, a frame, a checkpoint, a limit, an insertion, the network gate's damping,
    /// and (unless `idle`) progress with the signal and wall-clock tests every 64 steps. When
    /// idle (nothing awake), also the steps at which a falling sphere is due to join.
    std::int64_t next_due_step(const RunControl& control, bool idle) const;
    /// The first step s > the current one with double(s)·Δt ≥ t (scaled; a far step when t is
    /// not finite).
    std::int64_t first_step_at(double t) const;
    /// Spheres in closed-form flight whose bottom would come within the Verlet reach of the bed
    /// (the column heights) or of an awake sphere within the next `horizon` steps join the
    /// system now, with every sphere released before them (so indices stay in release order).
    void admit_falling();
    /// The step at which admit_falling() takes falling sphere s when nothing is awake.
    std::int64_t admission_step(const FallingSphere& s) const;
    static constexpr std::int64_t admission_horizon = 64;
    /// contacts_at_limit() of this deposition's system.
    std::size_t slipping_contacts() const;

    Parameters params_;
    dem::ScaledUnits units_;
    std::unique_ptr<dem::ContactModel> model_;
    std::unique_ptr<dem::ContactModel> floor_model_;  ///< the floor's law (Parameters::floor_normal)
    std::unique_ptr<System> system_;
    /// Released spheres not yet in the system (Parameters::sleeping: closed-form flight; off:
    /// they join at release) and the column heights of the spheres at rest.
    Flights falling_;
    ColumnHeights columns_;
    bool closed_form_ = false;
    bool fill_over_ = false;  ///< every sphere released and the last one reached the bed
    std::int64_t particle_steps_ = 0;           ///< of earlier segments (resume)
    std::int64_t released_particle_steps_ = 0;
    std::int64_t skipped_steps_ = 0;
    dem::TimeStep time_step_;
    double stability_bound_ = 0;
    std::vector<double> radii_;          ///< all N radii (scaled), drawn up front
    Rng insertion_rng_;
    double insertion_interval_ = 0;      ///< scaled time between insertions
    double mean_mass_ = 0;               ///< scaled
    std::int64_t inserted_ = 0;
    std::int64_t step_ = 0;
    std::int64_t step_limit_ = 0;        ///< absolute step at which a --steps run ends
    bool continue_mode_ = false;         ///< --from: no insertion, stop after the steps
    double time_ = 0;                    ///< scaled
    double last_insertion_time_ = 0;
    int rest_passes_ = 0;
    double rest_time_ = -1;              ///< scaled time when rest was reached
    double settling_start_ = -1;         ///< scaled time when settling started (−1: not yet)
    int elastic_checks_ = 0;             ///< consecutive checks with a fixed, elastic network
    std::vector<std::uint16_t> quiet_checks_;  ///< per sphere: consecutive checks in the bed below the rest speed
    double elapsed_wall_ = 0;            ///< wall seconds of previous segments (resume)
    std::vector<double> obs_time_, obs_kinetic_, obs_inserted_, obs_contacts_, obs_asleep_, obs_bed_;
    StopReason stop_ = StopReason::steps;
    std::optional<TrajectoryRecord> resumed_trajectory_;
};

}  // namespace sizetopo::deposit
