// Neighbour search for the deposition: a cell list builds a Verlet list of candidate pairs
// (i < j) within r_i + r_j + skin, with the minimum image in x and y (periodic footprint).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace sizetopo::deposit {

/// The footprint: periodic in x and y with edges lx, ly; open in z (floor at z = 0).
struct PeriodicBox {
    double lx = 1, ly = 1;

    /// x_j − x_i under the minimum-image convention in x and y, for positions less than 1.5 edges
    /// apart along x and y (always true of wrapped positions): one compare per axis instead of a
    /// division and a rounding, in the innermost loop of every step.
    Vec3 separation(const Vec3& xi, const Vec3& xj) const {
        Vec3 d = xj - xi;
        if (d.x() > 0.5 * lx) d.x() -= lx; else if (d.x() < -0.5 * lx) d.x() += lx;
        if (d.y() > 0.5 * ly) d.y() -= ly; else if (d.y() < -0.5 * ly) d.y() += ly;
        return d;
    }
    /// Maps x and y into [0, lx) × [0, ly). Done every step, so positions never depend on when
    /// the list was rebuilt (a condition of bitwise resume identity).
    void wrap(Vec3& x) const {
        if (x.x() < 0.0) x.x() += lx; else if (x.x() >= lx) x.x() -= lx;
        if (x.y() < 0.0) x.y() += ly; else if (x.y() >= ly) x.y() -= ly;
        if (x.x() >= lx) x.x() = 0.0;  // −tiny + lx rounds to lx
        if (x.y() >= ly) x.y() = 0.0;
    }
};

/// A Verlet list: every pair i < j closer than r_i + r_j + skin when built, sorted by (i, j).
/// It stays valid until some particle has moved more than skin/2 since the build (then no pair
/// outside the list can have come into contact).
class VerletList {
public:
    /// Builds the list from scratch with a cell list of cell size ≥ 2 r_max + skin. Deterministic:
    /// the result does not depend on the number of threads.
    void build(const PeriodicBox& box, const std::vector<Vec3>& position, const std::vector<double>& radius,
               double skin);
    /// True when some particle has moved more than skin/2 since the last build (or the particle
    /// count changed).
    bool needs_rebuild(const PeriodicBox& box, const std::vector<Vec3>& position) const;

    struct Pair { std::uint32_t i, j; };
    const std::vector<Pair>& pairs() const { return pairs_; }
    double skin() const { return skin_; }
    std::size_t builds() const { return builds_; }

private:
    std::vector<Pair> pairs_;
    std::vector<Vec3> reference_;  ///< positions at the last build
    double skin_ = 0;
    std::size_t builds_ = 0;
};

}  // namespace sizetopo::deposit
