// Eq. 4 against the reference spot values and against direct geometry: the fraction of a dense
// Fibonacci direction set whose rays from the central centre hit the neighbour sphere.
#include <gtest/gtest.h>
#include <cmath>
#include "core/vec.hpp"
#include "stats/solid_angle.hpp"

using namespace sizetopo;
using namespace sizetopo::stats;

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
    // paper Eq. 4 (units of r_p0).
    EXPECT_NEAR(solid_angle_eq4(1, 1, 0), 0.841787214477, 1e-12);
    EXPECT_NEAR(solid_angle_eq4(1, 1, 1), 0.359341389635, 1e-12);
    EXPECT_NEAR(solid_angle_eq4(0.5, 2, 0), 0.8 * pi, 1e-12);
    EXPECT_NEAR(solid_angle_eq4(2, 0.5, 0), 0.126946122403, 1e-12);
}

TEST(SolidAngle, MatchesTheFormAsPrinted) {
    // The paper's form 2 pi (1 - sqrt(D^2 - r_p^2)/D) where it has no cancellation trouble.
    for (double rc : {0.3, 1.0, 2.2})
        for (double rp : {0.4, 1.0, 1.7})
            for (double ds : {0.0, 0.2, 1.28}) {
                const double d = rc + rp + ds;
                EXPECT_NEAR(solid_angle_eq4(rc, rp, ds), 2 * pi * (1 - std::sqrt(d * d - rp * rp) / d), 1e-12);
            }
}

TEST(SolidAngle, MatchesRayCasting) {
    // 4e5 quasi-uniform directions resolve a cap to ~1e-4 sr; tolerance 2e-3 relative.
    const Vec3 dir = Vec3(0.3, -0.5, 0.81).normalized();
    for (const auto& [rc, rp, ds] : {std::tuple{1.0, 1.0, 0.0}, {0.6, 1.5, 0.3}, {1.8, 0.7, 1.1}, {1.0, 1.0, -0.05}}) {
        const double direct = ray_cast_solid_angle(dir * (rc + rp + ds), rp, 400000);
        EXPECT_NEAR(solid_angle_eq4(rc, rp, ds) / direct, 1.0, 2e-3) << rc << " " << rp << " " << ds;
    }
}

TEST(SolidAngle, DeepOverlapIsTheHemisphere) {
    EXPECT_DOUBLE_EQ(solid_angle_eq4(1, 1, -1.5), 2 * pi);
    EXPECT_NEAR(solid_angle_eq4(1, 1, -0.999999999), 2 * pi, 1e-3);
}
