// Statistics "phi_cone", "phi_cone_faces" and "phi_cone_occlusion" (the model's cones over a
// cell's own neighbours: the paper's shares, the true faces' shares, the occlusion variant's) on lattices of equal
// spheres, where the navigation-map sheet between two spheres is the bisecting plane at h = D/2
// from the centre: a cone of half-angle theta capped by it holds (pi/3) h^3 tan^2 theta, and the
// proportional redistribution gives each of n equal neighbours 4 pi / n, cos theta = 1 - 2/n.
#include <gtest/gtest.h>
#include <cmath>
#include "lattices.hpp"
#include "stats/local_stats.hpp"

using namespace sizetopo;
using namespace sizetopo::stats;

namespace {
const double pi = 3.14159265358979323846;
// phi of a centre of radius 1 with n equal neighbours at centre distance D, each cone capped by a plane
double phi_of_planar_cones(int n, double D) {
    const double c = 1.0 - 2.0 / n, tan2 = (1 - c * c) / (c * c), h = D / 2;
    return (4.0 / 3.0) * pi / (n * pi / 3.0 * h * h * h * tan2);
}
void expect_phi_cone(const LocalStats& s, double value, const char* name = "phi_cone") {
    const auto v = s.bulk_values(name);
    ASSERT_FALSE(v.empty());
    for (double x : v) ASSERT_NEAR(x, value, 1e-11);
}
}  // namespace

TEST(PhiCone, TouchingLatticesGiveTheClosedFormOfTheModel) {
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 0;
    const LocalStats fcc = compute_local_stats(lattice::face_centred_cubic(3, 2 * std::sqrt(2.0), 1.0, 1.0), o, "fcc");
    expect_phi_cone(fcc, 100.0 / 132.0);  // docs/model.md: 4c^2/(n(1-c^2)), c = 1 - 2/n, n = 12
    EXPECT_NEAR(phi_of_planar_cones(12, 2.0), 100.0 / 132.0, 1e-14);
    o.bulk.margin_over_r0 = 3;
    const LocalStats sc = compute_local_stats(lattice::simple_cubic(6, 6, 12, 2.0, 1.0, 1.0), o, "sc");
    expect_phi_cone(sc, 16.0 / 30.0);  // n = 6; the true cube gives pi/6 = 0.5236
}

TEST(PhiCone, SeparatedLatticeUsesTheActualGaps) {
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 4;
    const LocalStats s = compute_local_stats(lattice::simple_cubic(5, 5, 14, 2.5, 1.0, 1.0), o, "sc");
    expect_phi_cone(s, phi_of_planar_cones(6, 2.5));  // 0.27307, d_s = 0.5
    EXPECT_NEAR(phi_of_planar_cones(6, 2.5), (4.0 / 3.0) / (2 * std::pow(1.25, 4)), 1e-14);  // tan^2 = 5/4, h = 1.25
}

TEST(PhiCone, TrueFaceSharesOfALatticeAreItsEqualShares) {
    // Every face of a simple cubic cell subtends 4 pi / 6 (a cube seen from its centre), so the
    // true-face cones are the proportional ones; without face solid angles the column is absent.
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 4;
    CellComplex c = lattice::simple_cubic(5, 5, 14, 2.5, 1.0, 1.0);
    EXPECT_THROW(compute_local_stats(c, o, "sc").bulk_values("phi_cone_faces"), std::exception);
    c.face_solid_angle.assign(c.neighbours.size(), 4 * pi / 6);
    expect_phi_cone(compute_local_stats(c, o, "sc"), phi_of_planar_cones(6, 2.5), "phi_cone_faces");
    // a face of another solid angle changes the cell's cones
    c.face_solid_angle.assign(c.neighbours.size(), 1.0);
    for (std::size_t i = 0; i < c.size(); ++i) c.face_solid_angle[std::size_t(c.offsets[i])] = 3.0;
    const auto v = compute_local_stats(c, o, "sc").bulk_values("phi_cone_faces");
    ASSERT_FALSE(v.empty());
    EXPECT_LT(v.front(), phi_of_planar_cones(6, 2.5) - 0.01);
}

TEST(PhiCone, OcclusionSharesOfALatticeAreGeometric) {
    // Six equal neighbours at one gap tie: whatever their order (their caps are equal), the k-th
    // keeps q = 1 - Omega_0 / (4 pi) of what the one before kept, scaled to 4 pi (the order of
    // unequal neighbours: tests/model/test_occlusion.cpp): w_k = Omega'_k / (2 pi) = 2 q^k (1 - q) / (1 - q^6);
    // each cone is capped by the bisecting plane at h = D/2: (pi/3) h^3 tan^2 theta_k, cos theta_k = 1 - w_k.
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 4;
    const double D = 2.5, h = D / 2, omega0 = 2 * pi * (1 - std::sqrt(D * D - 1) / D), q = 1 - omega0 / (4 * pi);
    double v = 0;
    for (int k = 0; k < 6; ++k) {
        const double c = 1 - 2 * std::pow(q, k) * (1 - q) / (1 - std::pow(q, 6));
        v += pi / 3 * h * h * h * (1 - c * c) / (c * c);
    }
    expect_phi_cone(compute_local_stats(lattice::simple_cubic(5, 5, 14, D, 1.0, 1.0), o, "sc"), (4.0 / 3.0) * pi / v, "phi_cone_occlusion");
    EXPECT_LT((4.0 / 3.0) * pi / v, phi_of_planar_cones(6, D));  // unequal shares: a larger cell
}
