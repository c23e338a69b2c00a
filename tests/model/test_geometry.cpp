// Eq. 4, the corrected Eq. 6 and Eq. 7 against direct numerical quadrature, the reference's
// exact spot values, and the validity limit of Eq. 7.
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include "core/rng.hpp"
#include "model/geometry.hpp"
#include "quadrature.hpp"

using namespace sizetopo;
using namespace sizetopo::model;
using sizetopo::model::testing::integrate;
constexpr double pi = std::numbers::pi;

namespace {
// Solid angle of the neighbour sphere seen from the central centre, as the surface integral
// over its visible face of cos(alpha)/|p|^2 dA (independent of the tangent-cone formula).
// With c = cos(beta) about the axis towards the origin: the face is c > r_p/D and
//   Omega = 2 pi r_p^2 \int (D c - r_p) / (D^2 - 2 D r_p c + r_p^2)^{3/2} dc.
double solid_angle_by_quadrature(double r_c, double r_p, double d_s) {
    const double D = r_c + r_p + d_s;
    return 2 * pi * r_p * r_p *
           integrate([&](double c) { return (D * c - r_p) / std::pow(D * D - 2 * D * r_p * c + r_p * r_p, 1.5); },
                     r_p / D, 1.0);
}

// Distance along the ray at angle theta to the navigation-map interface, found by bisection on
// the interface's definition |x| - r_c = |x - D e_z| - r_p (not on the closed-form Eq. 6).
// Returns +inf when the ray never meets it.
double interface_by_root(double r_c, double r_p, double d_s, double theta) {
    const double D = r_c + r_p + d_s;
    auto g = [&](double rho) {
        return (rho - r_c) - (std::sqrt(rho * rho - 2 * rho * D * std::cos(theta) + D * D) - r_p);
    };
    double lo = r_c, hi = 2 * (r_c + D);
    while (g(hi) < 0) { hi *= 2; if (hi > 1e12) return INFINITY; }
    for (int i = 0; i < 200; ++i) { const double mid = 0.5 * (lo + hi); (g(mid) < 0 ? lo : hi) = mid; }
    return 0.5 * (lo + hi);
}

// Volume of the cone of half-angle theta_c capped by the interface: (2 pi / 3) \int rho^3 sin.
double capped_volume_by_quadrature(double r_c, double r_p, double d_s, double theta_c) {
    return 2 * pi / 3 * integrate([&](double t) { return std::pow(interface_by_root(r_c, r_p, d_s, t), 3) * std::sin(t); },
                                  0.0, theta_c, 32);
}
}  // namespace

TEST(Geometry, SolidAngleSpotValues) {
    // docs/model.md, One cell (iv) and (vii), units of r_p0.
    EXPECT_NEAR(solid_angle(1, 1, 0), 0.841787214477, 1e-11);
    EXPECT_NEAR(solid_angle(1, 1, 1), 0.359341389635, 1e-11);
    EXPECT_NEAR(solid_angle(0.5, 2, 0), 0.8 * pi, 1e-11);
    EXPECT_NEAR(solid_angle(2, 0.5, 0), 0.126946122403, 1e-11);
}

TEST(Geometry, SolidAngleMatchesSurfaceQuadrature) {
    Rng rng(2024, 1);
    for (int i = 0; i < 300; ++i) {
        const double r_c = 0.1 + 3 * rng.uniform(), r_p = 0.1 + 3 * rng.uniform();
        const double d_s = rng.uniform() < 0.3 ? 0.0 : 4 * rng.uniform();
        const double q = solid_angle_by_quadrature(r_c, r_p, d_s);
        EXPECT_NEAR(solid_angle(r_c, r_p, d_s), q, 1e-11 * q) << r_c << " " << r_p << " " << d_s;
        // Eq. 4 as printed: 2 pi (1 - sqrt(D^2 - r_p^2) / D)
        const double D = r_c + r_p + d_s;
        EXPECT_NEAR(solid_angle(r_c, r_p, d_s), 2 * pi * (1 - std::sqrt(D * D - r_p * r_p) / D), 1e-12);
    }
    // small x: the cancellation-free form keeps full relative precision
    EXPECT_NEAR(solid_angle(1e4, 1, 0) / (pi * std::pow(1.0 / (1e4 + 1), 2)), 1.0, 1e-7);
}

TEST(Geometry, CappedVolumeSpotValues) {
    // Eq. 7; spot values computed independently of this code (theta_c in radians).
    auto v = [](double r_c, double r_p, double d_s, double theta) {
        return capped_cone_volume(r_c, r_p, d_s, 2 * pi * (1 - std::cos(theta)));
    };
    EXPECT_NEAR(v(1, 1, 0, pi / 3), pi, 1e-12);
    EXPECT_NEAR(v(1.5, 0.7, 0.4, 0.5), 1.694582959605, 1e-11);
    EXPECT_NEAR(v(0.5, 1.3, 1.0, 1.2), 3.952865931663, 1e-11);
    EXPECT_NEAR(v(2.0, 0.6, 0, 0.3), 0.872904475792, 1e-11);
    EXPECT_NEAR(v(1, 1, 1.28, 0.9), 7.335172200123, 1e-11);
    EXPECT_NEAR(capped_cone_volume_eq7(1.5, 0.7, 0.4, 0.5), 1.694582959605, 1e-11);
}

