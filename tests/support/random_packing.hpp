// Seeded random sequential addition (RSA) packings: test and benchmark inputs for tessellate
// (tests/tess, bench/tessellate.cpp), header-only so that no test code lives in the library.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "core/samplers.hpp"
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
inline Input random_sequential_packing(const RsaSpec& spec) {
    Rng radius_rng(spec.seed, 1), position_rng(spec.seed, 2);
    const double sd = spec.relative_sd * spec.mean_radius;
    std::vector<double> radii(spec.count, spec.mean_radius);
    if (sd > 0.0) {
        TruncatedNormalSampler sampler(spec.mean_radius, sd, spec.min_fraction * spec.mean_radius,
                                       (2.0 - spec.min_fraction) * spec.mean_radius);
        for (double& r : radii) r = sampler(radius_rng);
    }
    std::sort(radii.begin(), radii.end(), std::greater<>());
    double solid = 0.0;
    for (double r : radii) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    // edge^2 * (aspect * edge) = solid / phi
    const double edge = std::cbrt(solid / spec.volume_fraction / spec.aspect);
    Input in;
    in.box = Vec3(edge, edge, spec.aspect * edge);
    in.periodic = {true, true, false};
    const double r_max = radii.empty() ? 1.0 : radii.front();
    const double cell = 2.0 * r_max + spec.min_gap;
    const int nxy = std::max(1, static_cast<int>(edge / cell)), nz = std::max(1, static_cast<int>(in.box.z() / cell));
    const double gxy = edge / nxy, gz = in.box.z() / nz;
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(nxy * nxy * nz));
    auto index = [&](int x, int y, int z) { return static_cast<std::size_t>((z * nxy + y) * nxy + x); };
    for (double r : radii) {
        bool placed = false;
        for (int attempt = 0; attempt < 20000 && !placed; ++attempt) {
            const Vec3 p(edge * position_rng.uniform(), edge * position_rng.uniform(),
                         r + (in.box.z() - 2.0 * r) * position_rng.uniform());
            const int cx = std::min(nxy - 1, static_cast<int>(p.x() / gxy)), cy = std::min(nxy - 1, static_cast<int>(p.y() / gxy));
            const int cz = std::min(nz - 1, static_cast<int>(p.z() / gz));
            bool clash = false;
            for (int dz = -1; dz <= 1 && !clash; ++dz) {
                const int z = cz + dz;
                if (z < 0 || z >= nz) continue;
                for (int dy = -1; dy <= 1 && !clash; ++dy)
                    for (int dx = -1; dx <= 1 && !clash; ++dx) {
                        const int x = ((cx + dx) % nxy + nxy) % nxy, y = ((cy + dy) % nxy + nxy) % nxy;
                        for (int j : grid[index(x, y, z)]) {
                            Vec3 d = in.positions[static_cast<std::size_t>(j)] - p;
                            d.x() -= edge * std::round(d.x() / edge);
                            d.y() -= edge * std::round(d.y() / edge);
                            const double touch = r + in.radii[static_cast<std::size_t>(j)] + spec.min_gap;
                            if (d.squaredNorm() < touch * touch) { clash = true; break; }
                        }
                    }
            }
            if (clash) continue;
            grid[index(cx, cy, cz)].push_back(static_cast<int>(in.positions.size()));
            in.positions.push_back(p);
            in.radii.push_back(r);
            placed = true;
        }
        if (!placed) break;
    }
    return in;
}


}  // namespace sizetopo::tess
