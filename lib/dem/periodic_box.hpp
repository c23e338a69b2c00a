// The footprint of a many-body system: periodic in x and y, open in z.
#pragma once
#include "core/vec.hpp"

namespace sizetopo::dem {

/// Periodic in x and y with edges lx, ly; open in z (floor at z = 0).
struct PeriodicBox {
    double lx = 1, ly = 1;

    /// x_j − x_i under the minimum-image convention in x and y, for positions less than 1.5 edges
    /// apart along x and y (always true of wrapped positions): one compare per axis instead of a
    /// division and a rounding, in the innermost loop of every step.
    Vec3 separation(const Vec3& xi, const Vec3& xj) const {
        return Vec3(nearest_image(xj.x() - xi.x(), lx), nearest_image(xj.y() - xi.y(), ly), xj.z() - xi.z());
    }
    /// |x_j − x_i|² under the same minimum image, in scalars: through separation()'s Vec3, GCC
    /// stored the corrected x and y to the stack one by one and reloaded them as a pair (a failed
    /// store forward, ~13 % of the displacement test in the per-particle pass).
    double squared_distance(const Vec3& xi, const Vec3& xj) const {
        const double dx = nearest_image(xj.x() - xi.x(), lx), dy = nearest_image(xj.y() - xi.y(), ly),
                     dz = xj.z() - xi.z();
        return dx * dx + dy * dy + dz * dz;
    }
    /// A difference d along an axis of period l (|d| < 1.5 l) reduced to its minimum image.
    static double nearest_image(double d, double l) { return d > 0.5 * l ? d - l : d < -0.5 * l ? d + l : d; }
    /// Maps x and y into [0, lx) × [0, ly). Done every step, so positions never depend on when
    /// the list was rebuilt (a condition of bitwise resume identity).
    void wrap(Vec3& x) const {
        if (x.x() < 0.0) x.x() += lx; else if (x.x() >= lx) x.x() -= lx;
        if (x.y() < 0.0) x.y() += ly; else if (x.y() >= ly) x.y() -= ly;
        if (x.x() >= lx) x.x() = 0.0;  // −tiny + lx rounds to lx
        if (x.y() >= ly) x.y() = 0.0;
    }
};

}  // namespace sizetopo::dem
