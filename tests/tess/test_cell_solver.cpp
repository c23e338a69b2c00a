// The cell engine on single cells with known answers: quadrature rules, cube and
// rhombic-dodecahedron cells, triangulation pairs against all pairs.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "tess/backend.hpp"
#include "tess/cell_solver.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;

namespace {

// Sites of sphere i at the origin (radius r_i) from neighbours at `offsets` with radii `radii`.
std::vector<Site> navigation_sites(double r_i, const std::vector<Vec3>& offsets, const std::vector<double>& radii) {
    const Backend& nav = find_backend("navigation");
    std::vector<Site> sites(1);  // site 0: infinity (a = 0, b = 0)
    for (std::size_t j = 0; j < offsets.size(); ++j) {
        Site s;
        EXPECT_TRUE(nav.sphere_site(offsets[j], r_i, radii[j], s));
        sites.push_back(s);
    }
    return sites;
}

std::vector<Vec3> lattice_offsets(const std::vector<Vec3>& basis, int range) {
    std::vector<Vec3> out;
    for (int x = -range; x <= range; ++x)
        for (int y = -range; y <= range; ++y)
            for (int z = -range; z <= range; ++z)
                for (const Vec3& b : basis) {
                    const Vec3 p = Vec3(x, y, z) + b;
                    if (p.squaredNorm() > 1e-12) out.push_back(p);
                }
    return out;
}

}  // namespace

TEST(Quadrature, GaussKronrod15IsExactForPolynomials) {
    // K15 integrates degree <= 22 exactly, G7 degree <= 13: check x^k on [-1, 1].
    for (int k = 0; k <= 22; k += 2) {
        double kr = GaussKronrod15::kronrod_weights[7] * (k == 0 ? 1.0 : 0.0), ga = GaussKronrod15::gauss_weights[3] * (k == 0 ? 1.0 : 0.0);
        for (int i = 0; i < 7; ++i) {
            const double x = std::pow(GaussKronrod15::nodes[i], k);
            kr += 2.0 * GaussKronrod15::kronrod_weights[i] * x;
            if (i % 2 == 1) ga += 2.0 * GaussKronrod15::gauss_weights[i / 2] * x;
        }
        const double exact = 2.0 / (k + 1);
        EXPECT_NEAR(kr, exact, 1e-15) << "Kronrod, degree " << k;
        if (k <= 13) { EXPECT_NEAR(ga, exact, 1e-15) << "Gauss, degree " << k; }
    }
}

TEST(Quadrature, MeanAreaDensityMatchesFineQuadrature) {
    // mean over [h, alpha + b] of sqrt(2 b q + alpha^2 - b^2) / q^3, every branch.
    struct Case { double alpha, b, h; };
    for (const Case& c : {Case{2.0, 0.0, 0.5}, Case{2.0, 0.7, 0.3}, Case{2.0, -0.9, 0.2}, Case{1.0, 1.0, 0.1},
                          Case{1.0, 0.99, 0.05}, Case{3.0, 0.5, 3.2}, Case{1.0, -0.5, 0.45}}) {
        const double h0 = c.alpha + c.b, cc = c.alpha * c.alpha - c.b * c.b;
        const int n = 200000;  // midpoint rule in log q
        double s = 0.0;
        const double l0 = std::log(c.h), l1 = std::log(h0);
        for (int i = 0; i < n; ++i) {
            const double q = std::exp(l0 + (l1 - l0) * (i + 0.5) / n);
            s += std::sqrt(2.0 * c.b * q + cc) / (q * q * q) * q;
        }
        const double reference = s * (l1 - l0) / n / (h0 - c.h);
        EXPECT_NEAR(mean_area_density(c.alpha, c.b, c.h) / reference, 1.0, 1e-9) << c.alpha << " " << c.b << " " << c.h;
    }
}

TEST(CellSolver, SimpleCubicCellIsTheCube) {
    // Spheres r = 0.5 on a unit cubic lattice: the cell is the unit cube, 6 faces of area 1;
    // edge and corner neighbours tie on circles and at points and must not become faces.
    const auto offsets = lattice_offsets({Vec3::Zero()}, 2);
    const auto sites = navigation_sites(0.5, offsets, std::vector<double>(offsets.size(), 0.5));
    for (auto pairs : {CellSolver::Pairs::triangulation, CellSolver::Pairs::all}) {
        CellSolver solver;
        solver.solve(sites, pairs);
        EXPECT_FALSE(solver.open());
        EXPECT_NEAR(solver.volume(), 1.0, 1e-12);
        EXPECT_NEAR(solver.max_distance(), std::sqrt(0.75), 1e-12);
        int faces = 0;
        for (std::size_t k = 1; k < sites.size(); ++k) {
            const double area = solver.faces().area[k];
            if (area > 1e-10) {
                ++faces;
                EXPECT_NEAR(area, 1.0, 1e-12);
                EXPECT_NEAR(offsets[k - 1].norm(), 1.0, 1e-12);
            }
        }
        EXPECT_EQ(faces, 6);
    }
}

TEST(CellSolver, FaceCentredCubicCellIsTheRhombicDodecahedron) {
    // FCC with cubic cell edge 1: cell volume 1/4, 12 rhombic faces of area sqrt(2)/8.
    const auto offsets = lattice_offsets({Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)}, 1);
    const double r = std::sqrt(2.0) / 4.0;
    const auto sites = navigation_sites(r, offsets, std::vector<double>(offsets.size(), r));
    for (auto pairs : {CellSolver::Pairs::triangulation, CellSolver::Pairs::all}) {
        CellSolver solver;
        solver.solve(sites, pairs);
        EXPECT_NEAR(solver.volume(), 0.25, 1e-12);
        int faces = 0;
        for (std::size_t k = 1; k < sites.size(); ++k)
            if (solver.faces().area[k] > 1e-10) {
                ++faces;
                EXPECT_NEAR(solver.faces().area[k], std::sqrt(2.0) / 8.0, 1e-12);
            }
        EXPECT_EQ(faces, 12);
    }
}
