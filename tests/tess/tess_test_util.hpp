// Shared helpers of the lib/tess tests: small packings and per-cell face lists.
#pragma once
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include "../support/random_packing.hpp"
#include "tess/tessellation.hpp"

namespace sizetopo::tess::testing {

/// (neighbour, area) of cell i with area above `min_fraction` of the cell's sphere-face total, sorted.
inline std::vector<std::pair<long, double>> faces_of(const Result& r, std::size_t i, double min_fraction = 0.0) {
    std::vector<std::pair<long, double>> out;
    double total = 0.0;
    for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) total += r.face_area[static_cast<std::size_t>(k)];
    for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k)
        if (r.face_area[static_cast<std::size_t>(k)] > min_fraction * total)
            out.emplace_back(static_cast<long>(r.neighbours[static_cast<std::size_t>(k)]), r.face_area[static_cast<std::size_t>(k)]);
    std::sort(out.begin(), out.end());
    return out;
}

/// A seeded RSA packing of `count` spheres (relative radius sd `sd`) at volume fraction `phi`.
inline Input rsa(std::size_t count, double sd, double phi, std::uint64_t seed, double aspect = 1.0) {
    RsaSpec spec;
    spec.count = count;
    spec.relative_sd = sd;
    spec.volume_fraction = phi;
    spec.seed = seed;
    spec.aspect = aspect;
    return random_sequential_packing(spec);
}

/// Simple cubic lattice of n x n x nz spheres of radius r, spacing 1, centres at (i + 1/2),
/// periodic in x and y.
inline Input simple_cubic(int n, int nz, double r) {
    Input in;
    in.box = Vec3(n, n, nz);
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                in.positions.emplace_back(x + 0.5, y + 0.5, z + 0.5);
                in.radii.push_back(r);
            }
    return in;
}

}  // namespace sizetopo::tess::testing
