// The in-memory input of the local statistics: spheres, their tessellation cells (volume, status,
// neighbours with gaps and face areas) and, when the packing has one, the DEM contact list.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>
#include "core/vec.hpp"

namespace sizetopo::stats {

/// Bits of /cells/status in tess.h5 (docs/formats.md).
enum CellStatus : std::int32_t {
    cell_interior = 0,
    cell_unbounded = 1,
    cell_touches_floor = 2,
    cell_touches_top_clip = 4,
    cell_excluded_region = 8,
};

/// Spheres and cells in SI units; neighbours as CSR (neighbours of i: [offsets[i], offsets[i+1])).
struct CellComplex {
    std::array<double, 3> edges{0, 0, 0};        ///< box [0, edges), m
    std::array<bool, 3> periodic{true, true, false};
    double r0 = 0;                               ///< mean radius r_p0, m (the unit of r and d_s)
    std::vector<Vec3> position;                  ///< m
    std::vector<double> radius;                  ///< m
    std::vector<std::int64_t> id;                ///< particle ids (0..N-1 when absent)
    std::vector<double> cell_volume;             ///< m^3, NaN only for unbounded cells
    std::vector<std::int32_t> status;            ///< CellStatus bits
    std::vector<std::int64_t> offsets;           ///< [N+1]
    std::vector<std::int64_t> neighbours;        ///< [K] particle indices
    std::vector<double> gap;                     ///< [K] d_s, m
    std::vector<double> face_area;               ///< [K] m^2
    std::vector<double> face_solid_angle;        ///< [K] sr, seen from the cell's centre (empty: the tess.h5 has none)
    double tess_area_threshold = 0;              ///< relative face-area threshold tessellate applied (0 = none)
    bool has_dem_contacts = false;
    std::vector<std::array<std::int64_t, 2>> dem_contacts;  ///< DEM contact list (JKR necks included)

    std::size_t size() const { return radius.size(); }
    /// Checks sizes, CSR consistency, index ranges, finite values, r0 > 0. `where` names the
    /// input in the bad-data error.
    void validate(const std::string& where) const;
};

}  // namespace sizetopo::stats
