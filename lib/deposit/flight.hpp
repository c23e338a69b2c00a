// Falling spheres in closed form: a sphere released on the insertion plane falls under gravity
// alone until it comes within the Verlet reach of something, and only then joins the DEM system.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "dem/periodic_box.hpp"

namespace sizetopo::deposit {

/// A sphere in free fall since `start_step`: x(τ) = x₀ + v₀τ + ½aτ² with v₀ = (0, 0, −U0) and
/// a = g = (0, 0, −g). Velocity Verlet under a constant force reproduces this trajectory at
/// every step (its position update x + Δt v + ½Δt² a is the Taylor series of a quadratic), so
/// taking the state in closed form at the step it joins the system changes nothing but
/// rounding.
struct FallingSphere {
    std::int64_t id;         ///< insertion index (0, 1, 2, ...)
    Vec3 start;              ///< position at start_step (scaled)
    double radius;           ///< scaled
    std::int64_t start_step; ///< step of the release
};

/// The spheres at rest a falling sphere may meet, by column: each is kept in the grid cell of its
/// centre (x, y). A sphere falling vertically at (x, y) comes within `reach` of sphere j, at a
/// horizontal distance d < R = r + r_j + reach, when its centre is down to
/// z_j + √(R² − d²); below() is the highest of these over the spheres kept (and r + reach above
/// the floor), the lowest height its centre can reach without coming within `reach` of any.
/// A sphere kept stays kept when it moves on (it can only make a sphere join early: a cost,
/// never an error).
class ColumnHeights {
public:
    ColumnHeights() = default;
    /// Cells of side ≈ `cell` over the footprint lx × ly; r_max: the largest radius of the run.
    ColumnHeights(double lx, double ly, double cell, double r_max);
    void add(const Vec3& x, double r);
    /// The lowest height of the centre of a sphere of radius r falling at (x.x, x.y) that keeps it
    /// farther than `reach` from every sphere kept and from the floor z = 0.
    double below(const dem::PeriodicBox& box, const Vec3& x, double r, double reach) const;
    /// The spheres kept, in the order added (for checkpoints: add them again in this order).
    const std::vector<Vec3>& centres() const { return centre_; }
    const std::vector<double>& radii() const { return radius_; }

private:
    std::size_t cell_of(double x, double y) const;
    long nx_ = 0, ny_ = 0;
    double cx_ = 1, cy_ = 1, r_max_ = 0;
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<Vec3> centre_;
    std::vector<double> radius_;
};

/// The spheres released and not yet in the system, in release order.
class Flights {
public:
    Flights() = default;
    /// Release speed U0 and gravity g (scaled, g ≥ 0 along −z), time step Δt.
    Flights(double u0, double g, double dt) : u0_(u0), g_(g), dt_(dt) {}

    void release(std::int64_t id, const Vec3& x, double radius, std::int64_t step) {
        spheres_.push_back({id, x, radius, step});
    }
    /// Position and velocity of sphere s at `step` (≥ its start step), in closed form.
    Vec3 position(const FallingSphere& s, std::int64_t step) const;
    Vec3 velocity(const FallingSphere& s, std::int64_t step) const;
    /// The first step ≥ `from` at which the bottom of s is at or below `height`.
    std::int64_t step_reaching(const FallingSphere& s, double height, std::int64_t from) const;

    const std::vector<FallingSphere>& spheres() const { return spheres_; }
    std::vector<FallingSphere>& spheres() { return spheres_; }
    bool empty() const { return spheres_.empty(); }

private:
    double u0_ = 0, g_ = 0, dt_ = 1;
    std::vector<FallingSphere> spheres_;
};

}  // namespace sizetopo::deposit
