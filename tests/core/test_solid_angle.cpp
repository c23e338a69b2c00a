// Eq. 4 (core/solid_angle.hpp, shared by lib/stats and lib/model) against spot values, the form
// as printed, direct geometry (the fraction of a dense Fibonacci direction set whose rays from the
// central centre hit the neighbour sphere) and its one edge-case rule.
#include <gtest/gtest.h>
#include <cmath>
#include "core/vec.hpp"
#include "core/solid_angle.hpp"
#include "model/geometry.hpp"

using namespace sizetopo;

namespace {
const double pi = 3.14159265358979323846;

// Solid angle of a sphere of radius r_p centred at `centre`, by ray casting over n Fibonacci
// directions (each carries 4 pi / n sr). A ray t*u hits when |centre|^2 - (u.centre)^2 <= r_p^2, u.centre > 0.
double ray_cast_solid_angle(const Vec3& centre, double r_p, int n) {
    const double golden = pi * (3 - std::sqrt(5.0));
    long hits = 0;
    for (int k = 0; k < n; ++k) {
        const double z = 1 - (2 * k + 1.0) / n, rho = std::sqrt(1 - z * z), phi = golden * k;
        const Vec3 u(rho * std::cos(phi), rho * std::sin(phi), z);
        const double along = u.dot(centre);
        if (along > 0 && centre.squaredNorm() - along * along <= r_p * r_p) ++hits;
    }
    return 4 * pi * hits / n;
}
}  // namespace

TEST(SolidAngle, ReferenceSpotValues) {
    // Units of r_p0; 2π(1 − √(D² − r_p²)/D) evaluated by hand to 12 digits.
    EXPECT_NEAR(solid_angle(1, 1, 0), 0.841787214477, 1e-12);
    EXPECT_NEAR(solid_angle(1, 1, 1), 0.359341389635, 1e-12);
    EXPECT_NEAR(solid_angle(0.5, 2, 0), 0.8 * pi, 1e-12);
    EXPECT_NEAR(solid_angle(2, 0.5, 0), 0.126946122403, 1e-12);
}

TEST(SolidAngle, MatchesTheFormAsPrinted) {
    // The paper's form 2 pi (1 - sqrt(D^2 - r_p^2)/D) where it has no cancellation trouble.
    for (double rc : {0.3, 1.0, 2.2})
        for (double rp : {0.4, 1.0, 1.7})
            for (double ds : {0.0, 0.2, 1.28}) {
                const double d = rc + rp + ds;
                EXPECT_NEAR(solid_angle(rc, rp, ds), 2 * pi * (1 - std::sqrt(d * d - rp * rp) / d), 1e-12);
            }
}

TEST(SolidAngle, MatchesRayCasting) {
    // 4e5 quasi-uniform directions resolve a cap to ~1e-4 sr; tolerance 2e-3 relative.
    const Vec3 dir = Vec3(0.3, -0.5, 0.81).normalized();
    for (const auto& [rc, rp, ds] : {std::tuple{1.0, 1.0, 0.0}, {0.6, 1.5, 0.3}, {1.8, 0.7, 1.1}, {1.0, 1.0, -0.05}}) {
        const double direct = ray_cast_solid_angle(dir * (rc + rp + ds), rp, 400000);
        EXPECT_NEAR(solid_angle(rc, rp, ds) / direct, 1.0, 2e-3) << rc << " " << rp << " " << ds;
    }
}

TEST(SolidAngle, DeepOverlapIsTheHemisphere) {
    // D <= r_p (the neighbour reaches the central centre): 2π, the formula's value at D = r_p,
    // for the DEM analysis and the model alike (before, lib/model gave NaN for D < r_p).
    EXPECT_EQ(solid_angle(1, 1, -1.5), 2 * pi);
    EXPECT_EQ(solid_angle(1, 1, -1.0), 2 * pi);
    EXPECT_EQ(solid_angle(1, 1, -3.0), 2 * pi);  // D < 0
    EXPECT_NEAR(solid_angle(1, 1, -0.999999999), 2 * pi, 1e-3);
    EXPECT_LE(solid_angle(1, 1, -0.999999999), 2 * pi);
    EXPECT_TRUE(std::isnan(solid_angle(1, 1, std::nan(""))));
    // The model's batch form is the same function.
    const double r_p[3] = {1, 1, 0.5}, d_s[3] = {-1.5, 0.2, 0};
    double omega[3];
    model::solid_angles(1, r_p, d_s, omega, 3);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(omega[i], solid_angle(1, r_p[i], d_s[i]));
}
