// Height map of the top surface (max sphere top per xy column, then a periodic median filter)
// and the bulk selection against it and the floor.
#include "stats/bulk.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include "core/error.hpp"

namespace sizetopo::stats {

namespace {
int wrap_or_clamp(int i, int n, bool periodic) {
    if (periodic) return ((i % n) + n) % n;
    return std::clamp(i, 0, n - 1);
}
}  // namespace

int BulkSelection::column(double x, double y) const {
    const auto index = [](double v, double origin, double side, int n) {
        const int i = int(std::floor((v - origin) / side));
        return ((i % n) + n) % n;  // positions outside [0, L) wrap (periodic images) or land in the edge column
    };
    return index(x, origin_x, cell_x, nx) + nx * index(y, origin_y, cell_y, ny);
}

BulkSelection select_bulk(const CellComplex& cells, const BulkOptions& options) {
    if (!(options.margin_over_r0 >= 0)) usage_error("--margin must be >= 0 (in units of r_p0)");
    if (!(options.surface_cell_over_r0 > 0)) usage_error("--surface-cell must be > 0 (in units of r_p0)");
    if (options.median_radius < 0) usage_error("--surface-median must be >= 0");
    const std::size_t n = cells.size();
    BulkSelection s;
    s.margin = options.margin_over_r0 * cells.r0;

    s.floor_z = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) s.floor_z = std::min(s.floor_z, cells.position[i].z() - cells.radius[i]);
    if (options.floor_given) s.floor_z = options.floor_z;

    // Horizontal extent: the box when it has one, else the positions' bounding box.
    double extent[2];
    double origin[2] = {0, 0};
    for (int a = 0; a < 2; ++a) {
        extent[a] = cells.edges[a];
        if (!(extent[a] > 0)) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto& p : cells.position) { lo = std::min(lo, p[a]); hi = std::max(hi, p[a]); }
            origin[a] = lo;
            extent[a] = std::max(hi - lo, cells.r0);
            extent[a] *= 1 + 1e-12;  // the highest point falls inside the last column
        }
    }
    const double side = options.surface_cell_over_r0 * cells.r0;
    s.nx = std::max(1, int(std::floor(extent[0] / side)));
    s.ny = std::max(1, int(std::floor(extent[1] / side)));
    s.cell_x = extent[0] / s.nx;
    s.cell_y = extent[1] / s.ny;
    s.origin_x = origin[0];
    s.origin_y = origin[1];

    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.raw_height.assign(std::size_t(s.nx) * s.ny, nan);
    for (std::size_t i = 0; i < n; ++i) {
        double& h = s.raw_height[s.column(cells.position[i].x(), cells.position[i].y())];
        const double top = cells.position[i].z() + cells.radius[i];
        if (std::isnan(h) || top > h) h = top;
    }
    // Median over the neighbourhood, ignoring empty columns: a lone sphere on top of a column is an
    // outlier among its neighbours and does not lift the surface.
    s.surface_height.assign(s.raw_height.size(), nan);
    const int w = options.median_radius;
    std::vector<double> window;
    for (int iy = 0; iy < s.ny; ++iy)
        for (int ix = 0; ix < s.nx; ++ix) {
            window.clear();
            for (int dy = -w; dy <= w; ++dy)
                for (int dx = -w; dx <= w; ++dx) {
                    const int jx = wrap_or_clamp(ix + dx, s.nx, cells.periodic[0]);
                    const int jy = wrap_or_clamp(iy + dy, s.ny, cells.periodic[1]);
                    const double h = s.raw_height[jx + s.nx * jy];
                    if (!std::isnan(h)) window.push_back(h);
                }
            if (window.empty()) continue;
            std::sort(window.begin(), window.end());
            const std::size_t m = window.size();
            s.surface_height[ix + s.nx * iy] = m % 2 ? window[m / 2] : 0.5 * (window[m / 2 - 1] + window[m / 2]);
        }

    s.included.assign(n, 0);
    s.surface_at.assign(n, nan);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = cells.position[i];
        s.surface_at[i] = s.surface_height[s.column(p.x(), p.y())];
        if (cells.status[i] != cell_interior) { ++s.excluded_status; continue; }
        if (p.z() - s.floor_z < s.margin) { ++s.excluded_floor; continue; }
        if (!(s.surface_at[i] - p.z() >= s.margin)) { ++s.excluded_top; continue; }
        s.included[i] = 1;
        ++s.n_included;
    }
    return s;
}

}  // namespace sizetopo::stats
