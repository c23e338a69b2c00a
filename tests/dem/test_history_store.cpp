// The pair-keyed history store and a sphere rolling on the floor (wall tangential law).
#include <gtest/gtest.h>

#include "dem/contact_history_store.hpp"
#include "dem/few_body.hpp"
#include "dem/jkr.hpp"
#include "dem/time_step.hpp"
#include "reference_case.hpp"

using namespace sizetopo::dem;
using namespace sizetopo::dem::testing;
using sizetopo::Vec3;

TEST(ContactHistoryStore, KeepsBondedHistoriesAcrossRebuilds) {
    ContactHistoryStore store;
    const ContactModel model(ContactOptions{}, glass_like());
    const auto pc = model.pair(radius, mass(), radius, mass());
    // Bond particles 3 and 7 and load the spring, then "rebuild": look the pair up again.
    ContactHistory& h = store.at(ContactHistoryStore::pair_key(3, 7));
    for (int n = 0; n < 10; ++n)
        model.evaluate_pair(pc, Vec3(2 * radius - pc.critical_overlap, 0, 0), Vec3::Zero(), Vec3::Zero(),
                            Vec3(0, 1e-3, 0), Vec3::Zero(), h, 1e-9);
    store.at(ContactHistoryStore::pair_key(1, 2));  // a neighbour that never touched
    store.at(ContactHistoryStore::wall_key(3, 0)).touching = true;
    EXPECT_EQ(store.size(), 3u);
    EXPECT_EQ(store.erase_untouched(), 1u);
    const ContactHistory* again = store.find(ContactHistoryStore::pair_key(3, 7));
    ASSERT_NE(again, nullptr);
    EXPECT_TRUE(again->touching);
    EXPECT_NEAR(again->sliding.norm(), 10 * 1e-3 * 1e-9, 1e-20);
    EXPECT_EQ(store.find(ContactHistoryStore::pair_key(1, 2)), nullptr);
    EXPECT_NE(ContactHistoryStore::wall_key(3, 0), ContactHistoryStore::pair_key(3, 0));
}

TEST(Wall, SlidingSphereEndsRollingAtTheMomentumBalanceSpeed) {
    // A sphere resting on the floor, launched sideways without spin, no rolling resistance:
    // friction impulse J gives m(v0 − v) = J and I ω = J l, and it ends rolling (v = l ω), so
    // v = v0/(1 + I/(m l²)) — 5/7 v0 for l = r; here l = r − δ (contact-point lever arm).
    ContactOptions o;
    o.damping_alpha = 0.3;
    o.rolling = "none";
    const ContactModel model(o, glass_like());
    const auto pc = model.wall(radius, mass());
    const double g = 9.81;
    double lo = 1.0, hi = 2.0;  // static overlap: 4F_C(x³ − x^{3/2}) = mg
    for (int i = 0; i < 200; ++i) ((pc.pulloff_force * jkr::force_ratio(0.5 * (lo + hi)) < mass() * g) ? lo : hi) = 0.5 * (lo + hi);
    const double delta = pc.critical_overlap * jkr::overlap_ratio(0.5 * (lo + hi));
    const double v0 = 1e-3;
    FewBodySystem sys(model, default_time_step(model, pc, radius, v0).dt, Vec3(0, 0, -g));
    sys.add_particle(Vec3(0, 0, radius - delta), Vec3(v0, 0, 0), Vec3::Zero(), radius);
    sys.add_wall(Wall{});
    sys.start();
    while (sys.time() < 400 * jkr_time(pc)) sys.step();
    const auto& p = sys.particles();
    const double lever = radius - sys.wall_contact(0, 0).overlap;
    const double expected = v0 / (1 + 0.4 * radius * radius / (lever * lever));
    EXPECT_NEAR(p.velocity[0].x(), expected, 1e-4 * expected);
    EXPECT_NEAR(p.velocity[0].x(), 5.0 / 7.0 * v0, 3e-3 * v0);
    // Rolling without slip: contact point at rest (ω along +y for motion along +x on a floor).
    EXPECT_NEAR(p.velocity[0].x() - lever * p.angular_velocity[0].y(), 0.0, 1e-4 * v0);
    EXPECT_NEAR(p.velocity[0].z(), 0.0, 1e-6 * v0);
}

TEST(Wall, RollingResistanceHoldsASlowRollerElastically) {
    // With rolling resistance a slow roller (rolling energy ≪ ½(k_R/R)(θ_crit R)², the elastic
    // rolling energy at the cap) is caught by the rolling spring: it turns back within the cap
    // length θ_crit R instead of rolling on, and its energy never grows. (The seed has no rolling
    // dashpot, so the oscillation decays only through the sliding dashpot.)
    ContactOptions o;
    o.damping_alpha = 0.3;
    const ContactModel model(o, glass_like());
    const auto pc = model.wall(radius, mass());
    const double v0 = 1e-4;
    FewBodySystem sys(model, default_time_step(model, pc, radius, v0).dt, Vec3::Zero());
    sys.add_particle(Vec3(0, 0, radius - jkr::overlap_ratio_zero_force * pc.critical_overlap), Vec3(v0, 0, 0),
                     Vec3(0, v0 / radius, 0), radius);
    sys.add_wall(Wall{});
    sys.start();
    const double e0 = sys.kinetic_energy() + sys.contact_energy();
    double x_max = 0, v_min = v0, e_max = e0;
    while (sys.time() < 2000 * jkr_time(pc)) {
        sys.step();
        x_max = std::max(x_max, sys.particles().position[0].x());
        v_min = std::min(v_min, sys.particles().velocity[0].x());
        e_max = std::max(e_max, sys.kinetic_energy() + sys.contact_energy());
    }
    EXPECT_LT(v_min, 0.0);                                 // it turned back
    EXPECT_LT(x_max, 0.01 * pc.effective_radius);          // within the elastic range θ_crit R
    // The Kuhn–Bagi term (½ v_s at a wall) stretches the rolling spring by slip, which no force
    // pays for, so energy is conserved only to a small fraction of the rolling energy (0.2 % here;
    // exactly with --rolling-velocity wang).
    const double kinetic0 = 0.5 * 1.4 * mass() * v0 * v0;
    EXPECT_LE(e_max, e0 + 1e-2 * kinetic0);
}
