// Few-body dynamics: resting spheres under gravity, energy and momentum balance (§6 c, d, f).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/few_body.hpp"
#include "dem/jkr.hpp"
#include "dem/time_step.hpp"
#include "reference_case.hpp"

using namespace sizetopo::dem;
using namespace sizetopo::dem::testing;
using sizetopo::Vec3;

namespace {
// Static equilibrium 4F_C(x³ − x^{3/2}) = m g on the stable branch, by bisection (§6 d).
double equilibrium_overlap(const PairCoefficients& pc, double weight) {
    double lo = 1.0, hi = 2.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (pc.pulloff_force * jkr::force_ratio(mid) < weight ? lo : hi) = mid;
    }
    return pc.critical_overlap * jkr::overlap_ratio(0.5 * (lo + hi));
}
double default_dt(const ContactModel& model, const PairCoefficients& pc) {
    return default_time_step(model, pc, radius, 0.0).dt;
}
}  // namespace

TEST(Resting, SphereOnAFixedSphereSettlesAtThePredictedOverlap) {
    const double printed[] = {2.19557e-8, 2.45945e-8};  // reference §6 d
    int k = 0;
    for (double g : {9.81, 1e4}) {
        ContactOptions o;
        o.damping_alpha = 0.3;
        const ContactModel model(o, glass_like());
        const auto pc = model.pair(radius, mass(), radius, mass());
        FewBodySystem sys(model, default_dt(model, pc), Vec3(0, 0, -g));
        sys.add_particle(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), radius, true);
        sys.add_particle(Vec3(0, 0, 2 * radius), Vec3::Zero(), Vec3::Zero(), radius);  // δ = 0, v = 0
        sys.start();
        while (sys.time() < 300 * jkr_time(pc)) sys.step();
        const double delta = sys.pair_contact(0, 1).overlap;
        const double predicted = equilibrium_overlap(pc, mass() * g);
        EXPECT_NEAR(delta, predicted, 1e-6 * predicted) << "g = " << g;
        EXPECT_NEAR(predicted, printed[k], 1e-5 * printed[k]);
        EXPECT_LT(sys.particles().velocity[1].norm(), 1e-6);
        EXPECT_LT(sys.particles().angular_velocity[1].norm(), 1e-6);
        EXPECT_NEAR(sys.particles().position[1].x(), 0.0, 1e-18);
        ++k;
    }
}

TEST(Resting, SphereOnTheFloorSettlesAtThePredictedOverlap) {
    const double printed[] = {1.742523e-8, 1.848562e-8};  // reference §6 d
    int k = 0;
    for (double g : {9.81, 1e4}) {
        ContactOptions o;
        o.damping_alpha = 0.3;
        const ContactModel model(o, glass_like());
        const auto pc = model.wall(radius, mass());
        FewBodySystem sys(model, default_dt(model, pc), Vec3(0, 0, -g));
        sys.add_particle(Vec3(0, 0, radius), Vec3::Zero(), Vec3::Zero(), radius);
        sys.add_wall(Wall{});
        sys.start();
        while (sys.time() < 300 * jkr_time(pc)) sys.step();
        const double delta = sys.wall_contact(0, 0).overlap;
        const double predicted = equilibrium_overlap(pc, mass() * g);
        EXPECT_NEAR(delta, predicted, 1e-6 * predicted) << "g = " << g;
        EXPECT_NEAR(predicted, printed[k], 1e-6 * printed[k]);
        EXPECT_LT(sys.particles().velocity[0].norm(), 1e-6);
        ++k;
    }
}

namespace {
struct Trace {
    double e0 = 0, e_max = 0, e_final = 0, kinetic_final = 0;
    double momentum_error = 0, angular_momentum_error = 0, drift_in_contact = 0, wobble_in_contact = 0;
    bool separated = false;
};
// Runs an isolated system until every contact has formed and broken again (or `max_steps`),
// recording total energy (kinetic + contact) and the momentum balances.
// `drift_floor`: steps whose pair (0, 1) overlap is below it are left out of the drift (the
// turning point δ → −δ_C, where dF/dδ → ∞ and the Verlet error peaks).
Trace run_free(FewBodySystem& sys, long max_steps, double momentum_scale, double angular_scale,
               double drift_floor = -1e300) {
    sys.start();
    Trace t;
    t.e0 = t.e_max = sys.kinetic_energy() + sys.contact_energy();
    const Vec3 p0 = sys.momentum(), l0 = sys.angular_momentum();
    bool touched = false;
    double e_touch = -1;
    for (long n = 0; n < max_steps; ++n) {
        sys.step();
        const double e = sys.kinetic_energy() + sys.contact_energy();
        t.e_max = std::max(t.e_max, e);
        t.momentum_error = std::max(t.momentum_error, (sys.momentum() - p0).norm() / momentum_scale);
        t.angular_momentum_error = std::max(t.angular_momentum_error, (sys.angular_momentum() - l0).norm() / angular_scale);
        const bool active = sys.active_contacts() > 0;
        if (active && e_touch < 0) e_touch = e;
        if (active) {
            t.wobble_in_contact = std::max(t.wobble_in_contact, std::abs(e - e_touch) / t.e0);
            if (sys.pair_contact(0, 1).overlap > drift_floor)
                t.drift_in_contact = std::max(t.drift_in_contact, std::abs(e - e_touch) / t.e0);
        }
        touched = touched || active;
        if (touched && !active) {
            t.separated = true;
            break;
        }
    }
    t.e_final = sys.kinetic_energy() + sys.contact_energy();
    t.kinetic_final = sys.kinetic_energy();
    return t;
}
}  // namespace

