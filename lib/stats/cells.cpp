// Consistency checks of a CellComplex, each failure one bad-data line naming the array.
#include "stats/cells.hpp"
#include <cmath>
#include "core/error.hpp"

namespace sizetopo::stats {

void CellComplex::validate(const std::string& where) const {
    const std::size_t n = size();
    const auto need = [&](bool ok, const std::string& what) { if (!ok) data_error(where, what); };
    need(n > 0, "no particles");
    need(r0 > 0 && std::isfinite(r0), "mean radius r0 must be positive and finite");
    need(position.size() == n, "positions: " + std::to_string(position.size()) + " rows for " + std::to_string(n) + " particles");
    need(id.size() == n, "ids: wrong length");
    need(cell_volume.size() == n, "/cells/volume has " + std::to_string(cell_volume.size()) + " values for " + std::to_string(n) + " particles");
    need(status.size() == n, "/cells/status has " + std::to_string(status.size()) + " values for " + std::to_string(n) + " particles");
    need(offsets.size() == n + 1, "/cells/neighbour_offsets has " + std::to_string(offsets.size()) + " values, expected N+1 = " + std::to_string(n + 1));
    need(offsets.front() == 0 && std::size_t(offsets.back()) == neighbours.size(),
         "/cells/neighbour_offsets does not span /cells/neighbours (first must be 0, last K)");
    for (std::size_t i = 0; i < n; ++i) need(offsets[i] <= offsets[i + 1], "/cells/neighbour_offsets decreases at row " + std::to_string(i));
    need(gap.size() == neighbours.size(), "/faces/gap has " + std::to_string(gap.size()) + " values for " + std::to_string(neighbours.size()) + " neighbours");
    need(face_area.size() == neighbours.size(), "/faces/area has " + std::to_string(face_area.size()) + " values for " + std::to_string(neighbours.size()) + " neighbours");
    need(face_solid_angle.empty() || face_solid_angle.size() == neighbours.size(),
         "/faces/solid_angle has " + std::to_string(face_solid_angle.size()) + " values for " + std::to_string(neighbours.size()) + " neighbours");
    for (std::size_t k = 0; k < face_solid_angle.size(); ++k)
        // a sliver face may integrate to a rounding error below 0
        need(std::isfinite(face_solid_angle[k]) && face_solid_angle[k] >= -1e-12, "/faces/solid_angle[" + std::to_string(k) + "] is negative or not finite");
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
        need(neighbours[k] >= 0 && std::size_t(neighbours[k]) < n, "/cells/neighbours[" + std::to_string(k) + "] = " + std::to_string(neighbours[k]) + " is not a particle index");
        need(std::isfinite(gap[k]), "/faces/gap[" + std::to_string(k) + "] is not finite");
        need(std::isfinite(face_area[k]) && face_area[k] >= 0, "/faces/area[" + std::to_string(k) + "] is negative or not finite");
    }
    for (std::size_t i = 0; i < n; ++i) {
        need(std::isfinite(radius[i]) && radius[i] > 0, "radius of particle " + std::to_string(i) + " is not positive");
        const bool unbounded = status[i] & cell_unbounded;
        need(unbounded || (std::isfinite(cell_volume[i]) && cell_volume[i] > 0),
             "/cells/volume[" + std::to_string(i) + "] is not positive on a bounded cell");
    }
    for (const auto& c : dem_contacts)
        need(c[0] >= 0 && c[1] >= 0 && std::size_t(c[0]) < n && std::size_t(c[1]) < n && c[0] != c[1],
             "/connectivity/contacts holds a pair that is not two distinct particle indices");
}

}  // namespace sizetopo::stats
