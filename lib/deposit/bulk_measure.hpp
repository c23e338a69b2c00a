// Bulk measurements of a packing: bed top, packing fraction φ and coordination Z in a slab
// away from the floor and the free surface (docs/deposit.md, "Output": the bulk slab).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace sizetopo::deposit {

struct BulkMeasure {
    double bed_top = 0;        ///< mean height of the top surface (highest z + r per column)
    double slab_low = 0, slab_high = 0;
    /// The slab [margin, bed_top − margin] is empty or inverted (a bed thinner than two margins)
    /// or holds no particle centre: φ, Z and the necks are then NaN, never 0.
    bool empty = true;
    double phi = 0;            ///< solid fraction of the slab (exact sphere–slab cap volumes)
    double z_mean = 0;         ///< mean contacts with δ ≥ 0 of particles centred in the slab
    double neck_mean = 0;      ///< mean JKR necks (−δ_rupture < δ < 0) of those particles
    std::int64_t bulk_particles = 0;
    std::int64_t without_contact = 0;  ///< bulk particles with no contact at all (δ ≥ 0 or neck)
};

/// Volume of the part of a sphere (centre height z, radius r) between heights lo and hi:
/// integral of π(r² − (h − z)²) over the clipped interval (spherical caps; exact).
double sphere_slab_volume(double z, double r, double lo, double hi);

/// Mean over a grid of square columns (side ≈ 2 r_mean) of the highest z + r in each column:
/// the height of the free surface, robust to a single sphere sticking up. With `in_bed`, only the
/// spheres it marks count (spheres in flight, e.g. rebounding far above the bed, must not).
double bed_top(const std::vector<Vec3>& position, const std::vector<double>& radius, double lx, double ly,
               const std::vector<char>* in_bed = nullptr);

/// φ and Z in z ∈ [margin, bed_top − margin]; `pairs` and `overlap` list the contacts (floor
/// contacts excluded), δ > 0 counted as contacts, δ < 0 as necks. The bed top is taken over the
/// spheres in the bed: those with a contact or neck, or touching the floor (z − r ≤ 0.01 r).
BulkMeasure measure_bulk(const std::vector<Vec3>& position, const std::vector<double>& radius, double lx,
                         double ly, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                         const std::vector<double>& overlap, double margin);

}  // namespace sizetopo::deposit
