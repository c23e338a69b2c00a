// Who sleeps in a deposition's System, and what a sleeper keeps to be woken by: the wake speed of
// a touching sphere and, per sleeper, the contact force it fell asleep with (docs/deposit.md,
// "Paying only for the spheres that move"). System decides when; this holds the state.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "core/vec.hpp"

namespace sizetopo::deposit {

class Sleepers {
public:
    /// A new particle, awake.
    void add();
    /// Per particle: 1 while asleep.
    const std::vector<std::uint8_t>& flags() const { return asleep_; }
    bool asleep(std::size_t k) const { return asleep_[k] != 0; }
    std::size_t count() const { return count_; }

    /// Puts k to sleep; false when it already slept.
    bool fall_asleep(std::uint32_t k);
    /// Wakes the sleepers `which` (each once).
    void wake(const std::vector<std::uint32_t>& which);
    void wake_all();

    /// Scaled speed above which an awake sphere wakes the sleepers it touches.
    void set_wake_speed(double speed) { wake_speed_ = speed; }
    double wake_speed() const { return wake_speed_; }
    /// A sleeper also wakes when the sum of its contact forces differs from the sum when it fell
    /// asleep by more than `fraction` of its capacity m|g| + Σ_c (|F_c| + F_C,c) (weight, the forces
    /// it carried, the pull-off forces of its contacts); infinity: never.
    void set_wake_force(double fraction) { wake_force_ = fraction; }
    bool wakes_by_force() const { return wake_force_ < std::numeric_limits<double>::infinity(); }
    /// The reference of sleeper k for that rule, and the rule itself for its force now.
    void set_reference(std::uint32_t k, const Vec3& force, double capacity);
    bool pushed(std::uint32_t k, const Vec3& force) const;

    /// Each sleeper's reference (ascending particle), for checkpoints, and its restore after the
    /// same spheres are asleep again.
    struct Reference {
        std::uint32_t particle;
        Vec3 force;
        double capacity;
    };
    std::vector<Reference> references() const;
    void restore(const std::vector<Reference>& references);

private:
    std::vector<std::uint8_t> asleep_;
    std::size_t count_ = 0;
    double wake_speed_ = std::numeric_limits<double>::infinity();
    double wake_force_ = std::numeric_limits<double>::infinity();
    std::vector<Vec3> force_;         ///< per particle: Σ pair forces when it fell asleep
    std::vector<double> capacity_;    ///< per particle: the scale of the wake-force test
};

/// The fill damping (Parameters::fill_damping): Cundall's local damping λ on the spheres none of
/// whose contacts formed or broke in the last `window` steps, so that the bed in place stops
/// ringing while an arrival and the spheres it lands on keep the model's own dissipation.
class QuietDamping {
public:
    void set(double lambda, std::uint32_t window) {
        lambda_ = lambda;
        window_ = window;
    }
    bool on() const { return lambda_ > 0.0; }
    void add() { undamped_for_.push_back(0); }
    /// A contact of k formed or broke: k goes undamped for the window.
    void disturbed(std::uint32_t k) { undamped_for_[k] = window_; }
    /// The damping of k in this step (0 while in its window, whose count it advances).
    double lambda_for(std::size_t k) {
        if (undamped_for_[k] == 0) return lambda_;
        --undamped_for_[k];
        return 0.0;
    }
    /// Per particle: steps left before it is damped again (for checkpoints), and its restore.
    const std::vector<std::uint32_t>& undamped_for() const { return undamped_for_; }
    void restore(const std::vector<std::uint32_t>& steps) { undamped_for_ = steps; }

private:
    double lambda_ = 0.0;
    std::uint32_t window_ = 0;
    std::vector<std::uint32_t> undamped_for_;
};

}  // namespace sizetopo::deposit