TEST(Geometry, CorrectedSheetIsTheInterface) {
    // rho(0) = r_c + d_s/2 (mid-gap), and the closed form matches the root of the definition.
    EXPECT_NEAR(sheet_distance(1.3, 0.6, 0.8, 0.0), 1.3 + 0.4, 1e-14);
    Rng rng(7, 3);
    for (int i = 0; i < 200; ++i) {
        const double r_c = 0.1 + 3 * rng.uniform(), r_p = 0.1 + 3 * rng.uniform(), d_s = 3 * rng.uniform();
        const double theta = pi * rng.uniform();
        const double closed = sheet_distance(r_c, r_p, d_s, theta), root = interface_by_root(r_c, r_p, d_s, theta);
        if (std::isinf(closed) || closed > 1e6) continue;
        EXPECT_NEAR(closed, root, 1e-9 * closed) << r_c << " " << r_p << " " << d_s << " " << theta;
    }
    // The printed Eq. 6, [r_p^2 + (r_c - r_p)^2] / [2 r_p cos - 2 (r_c - r_p)], is not the interface:
    const double printed = (0.36 + 0.49) / (2 * 0.6 * std::cos(0.0) - 2 * 0.7);
    EXPECT_GT(std::fabs(printed - sheet_distance(1.3, 0.6, 0.8, 0.0)), 0.1);
}

TEST(Geometry, CappedVolumeMatchesInterfaceQuadrature) {
    // Eq. 7 against (2 pi/3) \int_0^theta_c rho^3 sin(theta) d theta with rho found by root
    // finding on the interface's definition, over random (r_c, r_p, d_s, theta_c) that keep the
    // cone at least 5% inside the asymptote.
    Rng rng(99, 5);
    int checked = 0;
    while (checked < 150) {
        const double r_c = 0.2 + 2.5 * rng.uniform(), r_p = 0.2 + 2.5 * rng.uniform();
        const double d_s = rng.uniform() < 0.3 ? 0.0 : 3 * rng.uniform();
        const double theta_c = 0.02 + 2.5 * rng.uniform();
        const double omega = 2 * pi * (1 - std::cos(theta_c));
        const double D = r_c + r_p + d_s, b = d_s + 2 * r_p;
        if ((b - D * omega / (2 * pi)) < 0.05 * b) {
            EXPECT_EQ(cone_meets_sheet(r_c, r_p, d_s, omega), (b - D * omega / (2 * pi)) > 0);
            continue;
        }
        ++checked;
        const double q = capped_volume_by_quadrature(r_c, r_p, d_s, theta_c);
        EXPECT_NEAR(capped_cone_volume(r_c, r_p, d_s, omega), q, 1e-9 * q)
            << r_c << " " << r_p << " " << d_s << " " << theta_c;
        EXPECT_NEAR(capped_cone_volume_eq7(r_c, r_p, d_s, theta_c), q, 1e-8 * q);
    }
}

TEST(Geometry, ConePastTheAsymptoteIsInfinite) {
    // A single neighbour's cone of 4 pi never closes (docs/model.md, "Validity").
    EXPECT_FALSE(cone_meets_sheet(1, 1, 0, 4 * pi));
    EXPECT_TRUE(std::isinf(capped_cone_volume(1, 1, 0, 4 * pi)));
    // Just inside and just outside the limit r_p - r_c + D cos theta_c = 0 (r_c=2, r_p=0.5, d_s=0):
    const double cos_limit = (2.0 - 0.5) / 2.5, omega_limit = 2 * pi * (1 - cos_limit);
    EXPECT_TRUE(std::isfinite(capped_cone_volume(2, 0.5, 0, omega_limit * 0.999)));
    EXPECT_TRUE(std::isinf(capped_cone_volume(2, 0.5, 0, omega_limit * 1.001)));
    EXPECT_TRUE(std::isinf(interface_by_root(2, 0.5, 0, std::acos(cos_limit) * 1.01)));
    // the raw printed formula gives a finite, wrong number there
    EXPECT_TRUE(std::isfinite(capped_cone_volume_eq7(2, 0.5, 0, std::acos(cos_limit) * 1.2)));
}

TEST(Geometry, ConeHalfAngleIsEq5) {
    EXPECT_NEAR(cone_half_angle(2 * pi), pi / 2, 1e-15);
    EXPECT_NEAR(cone_half_angle(4 * pi), pi, 1e-15);
    EXPECT_NEAR(cone_half_angle(2 * pi * (1 - std::cos(0.3))), 0.3, 1e-14);
}

TEST(Geometry, PairedKernelsEqualTheScalarFormulas) {
    // solid_angles() is bit-identical to solid_angle(); capped_cone_volumes() sums
    // capped_cone_volume() to rounding, and reports a cone past the asymptote.
    Rng rng(4, 4);
    double r_p[9], d_s[9], omega[9];
    for (int i = 0; i < 9; ++i) { r_p[i] = 0.3 + 2 * rng.uniform(); d_s[i] = i % 3 ? 2 * rng.uniform() : 0.0; }
    solid_angles(1.3, r_p, d_s, omega, 9);
    double total = 0, expected = 0;
    for (int i = 0; i < 9; ++i) { EXPECT_EQ(omega[i], solid_angle(1.3, r_p[i], d_s[i])); total += omega[i]; }
    for (int i = 0; i < 9; ++i) expected += capped_cone_volume(1.3, r_p[i], d_s[i], omega[i] * 4 * pi / total);
    bool inside = false;
    EXPECT_NEAR(capped_cone_volumes(1.3, r_p, d_s, omega, 9, 4 * pi / total, 0.0, inside), expected, 1e-12 * expected);
    EXPECT_TRUE(inside);
    capped_cone_volumes(1.3, r_p, d_s, omega, 9, 4 * pi / omega[0], 0.0, inside);  // the first cone alone gets 4 pi
    EXPECT_FALSE(inside);
    capped_cone_volumes(1.3, r_p, d_s, omega, 9, 1.0, -10.0, inside);               // negative cones
    EXPECT_FALSE(inside);
}