TEST(EnergyBalance, JkrHeadOnLosesExactlyTheHysteresisArea) {
    // §6 c ii: E = ½m*δ̇² + U(δ) constant during contact (drift ≤ 1e-4 at Δt = T_R/50); at rupture
    // KE_out = KE_in − W_s, up to the work of the last step beyond −δ_C (≤ (5/9)F_C v_out Δt).
    const ContactModel model(undamped(), glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    const double dt = rayleigh_time(radius, glass_like()) / 50;
    const double w_s = pc.pulloff_force * pc.critical_overlap *
                       (jkr::energy_ratio(jkr::x_rupture_marshall) - jkr::energy_ratio(jkr::x_touch));
    for (double v : {0.1, 0.3, 1.0}) {
        Trace trace[2];
        for (int k = 0; k < 2; ++k) {
            const double h = dt / (1 << k);
            FewBodySystem sys(model, h, Vec3::Zero());
            sys.add_particle(Vec3(-1.5 * v * h, 0, 0), Vec3(0.5 * v, 0, 0), Vec3::Zero(), radius);
            sys.add_particle(Vec3(2 * radius + 1.5 * v * h, 0, 0), Vec3(-0.5 * v, 0, 0), Vec3::Zero(), radius);
            trace[k] = run_free(sys, 1000000, mass() * v, mass() * v * radius, -0.9 * pc.critical_overlap);
            ASSERT_TRUE(trace[k].separated);
        }
        const auto& t = trace[0];
        EXPECT_LE(t.drift_in_contact, 1e-4) << v;
        // Near the turning point the error is larger but still second order in Δt.
        EXPECT_LE(t.wobble_in_contact, 2e-4) << v;
        EXPECT_LE(trace[1].wobble_in_contact, t.wobble_in_contact / 3) << v;
        const double v_out = std::sqrt(2 * t.kinetic_final / pc.effective_mass);
        // A force jump ΔF crossed at speed u within one step does at most ΔF u Δt of spurious
        // work: the snap-in (8/9 F_C at v) and the rupture (5/9 F_C at v_out).
        const double bound = (8.0 / 9.0 * v + 5.0 / 9.0 * v_out) * pc.pulloff_force * dt;
        EXPECT_NEAR(t.kinetic_final, t.e0 - w_s, bound) << v;
        EXPECT_LE(t.momentum_error, 1e-13);
    }
}

TEST(EnergyBalance, ObliqueImpactWithFrictionRollingAndSpinNeverGainsEnergy) {
    // §6 c iii and f: α = 0, friction, twisting and rolling active; total energy (kinetic +
    // normal + springs) must not grow, momentum and angular momentum are conserved.
    const double r2 = 7e-6;  // unequal radii exercise the Kuhn–Bagi term
    for (double angle : {20.0, 45.0, 70.0}) {
        const ContactModel model(undamped(), glass_like());
        const double v = 0.5, m2 = sphere_mass(r2, 2500);
        const auto pc = model.pair(radius, mass(), r2, m2);
        const double dt = default_time_step(model, pc, r2, v).dt;
        const double a = angle * std::numbers::pi / 180;
        const Vec3 v_rel(v * std::cos(a), v * std::sin(a), 0);
        const Vec3 v1 = m2 / (mass() + m2) * v_rel, v2 = v1 - v_rel;
        FewBodySystem sys(model, dt, Vec3::Zero());
        sys.add_particle(-2.5 * dt * v1, v1, Vec3(2e3, -1e3, 3e4), radius);
        sys.add_particle(Vec3(radius + r2, 0, 0) - 2.5 * dt * v2, v2, Vec3(0, 5e3, -1e4), r2);
        const auto t = run_free(sys, 1000000, mass() * v, mass() * v * radius);
        ASSERT_TRUE(t.separated) << angle;
        // The Verlet shadow energy wobbles by O(Δt²); a sign error in a spring reset would add
        // energy at the rate of the slip, many orders above this bound.
        EXPECT_LE(t.e_max, t.e0 * (1 + 1e-4)) << angle;
        EXPECT_LT(t.e_final, t.e0) << angle;
        EXPECT_LE(t.momentum_error, 1e-13) << angle;
        EXPECT_LE(t.angular_momentum_error, 1e-12) << angle;
    }
}

TEST(EnergyBalance, AngularMomentumWithRadiusLeverArmIsOffOnlyByOrderOverlap) {
    // With lever arm r (Marshall) the sliding force pair has a moment δ n × F_s, so angular
    // momentum drifts by at most ∫δ|F_s|dt ≤ δ_max F_s,max t_contact; with r − δ/2 it is exact.
    auto o = undamped();
    o.lever_arm = LeverArm::radius;
    const ContactModel model(o, glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    const double v = 0.5, dt = default_time_step(model, pc, radius, v).dt;
    const Vec3 v_rel(v * std::cos(0.8), v * std::sin(0.8), 0);
    FewBodySystem sys(model, dt, Vec3::Zero());
    sys.add_particle(-1.25 * dt * v_rel, 0.5 * v_rel, Vec3::Zero(), radius);
    sys.add_particle(Vec3(2 * radius, 0, 0) + 1.25 * dt * v_rel, -0.5 * v_rel, Vec3::Zero(), radius);
    const double l_scale = mass() * v * radius;
    const auto t = run_free(sys, 1000000, mass() * v, l_scale);
    ASSERT_TRUE(t.separated);
    EXPECT_GT(t.angular_momentum_error, 1e-9);  // visible ...
    EXPECT_LT(t.angular_momentum_error, 1e-2);  // ... but O(δ/r)
}

TEST(FewBody, ThreeBodyClusterConservesMomentumAndAngularMomentum) {
    ContactOptions o;
    o.damping_alpha = 0.2;
    const ContactModel model(o, glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    const double v = 0.3, dt = default_time_step(model, pc, radius, v).dt;
    FewBodySystem sys(model, dt, Vec3::Zero());
    sys.add_particle(Vec3(0, 0, 0), Vec3(v, 0.1 * v, 0), Vec3(0, 0, 1e4), radius);
    sys.add_particle(Vec3(2 * radius + 2e-8, 0.3 * radius, 0), Vec3(-v, 0, 0.05 * v), Vec3::Zero(), radius);
    sys.add_particle(Vec3(radius, 1.9 * radius, 0.2 * radius), Vec3(0, -v, 0), Vec3(3e3, 0, 0), 0.8 * radius);
    sys.start();
    const Vec3 p0 = sys.momentum(), l0 = sys.angular_momentum();
    long contacts = 0;
    for (int n = 0; n < 3000; ++n) {
        sys.step();
        contacts += sys.active_contacts();
    }
    EXPECT_GT(contacts, 0);
    EXPECT_LE((sys.momentum() - p0).norm(), 1e-13 * mass() * v);
    EXPECT_LE((sys.angular_momentum() - l0).norm(), 1e-12 * mass() * v * radius);
}

TEST(FewBody, SynchronizedHistoryGivesTheSameObliqueCollisionToOrderDt) {
    // Regression of the synchronized-velocity option (reference §2.6): same physics, springs
    // fed with full-step velocity estimates; outcomes agree to O(Δt).
    double e[2];
    for (int k = 0; k < 2; ++k) {
        ContactOptions o;
        o.synchronized_history = k == 1;
        const ContactModel model(o, glass_like());
        const auto pc = model.pair(radius, mass(), radius, mass());
        const double v = 0.5, dt = default_time_step(model, pc, radius, v).dt;
        const Vec3 v_rel(v * std::cos(0.6), v * std::sin(0.6), 0);
        FewBodySystem sys(model, dt, Vec3::Zero());
        sys.add_particle(-1.25 * dt * v_rel, 0.5 * v_rel, Vec3::Zero(), radius);
        sys.add_particle(Vec3(2 * radius, 0, 0) + 1.25 * dt * v_rel, -0.5 * v_rel, Vec3::Zero(), radius);
        const auto t = run_free(sys, 1000000, mass() * v, mass() * v * radius);
        ASSERT_TRUE(t.separated);
        e[k] = t.kinetic_final / t.e0;
    }
    EXPECT_NEAR(e[0], e[1], 0.01 * e[0]);
    EXPECT_NE(e[0], e[1]);
}
