// Sleeper bookkeeping (sleepers.hpp).
#include "deposit/sleepers.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace sizetopo::deposit {

void Sleepers::add() {
    asleep_.push_back(0);
    force_.push_back(Vec3::Zero());
    capacity_.push_back(0.0);
}

bool Sleepers::fall_asleep(std::uint32_t k) {
    if (k >= asleep_.size()) internal_error("sleep: particle " + std::to_string(k) + " out of range");
    if (asleep_[k]) return false;
    asleep_[k] = 1;
    ++count_;
    return true;
}

void Sleepers::wake(const std::vector<std::uint32_t>& which) {
    for (const std::uint32_t k : which)
        if (asleep_[k]) asleep_[k] = 0, --count_;
}

void Sleepers::wake_all() {
    std::fill(asleep_.begin(), asleep_.end(), 0);
    count_ = 0;
}

void Sleepers::set_reference(std::uint32_t k, const Vec3& force, double capacity) {
    force_[k] = force;
    capacity_[k] = capacity;
}

bool Sleepers::pushed(std::uint32_t k, const Vec3& force) const {
    return (force - force_[k]).norm() > wake_force_ * capacity_[k];
}

std::vector<Sleepers::Reference> Sleepers::references() const {
    std::vector<Reference> out;
    for (std::size_t k = 0; k < asleep_.size(); ++k)
        if (asleep_[k]) out.push_back({std::uint32_t(k), force_[k], capacity_[k]});
    return out;
}

void Sleepers::restore(const std::vector<Reference>& references) {
    for (const auto& r : references) {
        if (r.particle >= asleep_.size() || !asleep_[r.particle])
            internal_error("restore_sleep_references: particle " + std::to_string(r.particle) + " is not asleep");
        set_reference(r.particle, r.force, r.capacity);
    }
}

}  // namespace sizetopo::deposit
