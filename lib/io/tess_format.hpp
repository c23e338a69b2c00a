// tess.h5: per-cell volumes, local packing fractions, status flags and per-face neighbour
// lists of a tessellation (docs/formats.md), written by `tessellate`, read by `localstats`.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>
#include "core/vec.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

/// Contents of tess.h5 in SI units. Neighbours are in CSR form: cell i's faces are entries
/// neighbour_offsets[i] .. neighbour_offsets[i+1] of neighbours / image_shift / face_area / gap.
struct Tessellation {
    std::vector<double> volume;        ///< m^3, NaN only for unbounded cells
    std::vector<double> phi_local;     ///< 4/3 pi r^3 / volume
    std::vector<std::int32_t> status;  ///< bits: 1 unbounded, 2 floor, 4 top clip, 8 excluded, 16 side wall
    std::vector<std::int64_t> neighbour_offsets;  ///< [N+1]
    std::vector<std::int64_t> neighbours;         ///< [K]
    std::vector<std::array<std::int32_t, 3>> image_shift;  ///< [K]
    std::vector<double> face_area;     ///< [K] m^2
    std::vector<double> gap;           ///< [K] m
    // Extras (not needed by readers of the agreed layout; written for ParaView and checks).
    std::vector<Vec3> position;        ///< [N] m, copied from the packing (for the XDMF sidecar)
    std::vector<double> radius;        ///< [N] m, copied from the packing
    std::vector<double> max_distance;  ///< [N] m, centre to farthest cell point (inf if unbounded)
    std::vector<double> wall_area;     ///< [N] m^2, area of the cell's faces on walls and clip planes
    std::vector<double> face_solid_angle;  ///< [K] sr, solid angle of the face seen from the cell's centre
    std::vector<double> face_volume;   ///< [K] m^3, the cell's volume seen through the face (an interior cell's sum to its volume)
    // /parameters attributes
    std::string method = "navigation";
    std::string floor = "clip";
    double top_clip = std::numeric_limits<double>::quiet_NaN();
    double area_threshold = 0.0;
    double open_top_height = std::numeric_limits<double>::quiet_NaN();
    std::vector<ProvenanceRecord> provenance;  ///< as read
    std::string source, sha256;                ///< as read

    std::size_t size() const { return volume.size(); }
    /// Neighbour count of cell i.
    std::int64_t n_neighbours(std::size_t i) const { return neighbour_offsets[i + 1] - neighbour_offsets[i]; }
    /// SHA-256 of the packing this was computed from (from the provenance record of
    /// `tessellate`), or "" when unknown.
    std::string packing_sha256() const;
    /// Checks sizes and the CSR structure; bad-data errors name `where` and the dataset.
    void validate(const std::string& where) const;
};

/// Writes tess.h5 atomically (or to stdout for "-") with the provenance chain, plus the XDMF
/// sidecar NAME.xmf (volume, phi_local, n_neighbours, radius as point attributes) for a file target.
void write_tessellation(const Tessellation& t, const std::string& target, const Provenance& provenance);
/// Reads and validates tess.h5 ("-": stdin).
Tessellation read_tessellation(const std::string& path);
/// Reads and validates an already-open tess.h5 (e.g. an in-memory image).
Tessellation read_tessellation(const class H5In& in);

}  // namespace sizetopo::io
