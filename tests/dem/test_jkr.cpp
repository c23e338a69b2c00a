// JKR closed form and key points (docs/dem-model.md, "Normal slot"; docs/notes/dem-model-validation.md, "Validation" a).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/jkr.hpp"
#include "reference_case.hpp"

using namespace sizetopo::dem;

namespace {
// Independent root of δ(x) = D on the stable branch by bisection (no closed form involved).
double bisect_radius_ratio(double D) {
    double lo = jkr::x_rupture_marshall, hi = 2.0;
    while (jkr::overlap_ratio(hi) < D) hi *= 2.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (jkr::overlap_ratio(mid) < D ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

TEST(JkrClosedForm, ResidualAtMachinePrecisionFromMinusOneToTenToTheEight) {
    std::vector<double> d{-1.0, -0.999999, -0.99, -0.9, -0.480750, -0.3, -1e-3, -1e-8, 0.0, 1e-10, 1e-6,
                          1e-3, 0.1, 1.0, 1.211414, 3.0, 10.0, 1e4};
    for (double e = 4.0; e <= 8.0; e += 0.25) d.push_back(std::pow(10.0, e));
    for (double D : d) {
        const double x = jkr::contact_radius_ratio(D);
        ASSERT_GE(x, jkr::x_rupture_marshall * (1 - 1e-15)) << D;
        // Residual relative to the size of the two terms of δ(x), i.e. to the rounding scale.
        const double scale = jkr::cbrt6 * (2 * x * x + 4.0 / 3.0 * std::sqrt(x));
        EXPECT_LE(std::abs(jkr::overlap_ratio(x) - D) / scale, 4e-15) << "D = " << D;
    }
}

TEST(JkrClosedForm, AgreesWithBisection) {
    for (double D : {-1.0, -0.7, -0.480750, 0.0, 0.5, 1.0, 2.0, 3.0, 10.0, 1e3, 1e6})
        EXPECT_NEAR(jkr::contact_radius_ratio(D), bisect_radius_ratio(D), 1e-14 * bisect_radius_ratio(D)) << D;
}

TEST(JkrClosedForm, KeyPointsOfTheReferenceTable) {
    struct Row { double x, D, F; };
    // reference §1.2, printed to 6 digits
    const Row rows[] = {{0.302853, -1.0, -0.555556}, {0.629961, -0.480750, -1.0},  {0.763143, 0.0, -0.888889},
                        {1.0, 1.211414, 0.0},        {0.964265, 1.0, -0.201195},   {1.120755, 2.0, 0.885107},
                        {1.253780, 3.0, 2.268041},   {1.916932, 10.0, 17.5598}};
    for (const auto& r : rows) {
        const double x = jkr::contact_radius_ratio(r.D);
        EXPECT_NEAR(x, r.x, 1e-6) << "D = " << r.D;
        EXPECT_NEAR(jkr::force_ratio(x), r.F, 2e-6 * std::max(1.0, std::abs(r.F))) << "D = " << r.D;
    }
    EXPECT_NEAR(jkr::force_ratio(jkr::x_rupture_marshall), -5.0 / 9.0, 1e-15);
    EXPECT_NEAR(jkr::force_ratio(jkr::x_force_minimum), -1.0, 1e-15);
    EXPECT_NEAR(jkr::force_ratio(jkr::x_touch), -8.0 / 9.0, 1e-15);
    EXPECT_NEAR(jkr::overlap_ratio(jkr::x_touch), 0.0, 1e-15);
    EXPECT_NEAR(jkr::overlap_ratio(jkr::x_force_minimum), jkr::overlap_ratio_force_minimum, 1e-15);
    EXPECT_NEAR(jkr::overlap_ratio(1.0), jkr::overlap_ratio_zero_force, 1e-15);
}

TEST(JkrEnergy, HysteresisAreasOfBothRuptureRules) {
    // W_s = ∫_{−δ_break}^{0} (−F) dδ = 0.935503 (Marshall) and 0.462014 (LAMMPS) F_C δ_C (§1.3),
    // from the closed-form energy and, independently, by Simpson quadrature of the force.
    auto closed = [](double x_break) { return jkr::energy_ratio(x_break) - jkr::energy_ratio(jkr::x_touch); };
    auto quadrature = [](double D_break) {
        const int n = 20000;
        const double h = -D_break / n;
        double sum = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double f = -jkr::force_ratio(jkr::contact_radius_ratio(D_break + i * h));
            sum += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
        }
        return sum * h / 3.0;
    };
    EXPECT_NEAR(closed(jkr::x_rupture_marshall), 0.935503, 1e-6);
    EXPECT_NEAR(closed(jkr::x_force_minimum), 0.462014, 1e-6);
    // Simpson converges slowly at D = −1 (√ singularity of x(D) at the turning point).
    EXPECT_NEAR(quadrature(-1.0), closed(jkr::x_rupture_marshall), 1e-5);
    EXPECT_NEAR(quadrature(jkr::overlap_ratio_force_minimum), closed(jkr::x_force_minimum), 1e-9);
}

TEST(JkrPair, CharacteristicQuantitiesOfTheReferenceCase) {
    using namespace sizetopo::dem::testing;
    const ContactModel model(ContactOptions{}, glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    EXPECT_NEAR(pc.effective_modulus, 5.611e7, 1e-3 * 5.611e7);
    EXPECT_NEAR(pc.pulloff_force, 7.0686e-7, 1e-4 * 7.0686e-7);      // 3πγR, R = 5 µm
    EXPECT_NEAR(pc.zero_load_radius, 5.7384e-7, 1e-4 * 5.7384e-7);   // §6 a
    EXPECT_NEAR(pc.critical_overlap, 1.8122e-8, 1e-4 * 1.8122e-8);   // §6 a
    EXPECT_NEAR(pc.critical_overlap * jkr::overlap_ratio_zero_force, 2.1953e-8, 1e-4 * 2.1953e-8);
    // δ_C's second form (27π²γ²R/(16E*²))^{1/3} (§1.1)
    const double g = 0.015, R = 5e-6, E = pc.effective_modulus;
    EXPECT_NEAR(pc.critical_overlap, std::cbrt(27 * std::numbers::pi * std::numbers::pi * g * g * R / (16 * E * E)), 1e-14 * pc.critical_overlap);
    const auto wall = model.wall(radius, mass());  // §3.3 note: sphere on a rigid flat
    EXPECT_NEAR(wall.effective_modulus, 1.122e8, 1e-3 * 1.122e8);
    EXPECT_NEAR(wall.pulloff_force, 1.414e-6, 1e-3 * 1.414e-6);
    EXPECT_NEAR(wall.zero_load_radius, 7.23e-7, 1e-3 * 7.23e-7);
    EXPECT_NEAR(wall.critical_overlap, 1.438e-8, 1e-3 * 1.438e-8);
}

// The time step's solver: Newton on (a/a0)^{1/4} warm-started from the previous step agrees with the
// closed form to rounding along loading and unloading paths with steps as large as a time step
// allows (|ΔD| ≤ 0.05, the 0.05 δ_C/U0 criterion), right down to the turning point D = −1.
TEST(JkrWarmStart, NewtonFromThePreviousStepEqualsTheClosedForm) {
    double worst = 0.0;
    for (double step : {1e-5, 1e-3, 0.02, 0.05}) {
        double q = 0.0;  // no warm start at first touch
        std::vector<double> path;
        for (double D = 0.0; D < 3.0; D += step) path.push_back(D);
        for (double D = 3.0; D > -1.0; D -= step) path.push_back(D);
        path.push_back(-1.0);
        for (double D : path) {
            q = jkr::contact_radius_quarter(D, q);
            const double exact = std::sqrt(std::sqrt(jkr::contact_radius_ratio(D)));
            worst = std::max(worst, std::abs(q - exact) / exact);
            ASSERT_NEAR(q, exact, 4e-15 * exact) << "D = " << D << ", step " << step;
        }
    }
    EXPECT_LT(worst, 4e-15);
    // A wild guess (a contact re-formed far from its last state) still lands on the stable branch.
    EXPECT_NEAR(jkr::contact_radius_quarter(0.5, 5.0), std::sqrt(std::sqrt(jkr::contact_radius_ratio(0.5))), 1e-14);
    EXPECT_NEAR(jkr::contact_radius_quarter(50.0, 0.78), std::sqrt(std::sqrt(jkr::contact_radius_ratio(50.0))), 1e-13);
}

TEST(JkrWarmStart, InverseCubeRootOfSixLiteralIsExact) {
    EXPECT_NEAR(jkr::inverse_cbrt6, 1.0 / std::cbrt(6.0), 2e-16);
    EXPECT_NEAR(jkr::inverse_cbrt6 * jkr::inverse_cbrt6 * jkr::inverse_cbrt6 * 6.0, 1.0, 4e-16);
}
