// The many-body DEM system of a deposition: particles, the floor, a Verlet list, and a
// deterministic parallel force evaluation. The pair contacts carried across the list's rebuilds
// are in deposit/contact_table.hpp; who sleeps and what wakes a sleeper (Sleepers), and the fill
// damping's windows (QuietDamping), in deposit/sleepers.hpp; this class decides when and
// evaluates what they need.
#pragma once
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/shared_work.hpp"
#include "dem/contact_model.hpp"
#include "dem/integrator.hpp"
#include "dem/parallel.hpp"
#include "dem/particles.hpp"
#include "deposit/contact_table.hpp"
#include "deposit/neighbour_list.hpp"
#include "deposit/sleepers.hpp"

namespace sizetopo::deposit {

/// All quantities in the model's scaled units (dem/units.hpp).
class System {
public:
    /// `skin` of the Verlet list; floor at z = 0 with the model's wall material (or none).
    System(const dem::ContactModel& model, const PeriodicBox& box, double dt, const Vec3& gravity, double skin,
           bool floor)
        : System(model, model, box, dt, gravity, skin, floor) {}
    /// The same with the floor's own contact law (e.g. another normal sub-model) and wall material.
    System(const dem::ContactModel& model, const dem::ContactModel& floor_model, const PeriodicBox& box, double dt,
           const Vec3& gravity, double skin, bool floor);

    /// Appends a sphere (mass from the model's density). The list is rebuilt before the next force
    /// evaluation.
    std::size_t add_particle(const Vec3& x, const Vec3& v, const Vec3& w, double radius);

    /// Evaluates the forces of the current state with Δt = 0 (no spring advances); call once
    /// after the initial particles are placed (and after a restore).
    void start();
    /// A frictionless elastic lid at height z (scaled; infinity: none): a sphere whose top passes
    /// it has its vertical velocity and position mirrored (specular reflection). It bounds the
    /// flight of rebounding spheres, which would otherwise keep the whole bed integrating for
    /// their ~√(2h/g) of flight (tens of ms at U0 = 1 m/s; seed's domain: 80 r_p0 tall).
    void set_lid(double z) { lid_ = z; }
    double lid() const { return lid_; }
    /// Cundall's local damping λ (dem::Integrator::local_damping) on every sphere that touches
    /// something, from the next step on (0: none). Not part of the contact model: the
    /// deposition turns it on only once every sphere has landed (deposition.hpp, settling).
    void set_settling_damping(double lambda) { settling_damping_ = lambda; }
    double settling_damping() const { return settling_damping_; }
    /// The same damping λ, before the settling damping starts, on the spheres touching something
    /// none of whose contacts formed or broke in the last `window` steps: during a fill it removes
    /// the elastic ringing of the bed in place (docs/deposit.md), while an arriving sphere and the
    /// spheres it lands on keep the model's own dissipation through their impact and
    /// rearrangement. 0: none. Steps then go through the awake path, which sees contacts change.
    void set_quiet_damping(double lambda, std::uint32_t window) { quiet_.set(lambda, window); }
    /// Per particle: steps left before it is damped again (for checkpoints), and its restore.
    const std::vector<std::uint32_t>& undamped_for() const { return quiet_.undamped_for(); }
    void restore_undamped_for(const std::vector<std::uint32_t>& steps) { quiet_.restore(steps); }
    /// One velocity-Verlet step: kick–drift, wrap, lid, rebuild if needed, forces, (settling
    /// damping), kick.
    void step();
    /// `count` steps, bit for bit the same as `count` calls of step(), faster: between two steps
    /// each particle's second kick and the next kick–drift are one pass, and the steps between
    /// two rebuilds run in one parallel region.
    void steps(std::size_t count);

