// Head-on collisions: restitution vs speed and damping, sticking velocity, Δt convergence,
// energy balance (docs/notes/dem-model-validation.md, "Validation", b and c).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/collision.hpp"
#include "dem/jkr.hpp"
#include "reference_case.hpp"

using namespace sizetopo::dem;
using namespace sizetopo::dem::testing;

namespace {
CollisionSetup head_on(double alpha, double speed) {
    CollisionSetup s;
    s.radius_1 = s.radius_2 = radius;
    s.material = glass_like();
    s.options.damping_alpha = alpha;
    s.speed = speed;
    return s;
}
// v_s0 = √(2·0.935503 F_C δ_C/m*) = 0.06766 m/s, the undamped sticking speed (§6 b).
const double v_s0 = 0.06766;
}  // namespace

TEST(Collision, UndampedRestitutionFollowsTheEnergyBalance) {
    // e(v) = √(1 − (v_s/v)²): the only loss is the hysteresis area W_s (§1.3, §6 b).
    const ContactModel model(undamped(), glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    const double w_s = pc.pulloff_force * pc.critical_overlap *
                       (jkr::energy_ratio(jkr::x_rupture_marshall) - jkr::energy_ratio(jkr::x_touch));
    const double v_s = std::sqrt(2 * w_s / pc.effective_mass);
    EXPECT_NEAR(v_s, v_s0, 1e-4 * v_s0);
    for (double ratio : {1.1, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0}) {
        auto s = head_on(0.0, ratio * v_s);
        const auto r = run_collision(s);
        ASSERT_FALSE(r.stuck) << ratio;
        // Rupture is located to within one step (v_out Δt ≤ 0.05 δ_C), which shifts W_s by up to
        // ~1 %: that matters only near v_s, where de/dW is large.
        EXPECT_NEAR(r.restitution, std::sqrt(1 - 1 / (ratio * ratio)), ratio < 1.5 ? 5e-3 : 2e-3) << "v/v_s = " << ratio;
    }
    EXPECT_TRUE(run_collision(head_on(0.0, 0.95 * v_s)).stuck);
}

TEST(Collision, DampedRestitutionMatchesTheReferenceTable) {
    // reference §6 b table (e depends only on v/v_s0 and α); |Δe| ≤ 0.01 for v ≥ 1.5 v_crit.
    struct Row { double alpha, v_crit; double e[6]; };
    const double ratios[6] = {2, 3, 5, 10, 30, 100};
    const Row rows[] = {{0.1, 1.528, {0.505, 0.689, 0.780, 0.827, 0.852, 0.862}},
                        {0.2, 2.115, {0.0, 0.448, 0.602, 0.681, 0.724, 0.741}},
                        {0.3, 2.800, {0.0, 0.172, 0.440, 0.552, 0.612, 0.636}}};
    for (const auto& row : rows)
        for (int k = 0; k < 6; ++k) {
            if (ratios[k] < 1.5 * row.v_crit) continue;
            const auto r = run_collision(head_on(row.alpha, ratios[k] * v_s0));
            EXPECT_NEAR(r.restitution, row.e[k], 0.01) << "alpha " << row.alpha << " v/v_s0 " << ratios[k];
        }
}

TEST(Collision, CriticalStickingVelocities) {
    // v_crit/v_s0 = 1 (α = 0), 1.528 (0.1), 2.115 (0.2), 2.800 (0.3), bisected to ±0.001 (§6 b).
    const double alpha[] = {0.0, 0.1, 0.2, 0.3}, expected[] = {1.0, 1.528, 2.115, 2.800};
    for (int k = 0; k < 4; ++k) {
        const double v = find_sticking_velocity(head_on(alpha[k], 0.1), 1e-4);
        EXPECT_NEAR(v / v_s0, expected[k], 0.003 * expected[k]) << "alpha " << alpha[k];
    }
}

TEST(Collision, RestitutionConvergesUnderHalvingTheTimeStep) {
    // Halving Δt from the default changes e by < 0.5 % (§6 b).
    for (double alpha : {0.0, 0.2})
        for (double ratio : {1.5, 5.0}) {
            auto s = head_on(alpha, ratio * 2.115 * v_s0);
            const auto coarse = run_collision(s);
            s.dt = 0.5 * coarse.time_step.dt;
            const auto fine = run_collision(s);
            ASSERT_FALSE(coarse.stuck);
            EXPECT_NEAR(coarse.restitution, fine.restitution, 0.005 * fine.restitution)
                << "alpha " << alpha << " v " << s.speed << " dt " << coarse.time_step.dt;
        }
}

TEST(Collision, HertzWithoutDampingIsElastic) {
    // γ = 0, α = 0, μ large: e = 1 to 1e-6 at Δt = T_R/50 (§6 c i).
    auto s = head_on(0.0, 0.1);
    s.material.surface_energy = 0.0;
    s.options.normal = "hertz";
    s.options.rolling = "none";
    s.options.friction = 10.0;
    const auto r0 = run_collision(s);
    s.dt = r0.time_step.rayleigh_time / 50;
    for (double v : {0.01, 0.1, 1.0}) {
        s.speed = v;
        const auto r = run_collision(s);
        EXPECT_NEAR(r.restitution, 1.0, 1e-6) << v;
        // Hertz: contact time 2.868(m*²/(R E*² v))^{1/5}, max overlap (15 m* v²/(16 E* √R))^{2/5}.
        EXPECT_NEAR(r.contact_time, r.time_step.hertz_time, 0.01 * r.time_step.hertz_time);
        const double m_eff = mass() / 2, e_eff = 1e8 / (2 * (1 - 0.33 * 0.33));
        const double delta_max = std::pow(15 * m_eff * v * v / (16 * e_eff * std::sqrt(5e-6)), 0.4);
        EXPECT_NEAR(r.max_overlap, delta_max, 1e-3 * delta_max);
    }
}

TEST(Collision, HertzDampingGivesTheVelocityIndependentRestitution) {
    // reference §1.5: α = 0.0750, 0.1584, 0.2523, 0.4818 give e = 0.9, 0.8, 0.7, 0.5.
    auto s = head_on(0.0, 0.5);
    s.material.surface_energy = 0.0;
    s.options.normal = "hertz";
    s.options.rolling = "none";
    const double alpha[] = {0.0750, 0.1584, 0.2523, 0.4818}, e[] = {0.9, 0.8, 0.7, 0.5};
    for (int k = 0; k < 4; ++k) {
        s.options.damping_alpha = alpha[k];
        EXPECT_NEAR(run_collision(s).restitution, e[k], 2e-3) << alpha[k];
    }
}

TEST(Collision, WallImpactSticksBelowItsOwnCriticalSpeed) {
    // Sphere on a rigid flat, α = 0: v_s = √(2 W_s/m) = 0.0603 m/s (§3.3 note).
    CollisionSetup s = head_on(0.0, 0.1);
    s.wall = true;
    const double v = find_sticking_velocity(s, 1e-4);
    EXPECT_NEAR(v, 0.0603, 0.002 * 0.0603);
    s.speed = 2 * v;
    EXPECT_NEAR(run_collision(s).restitution, std::sqrt(1 - 0.25), 3e-3);
}

TEST(Collision, TheDepositionStepKeepsTheStickingSpeedAndTheRestitution) {
    // deposit's step min(T_R/20, τ_C/10) (no approach criterion) against the collision step:
    // the sticking speed within 0.5 % and e within 0.01 from 1.5 to 30 times it (α = 0.2),
    // the bounds docs/notes/2026-12-21-protocol.md measured at the study's pairs.
    ContactOptions o;
    const ContactModel model(o, glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    const double speed = 1.0;
    const auto bed = bed_time_step(model, pc, radius, speed), fine = default_time_step(model, pc, radius, speed);
    EXPECT_DOUBLE_EQ(bed.dt, std::min(rayleigh_time(radius, glass_like()) / 20, jkr_time(pc) / 10));
    EXPECT_EQ(fine.criterion, "approach");
    EXPECT_GT(bed.dt, 3 * fine.dt) << "the approach criterion at 1 m/s is the finer one";
    auto s = head_on(0.2, 0.1);
    const double v_fine = find_sticking_velocity(s, 1e-4);
    s.dt = bed.dt;
    const double v_bed = find_sticking_velocity(s, 1e-4);
    EXPECT_NEAR(v_bed, v_fine, 0.005 * v_fine);
    for (double ratio : {1.5, 3.0, 10.0, 30.0}) {
        auto a = head_on(0.2, ratio * v_fine), b = a;
        b.dt = bed.dt;
        EXPECT_NEAR(run_collision(b).restitution, run_collision(a).restitution, 0.01) << "v/v_s " << ratio;
    }
}
