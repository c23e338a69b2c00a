// Neighbour search for the deposition: a cell list builds a Verlet list of candidate pairs
// (i < j) within r_i + r_j + skin, with the minimum image in x and y (periodic footprint).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "dem/periodic_box.hpp"

namespace sizetopo::deposit {

using dem::PeriodicBox;

/// A Verlet list: every pair i < j closer than r_i + r_j + skin when built, sorted by (i, j).
/// It stays valid until some particle has moved more than skin/2 since the build (then no pair
/// outside the list can have come into contact).
class VerletList {
public:
    /// Builds the list from scratch with a cell list of cell size ≥ 2 r_max + skin. Deterministic:
    /// the result does not depend on the number of threads.
    void build(const PeriodicBox& box, const std::vector<Vec3>& position, const std::vector<double>& radius,
               double skin);
    /// A valid list again, searching only around the particles that moved more than keep_within
    /// since their reference position (and those added since the last build): the others keep
    /// their references and their pairs with each other, and every pair is decided at the
    /// references of its two particles, so the displacement test stays the rebuild criterion.
    /// O(N) for the cell list plus the search around the moved, instead of around all (sleepers
    /// do not move; in a fill most of the bed creeps while the falling spheres trigger the
    /// rebuilds). Needs a previous build.
    /// With `velocity`, a particle that at its speed would be keep_within from its reference
    /// `horizon` later is searched too (the time since the last build is the caller's estimate of
    /// the next interval): all the falling spheres then get new references together, so the next
    /// rebuild waits for them to fall skin/2, not for the one that was kept.
    void rebuild_around(const PeriodicBox& box, const std::vector<Vec3>& position, const std::vector<double>& radius,
                        double keep_within, const std::vector<Vec3>* velocity = nullptr, double horizon = 0.0);
    /// Adds particle `radius.size() − 1` (just appended at `x`) without a search when it is at
    /// least r + r_j + skin from every other particle's reference: the list then holds all its
    /// pairs (none), x becomes its reference, and the list stays valid, so an insertion need not
    /// cost a rebuild. False (nothing changed) when it is nearer, or the list does not cover
    /// the particles before it. O(N).
    bool add_if_isolated(const PeriodicBox& box, const Vec3& x, const std::vector<double>& radius);
    /// True when some particle has moved more than skin/2 since the last build (or the particle
    /// count changed).
    bool needs_rebuild(const PeriodicBox& box, const std::vector<Vec3>& position) const;
    /// The same test for one particle (i < the count at the last build), for callers that fuse it
    /// into their own per-particle loop.
    bool moved_far(const PeriodicBox& box, std::size_t i, const Vec3& x) const {
        return box.squared_distance(reference_[i], x) > 0.25 * skin_ * skin_;
    }
    /// Whether the last build covered `n` particles.
    bool covers(std::size_t n) const { return reference_.size() == n; }

    struct Pair { std::uint32_t i, j; };
    const std::vector<Pair>& pairs() const { return pairs_; }
    double skin() const { return skin_; }
    std::size_t builds() const { return builds_; }

private:
    /// Cell-list search of the pairs (i, j), i < j, within r_i + r_j + skin where i or j is
    /// `searched` (all when null), in (i, j) order; each thread takes a block of i.
    std::vector<Pair> search(const PeriodicBox& box, const std::vector<Vec3>& position,
                             const std::vector<double>& radius, const std::vector<std::uint8_t>* searched) const;

    std::vector<Pair> pairs_;
    std::vector<Vec3> reference_;  ///< positions at the last build
    double skin_ = 0;
    std::size_t builds_ = 0;
};

}  // namespace sizetopo::deposit