    /// Sleeping (docs/deposit.md, "Sleeping"). Puts the spheres `which` to sleep: v = Ω = 0, they
    /// are no longer integrated, and a contact between two sleepers is no longer evaluated (it
    /// keeps its force and history, which two spheres at rest would not change). While any sphere
    /// sleeps, a step works on the awake spheres and the contacts that involve one (serially: the
    /// awake set is the few spheres still aloft or disturbed). A sleeper wakes in the step one of
    /// its contacts with an awake sphere forms or breaks, or an awake sphere touching it is faster
    /// than the wake speed.
    /// A sphere falling asleep has its contacts with other sleepers evaluated at rest (Δt = 0,
    /// v = Ω = 0 at both ends), so the force they keep is a function of positions and histories
    /// alone (which checkpoints keep), and its contact force then is its reference for waking.
    void sleep(const std::vector<std::uint32_t>& which);
    /// Wakes every sleeper (at rest: v = Ω = 0; the contacts between sleepers hold their
    /// at-rest forces until the next step evaluates them).
    void wake_all();
    /// Scaled speed above which an awake sphere wakes the sleepers it touches.
    void set_wake_speed(double speed) { sleepers_.set_wake_speed(speed); }
    /// A sleeper also wakes when the sum of its contact forces differs from the sum when it fell
    /// asleep by more than `fraction` of its capacity m|g| + Σ_c (|F_c| + F_C,c) (weight, the
    /// forces it carried, the pull-off forces of its contacts).
    void set_wake_force(double fraction) { sleepers_.set_wake_force(fraction); }
    /// The reference of each sleeper for that test (for checkpoints), and its restore, after
    /// sleep() of the same spheres.
    using SleepReference = Sleepers::Reference;
    std::vector<SleepReference> sleep_references() const { return sleepers_.references(); }
    void restore_sleep_references(const std::vector<SleepReference>& references) { sleepers_.restore(references); }
    /// The awake spheres, ascending.
    const std::vector<std::uint32_t>& awake() {
        if (awake_stale_) update_awake();
        return awake_;
    }
    std::size_t awake_count() const { return particles_.size() - sleepers_.count(); }
    /// Σ over the steps of the spheres integrated (in this process).
    std::int64_t particle_steps() const { return particle_steps_; }
    /// Per particle: 1 when a chain of touching contacts joins it to the floor (the bed), 0 for
    /// spheres aloft, alone or stuck together in flight.
    std::vector<std::uint8_t> grounded() const;
    /// Per particle: 1 for the particles marked in `seeds` and those at most `hops` touching
    /// contacts away from one (hops < 0: any number).
    std::vector<std::uint8_t> within_hops(std::vector<std::uint8_t> seeds, int hops) const;
    /// Per particle: 1 while asleep.
    const std::vector<std::uint8_t>& asleep() const { return sleepers_.flags(); }
    std::size_t sleeping() const { return sleepers_.count(); }

    /// Touching contacts (pairs and floor), for checkpoints; restore() puts them back (after the
    /// particles are restored and before start()).
    std::vector<StoredContact> stored_contacts() const;
    void restore_contacts(const std::vector<StoredContact>& contacts);

    /// Result of evaluating every contact at the current state without advancing any spring
    /// (Δt = 0, on copies of the histories): for output.
    struct ContactReport {
        std::uint32_t i, j;  ///< j == UINT32_MAX: the floor
        dem::ContactResult result;
    };
    std::vector<ContactReport> report_contacts() const;

    dem::Particles& particles() { return particles_; }
    const dem::Particles& particles() const { return particles_; }
    const dem::ContactModel& model() const { return model_; }
    const dem::ContactModel& floor_model() const { return floor_model_; }
    const PeriodicBox& box() const { return box_; }
    double dt() const { return integrator_.dt(); }
    const Vec3& gravity() const { return integrator_.gravity(); }
    const VerletList& list() const { return list_; }

