// Tessellation of a sphere packing into per-sphere cells: the public API of lib/tess.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>
#include "core/vec.hpp"

namespace sizetopo::tess {

/// A packing as plain arrays (SI units or any consistent length unit).
struct Input {
    std::vector<Vec3> positions;
    std::vector<double> radii;
    /// Box edges; the box is [0, L_x] x [0, L_y] x [0, L_z]. A periodic axis repeats with its
    /// edge; a non-periodic x or y axis has clip walls at 0 and L. z: see Options.
    Vec3 box = Vec3::Zero();
    std::array<bool, 3> periodic{true, true, false};
};

/// How the floor z = 0 bounds the cells (z not periodic).
enum class Floor {
    clip,    ///< the plane z = 0 clips the cells (what a box Monte Carlo measures)
    object,  ///< the floor is an object: it owns the region closer to it than to any sphere surface
};

struct Options {
    std::string method = "navigation";  ///< a registered backend: "navigation" or "radical"
    Floor floor = Floor::clip;
    /// Clip plane z = top_clip; NaN: the top is free (cells reaching above the packing are unbounded).
    double top_clip = std::numeric_limits<double>::quiet_NaN();
    /// Faces smaller than this fraction of their cell's total face area are not neighbours (0: none).
    double area_threshold = 0.0;
    /// A cell whose neighbour search must reach beyond r_i + r_max + max_reach (in mean radii)
    /// from its centre is reported unbounded without faces: an isolated sphere (a rebounding
    /// sphere high above a bed that is not yet at rest, with a free top) owns a region that spans
    /// the whole bed, whose search would grow to every sphere and exhaust memory.
    double max_reach = 32.0;
    int threads = 0;  ///< OpenMP threads; 0: the OpenMP default
    /// Propose face pairs by testing every pair instead of the regular triangulation (slow; an
    /// independent check of the triangulation path in tests).
    bool all_pairs = false;
};

/// Status bits per cell (tess.h5 /cells/status).
enum StatusBits : std::int32_t {
    status_interior = 0,
    status_unbounded = 1,      ///< reaches the free top, or beyond max_reach: volume and phi_local are NaN
    status_touches_floor = 2,  ///< has a face on the floor (clip plane or floor object)
    status_touches_top = 4,    ///< has a face on the --top-clip plane
    status_excluded = 8,       ///< excluded by the user's region (set by callers)
    status_touches_wall = 16,  ///< has a face on a non-periodic side wall
};

/// The tessellation: per cell, and per neighbour face in CSR order.
struct Result {
    std::vector<double> volume;       ///< cell volume (NaN when unbounded)
    std::vector<double> phi_local;    ///< 4/3 pi r^3 / volume
    std::vector<std::int32_t> status;
    std::vector<double> max_distance;  ///< distance from the centre to the farthest cell point
    std::vector<std::int64_t> neighbour_offsets;  ///< [N + 1]
    std::vector<std::int64_t> neighbours;         ///< [K] particle index, packing order
    std::vector<std::array<std::int32_t, 3>> image_shift;  ///< [K] neighbour centre = position + shift * box
    std::vector<double> face_area;    ///< [K]
    std::vector<double> gap;          ///< [K] surface-to-surface distance |x_i - x_j'| - r_i - r_j
    std::vector<double> face_solid_angle;  ///< [K] solid angle the face subtends at the cell's centre (sr)
    std::vector<double> face_volume;  ///< [K] the part of the cell's volume seen through the face (its cone)
    std::vector<double> wall_area;    ///< [N] total area of the cell's faces on floor, walls and clip planes
    /// Height of the internal plane that bounds the free top (NaN with a top clip).
    double open_top_height = std::numeric_limits<double>::quiet_NaN();
    std::size_t size() const { return volume.size(); }
};

/// Tessellates `input`. Exact by construction: every cell's candidate search grows until the
/// cell's farthest point proves no unsearched sphere can touch it. Throws sizetopo::Error
/// (data_error) for bad input: no spheres, non-finite values, one sphere containing another,
/// a centre outside the floor/walls/clip plane, a periodic box shorter than a sphere's diameter.
/// `where` names the input in error messages.
Result tessellate(const Input& input, const Options& options, const std::string& where = "packing");

}  // namespace sizetopo::tess
