// Seeded random sequential addition packings (see random_packing.hpp).
#include "tess/random_packing.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include "core/rng.hpp"
#include "core/samplers.hpp"

namespace sizetopo::tess {

Input random_sequential_packing(const RsaSpec& spec) {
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
