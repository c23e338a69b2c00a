// Analytic tessellations of SC and FCC lattices for the stats tests: every cell volume,
// neighbour, gap and face area known exactly (Voronoi = navigation map for equal spheres).
#pragma once
#include <cmath>
#include <map>
#include <tuple>
#include "stats/cells.hpp"

namespace lattice {

using sizetopo::stats::CellComplex;

/// Simple cubic: nx*ny*nz sites at spacing a, radius r, box periodic in x and y, floor at z = 0.
/// Cells are cubes a^3 (the bottom layer clipped at z = 0 is still a^3 and flagged floor; the top
/// layer is unbounded); face neighbours share a face a^2; gap a - 2r.
inline CellComplex simple_cubic(int nx, int ny, int nz, double a, double r, double r0) {
    CellComplex c;
    c.r0 = r0;
    c.edges = {nx * a, ny * a, nz * a};
    const auto index = [&](int i, int j, int k) { return ((k * ny) + ((j % ny + ny) % ny)) * nx + ((i % nx + nx) % nx); };
    c.offsets.push_back(0);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                c.position.emplace_back((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
                c.radius.push_back(r);
                c.id.push_back(c.id.size());
                const bool top = k == nz - 1;
                c.cell_volume.push_back(top ? NAN : a * a * a);
                c.status.push_back(top ? sizetopo::stats::cell_unbounded : (k == 0 ? sizetopo::stats::cell_touches_floor : 0));
                const int steps[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                for (const auto& s : steps) {
                    const int kk = k + s[2];
                    if (kk < 0 || kk >= nz) continue;
                    c.neighbours.push_back(index(i + s[0], j + s[1], kk));
                    c.gap.push_back(a - 2 * r);
                    c.face_area.push_back(a * a);
                }
                c.offsets.push_back(c.neighbours.size());
            }
    return c;
}

/// Face-centred cubic, fully periodic: n^3 conventional cells of side `cube`, radius r. Cells are
/// rhombic dodecahedra of volume cube^3/4 with 12 faces of area cube^2 / (2 sqrt 2); gap
/// cube/sqrt(2) - 2r.
inline CellComplex face_centred_cubic(int n, double cube, double r, double r0) {
    CellComplex c;
    c.r0 = r0;
    c.edges = {n * cube, n * cube, n * cube};
    c.periodic = {true, true, true};
    const int m = 2 * n;  // grid of half-cube steps; sites where i + j + k is even
    std::map<std::tuple<int, int, int>, std::int64_t> index;
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i)
                if ((i + j + k) % 2 == 0) {
                    index[{i, j, k}] = c.radius.size();
                    c.position.emplace_back((i + 0.5) * cube / 2, (j + 0.5) * cube / 2, (k + 0.5) * cube / 2);
                    c.radius.push_back(r);
                    c.id.push_back(c.id.size());
                    c.cell_volume.push_back(cube * cube * cube / 4);
                    c.status.push_back(0);
                }
    const auto wrap = [m](int v) { return (v % m + m) % m; };
    c.offsets.push_back(0);
    for (const auto& p : c.position) {
        const int i = int(std::lround(p.x() / (cube / 2) - 0.5)), j = int(std::lround(p.y() / (cube / 2) - 0.5)),
                  k = int(std::lround(p.z() / (cube / 2) - 0.5));
        for (int s1 : {-1, 1})
            for (int s2 : {-1, 1}) {
                const int steps[3][3] = {{s1, s2, 0}, {s1, 0, s2}, {0, s1, s2}};
                for (const auto& s : steps) {
                    c.neighbours.push_back(index.at({wrap(i + s[0]), wrap(j + s[1]), wrap(k + s[2])}));
                    c.gap.push_back(cube / std::sqrt(2.0) - 2 * r);
                    c.face_area.push_back(cube * cube / (2 * std::sqrt(2.0)));
                }
            }
        c.offsets.push_back(c.neighbours.size());
    }
    return c;
}

}  // namespace lattice