    /// Touching contacts (pairs with δ > −δ_rupture after formation, i.e. including necks) and
    /// floor contacts, as of the last force evaluation.
    std::size_t pair_contacts() const;
    std::size_t floor_contacts() const;
    /// Verlet-list builds and rebuilds since this System was made (in this process: a resumed
    /// run counts from its resume).
    std::size_t list_builds() const { return list_.builds(); }
    /// Per particle: number of touching contacts (pairs and floor) at the last evaluation.
    const std::vector<std::uint16_t>& contact_count() const { return contact_count_; }
    /// Σ ½ m v² + ½ I Ω², summed in index order.
    double kinetic_energy() const;
    /// max_i |v_i|.
    double max_speed() const;

private:
    void rebuild();
    /// Forces and torques of the current state with Δt = 0 (no spring advances).
    void evaluate_forces();
    /// Inside a parallel region: plans a force evaluation's two passes (contact_work_ and
    /// particle_work_) for its team, keeping the shares they learnt in earlier calls.
    void plan_passes();
    /// The forces and second kicks of up to `count` steps whose kick–drift (and rebuild) is done,
    /// each but the last fused with the next step's kick–drift. Returns how many steps were
    /// finished: fewer than `count` when a sphere moved far enough to need a rebuild.
    std::size_t finish_steps(std::size_t count);
    /// Particle k's force and torque from its contacts in partner order and the floor, and its
    /// contact count (pass 2 of a step, or of evaluate_forces).
    void sum_particle(std::size_t k, const std::vector<Vec3>& v, const std::vector<Vec3>& w, double dt);
    /// The rest of a step for particle k after its sum: settling damping (if on) and the second
    /// kick; with `next`, also the next step's kick–drift and place(), whose answer it returns.
    bool finish_particle(std::size_t k, bool next);
    /// The velocities the contacts see (the half-step ones, or with synchronized_history the
    /// full-step estimates, sleepers at rest) and the batch of the pair table over them.
    struct ContactState {
        dem::PairBatch batch;
        const std::vector<Vec3>* v;
        const std::vector<Vec3>* w;
    };
    ContactState contact_state();
    /// Particle k's kick–drift, wrap and lid (pass 1 of a step); true when it has moved far enough
    /// since the last build to need a rebuild (tested only when `checkable`).
    bool advance(std::size_t k, bool checkable);
    /// After a drift: particle k's wrap and lid, and (when `checkable`) whether it moved far.
    bool place(std::size_t k, bool checkable);
    /// Evaluates at rest (Δt = 0) the contacts of the spheres `group` with sleepers (only the
    /// touching ones with `touching_only`), each contact once; the group's spheres are still
    /// flagged asleep (sleep() and the wake-up in step_awake() both need it).
    void evaluate_at_rest_with_sleepers(const std::vector<std::uint32_t>& group, const dem::PairBatch& batch,
                                        bool touching_only);
    /// A step while some spheres sleep: the awake ones and the contacts involving one.
    void step_awake();
    /// The awake spheres and the contacts involving one, after a rebuild or a change of who sleeps.
    void update_awake();

    dem::ContactModel model_;
    dem::ContactModel floor_model_;
    PeriodicBox box_;
    dem::Integrator integrator_;
    double skin_;
    bool floor_;
    dem::Wall floor_wall_;
    dem::Particles particles_;
    std::vector<dem::PairCoefficients> floor_coefficients_;
    std::vector<dem::ContactHistory> floor_history_;
    VerletList list_;
    // The list's candidate pairs with their coefficients, histories and last results, and each
    // particle's contacts in partner order.
    ContactTable contacts_;
    std::size_t steps_since_build_ = 0;  ///< the partial rebuild's estimate of the next interval
    SharedWork contact_work_, particle_work_;  ///< the step's two passes, shared by the team
    bool list_stale_ = true;
    double lid_ = std::numeric_limits<double>::infinity();
    double settling_damping_ = 0.0;
    QuietDamping quiet_;
    std::vector<std::uint16_t> contact_count_;
    std::vector<Vec3> sync_v_, sync_w_;
    // Sleeping: who sleeps and their wake references; the awake particles (ascending) and the runs
    // [first, second) of table indices whose contacts have an awake end, valid while !awake_stale_.
    Sleepers sleepers_;
    std::vector<std::uint32_t> awake_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> awake_runs_;
    std::vector<double> touching_before_;  ///< step_awake's scratch: touching of the runs before the step
    bool awake_stale_ = true;
    std::int64_t particle_steps_ = 0;
};

}  // namespace sizetopo::deposit
