// Closed-form flight of released spheres and the column heights that say when they reach the bed.
#include "deposit/flight.hpp"

#include <algorithm>
#include <cmath>

namespace sizetopo::deposit {

ColumnHeights::ColumnHeights(double lx, double ly, double cell, double r_max) : r_max_(r_max) {
    nx_ = std::max(1L, long(lx / cell));
    ny_ = std::max(1L, long(ly / cell));
    cx_ = lx / double(nx_);
    cy_ = ly / double(ny_);
    cells_.assign(std::size_t(nx_ * ny_), {});
}

std::size_t ColumnHeights::cell_of(double x, double y) const {
    long ix = long(std::floor(x / cx_)) % nx_, iy = long(std::floor(y / cy_)) % ny_;
    if (ix < 0) ix += nx_;
    if (iy < 0) iy += ny_;
    return std::size_t(iy * nx_ + ix);
}

void ColumnHeights::add(const Vec3& x, double r) {
    if (cells_.empty()) return;
    cells_[cell_of(x.x(), x.y())].push_back(std::uint32_t(centre_.size()));
    centre_.push_back(x);
    radius_.push_back(r);
}

double ColumnHeights::below(const dem::PeriodicBox& box, const Vec3& x, double r, double reach) const {
    double lowest = r + reach;  // the floor
    if (cells_.empty()) return lowest;
    // Every cell that can hold a centre within r + r_max + reach of the axis.
    const double span = r + r_max_ + reach;
    const long ix0 = long(std::floor((x.x() - span) / cx_)), ix1 = long(std::floor((x.x() + span) / cx_));
    const long iy0 = long(std::floor((x.y() - span) / cy_)), iy1 = long(std::floor((x.y() + span) / cy_));
    // A footprint narrower than the span: each cell once.
    const long sx = std::min(ix1 - ix0, nx_ - 1), sy = std::min(iy1 - iy0, ny_ - 1);
    for (long iy = iy0; iy <= iy0 + sy; ++iy)
        for (long ix = ix0; ix <= ix0 + sx; ++ix) {
            const auto& cell = cells_[cell_of((double(ix) + 0.5) * cx_, (double(iy) + 0.5) * cy_)];
            for (const std::uint32_t k : cell) {
                const Vec3& c = centre_[k];
                const double R = r + radius_[k] + reach;
                const double dx = dem::PeriodicBox::nearest_image(c.x() - x.x(), box.lx),
                             dy = dem::PeriodicBox::nearest_image(c.y() - x.y(), box.ly), d2 = dx * dx + dy * dy;
                if (d2 < R * R) lowest = std::max(lowest, c.z() + std::sqrt(R * R - d2));
            }
        }
    return lowest;
}

Vec3 Flights::position(const FallingSphere& s, std::int64_t step) const {
    const double tau = double(step - s.start_step) * dt_;
    return Vec3(s.start.x(), s.start.y(), s.start.z() - u0_ * tau - 0.5 * g_ * tau * tau);
}

Vec3 Flights::velocity(const FallingSphere& s, std::int64_t step) const {
    const double tau = double(step - s.start_step) * dt_;
    return Vec3(0.0, 0.0, -u0_ - g_ * tau);
}

std::int64_t Flights::step_reaching(const FallingSphere& s, double height, std::int64_t from) const {
    // Bottom z₀ − r − U0τ − ½gτ² = height: τ = 2D/(U0 + √(U0² + 2gD)) with D the drop (the form
    // without cancellation). The step is rounded down, so the sphere is there no later than
    // the step returned.
    const double drop = s.start.z() - s.radius - height;
    if (drop <= 0.0) return from;
    const double tau = 2.0 * drop / (u0_ + std::sqrt(u0_ * u0_ + 2.0 * g_ * drop));
    const double steps = std::floor(tau / dt_);
    const double limit = 4e18;  // far beyond any run: a sphere that never arrives (U0 = g = 0)
    const std::int64_t at = std::isfinite(steps) && steps < limit ? s.start_step + std::int64_t(steps) : std::int64_t(limit);
    return std::max(at, from);
}

}  // namespace sizetopo::deposit
