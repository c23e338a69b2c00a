// Seeded random sequential addition (RSA) packings: test and benchmark inputs for tessellate
// until packings from `deposit` are available, and small configurations for the test suite.
#pragma once
#include <cstdint>
#include "tess/tessellation.hpp"

namespace sizetopo::tess {

struct RsaSpec {
    std::size_t count = 1000;
    double mean_radius = 1.0;
    double relative_sd = 0.4;    ///< Gaussian radii, truncated to [min_fraction, 1 + (1 - min_fraction)] x mean
    double min_fraction = 0.1;
    double volume_fraction = 0.3;  ///< sets the box height from the box edge and the drawn radii
    double aspect = 1.0;           ///< box height / box edge
    double min_gap = 0.0;          ///< smallest allowed surface-to-surface gap
    std::uint64_t seed = 1;
};

/// Spheres placed one at a time, largest first, at uniform random positions in a box periodic in
/// x and y, with centres in [r, H - r] in z, rejecting overlaps (Widom 1966). Radii come from
/// sizetopo::TruncatedNormalSampler on stream 1, positions from stream 2 of `seed`. Stops early
/// (fewer spheres) if a sphere finds no room after many tries.
Input random_sequential_packing(const RsaSpec& spec);

}  // namespace sizetopo::tess
