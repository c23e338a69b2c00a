// Bulk selection: interior cells at least a margin above the floor and below the top surface,
// the top surface being a median-filtered local height map (one tall sphere does not move it).
#pragma once
#include <cstdint>
#include <vector>
#include "stats/cells.hpp"

namespace sizetopo::stats {

struct BulkOptions {
    double margin_over_r0 = 5;       ///< required distance of the centre from floor and surface, in r_p0
    double surface_cell_over_r0 = 2; ///< target side of a height-map column, in r_p0
    int median_radius = 1;           ///< median over (2w+1)^2 columns
    bool floor_given = false;
    double floor_z = 0;              ///< m; default: min_i (z_i - r_i), the lowest sphere bottom
};

/// The selection and everything needed to reproduce it (written to local.h5).
struct BulkSelection {
    double floor_z = 0;                       ///< m
    double margin = 0;                        ///< m
    int nx = 1, ny = 1;                       ///< height-map columns
    double cell_x = 0, cell_y = 0;            ///< column sides, m
    double origin_x = 0, origin_y = 0;        ///< m (0 in a box; the bounding box without one)
    std::vector<double> raw_height;           ///< [nx*ny] highest sphere top per column (row-major in x), m; NaN if empty
    std::vector<double> surface_height;       ///< [nx*ny] the median-filtered height map, m
    std::vector<std::uint8_t> included;       ///< per particle
    std::vector<double> surface_at;           ///< per particle: surface height of its column, m
    std::size_t excluded_status = 0, excluded_floor = 0, excluded_top = 0, n_included = 0;
    /// Column index of a point.
    int column(double x, double y) const;
};

/// Selects the bulk. Throws a usage error for a negative margin or a non-positive column size.
BulkSelection select_bulk(const CellComplex& cells, const BulkOptions& options);

}  // namespace sizetopo::stats
