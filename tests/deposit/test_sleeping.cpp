// Sleeping (System::sleep, Parameters::sleeping): a sleeper stays exactly where it is; it wakes
// when one of its contacts with an awake sphere forms or breaks, or when an awake sphere touching
// it is faster than the wake speed, and not when a slower one keeps touching it; a deposition
// that sleeps ends with the structure of one that integrates everything to the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "dem/units.hpp"
#include "deposit/deposition.hpp"
#include "deposit/system.hpp"
#include "small_deposition.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;
using fixtures::contact_pairs;
using fixtures::small_adhesive;

namespace {
/// One sphere of radius 1 settled on the adhesive floor (no gravity: adhesion holds it), asleep.
System sleeping_sphere_on_the_floor() {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, units.scale(dem::Material{}));
    System s(model, PeriodicBox{12, 12}, 0.002, Vec3::Zero(), 0.3, true);
    s.add_particle({6, 6, 1.0}, {0, 0, -0.01}, Vec3::Zero(), 1.0);
    s.start();
    s.set_settling_damping(0.7);
    for (int k = 0; k < 20000; ++k) s.step();
    s.set_settling_damping(0.0);
    s.sleep({0});
    return s;
}
}  // namespace

TEST(Sleeping, ASleeperStaysBitForBitWhereItIs) {
    auto s = sleeping_sphere_on_the_floor();
    ASSERT_EQ(s.floor_contacts(), 1u);
    ASSERT_EQ(s.sleeping(), 1u);
    const Vec3 x = s.particles().position[0];
    for (int k = 0; k < 5000; ++k) s.step();
    EXPECT_EQ(s.particles().position[0], x);
    EXPECT_EQ(s.particles().velocity[0], Vec3::Zero());
    EXPECT_EQ(s.kinetic_energy(), 0.0);
    EXPECT_EQ(s.contact_count()[0], 1u);
}

namespace {
/// The sleeper of sleeping_sphere_on_the_floor() with a second sphere stuck on its top (awake),
/// the sleeper put back to sleep after the new contact formed.
System sleeper_under_an_awake_sphere() {
    auto s = sleeping_sphere_on_the_floor();
    s.set_wake_speed(0.1);
    const Vec3 x = s.particles().position[0];
    s.add_particle(x + Vec3(0, 0, 1.999), Vec3::Zero(), Vec3::Zero(), 1.0);
    for (int k = 0; k < 5000; ++k) s.step();
    s.sleep({0});
    return s;
}
}  // namespace

TEST(Sleeping, AContactFormingWakesTheSleeper) {
    // A sphere landing on the sleeper, even slower than the wake speed, changes its contacts.
    auto s = sleeping_sphere_on_the_floor();
    s.set_wake_speed(0.1);
    const Vec3 x = s.particles().position[0];
    s.add_particle(x + Vec3(0, 0, 2.5), {0, 0, -0.02}, Vec3::Zero(), 1.0);
    while (s.contact_count()[1] == 0) {
        ASSERT_EQ(s.asleep()[0], 1);
        ASSERT_EQ(s.particles().position[0], x);
        s.step();
    }
    EXPECT_EQ(s.asleep()[0], 0);
}

TEST(Sleeping, AFastNeighbourWakesTheSleeperAndASlowOneDoesNot) {
    for (const double speed : {0.5, 0.02}) {
        auto s = sleeper_under_an_awake_sphere();
        ASSERT_EQ(s.contact_count()[1], 1u);
        const Vec3 x = s.particles().position[0];
        for (int k = 0; k < 20; ++k) {  // the neighbour slides across the sleeper's top
            s.particles().velocity[1] = Vec3(speed, 0, 0);
            s.step();
        }
        ASSERT_EQ(s.contact_count()[1], 1u) << "speed " << speed;
        if (speed > 0.1) {
            EXPECT_EQ(s.asleep()[0], 0) << "neighbour at " << speed;
        } else {
            EXPECT_EQ(s.asleep()[0], 1) << "neighbour at " << speed;
            EXPECT_EQ(s.particles().position[0], x);
        }
    }
}

TEST(Sleeping, ASleeperWakesWhenAContactWithAnAwakeSphereBreaks) {
    // The sphere stuck on the sleeper's top is pulled away slower than the wake speed: when the
    // neck breaks, the sleeper's contacts are no longer those it fell asleep with, and it wakes.
    auto s = sleeper_under_an_awake_sphere();
    ASSERT_EQ(s.contact_count()[1], 1u);
    bool broke = false;
    for (int k = 0; k < 200000 && !broke; ++k) {
        ASSERT_EQ(s.asleep()[0], 1);
        s.particles().velocity[1] = Vec3(0, 0, 0.02);
        s.step();
        broke = s.contact_count()[1] == 0;
    }
    ASSERT_TRUE(broke);
    EXPECT_EQ(s.asleep()[0], 0);
}

TEST(Sleeping, ADepositionThatSleepsHasThePackingOfOneThatIntegratesEverything) {
    // The 60-sphere bed of the rest test, four seeds with sleeping (the default: fill damping,
    // closed-form flight, skipped idle time) and four without. A deposition is chaotic, so the
    // two differ sphere by sphere; their φ and Z must agree within the seed-to-seed spread:
    // |Δ mean| below three standard errors of the difference (measured in docs/notes).
    std::vector<double> phi[2], z[2];
    for (int mode = 0; mode < 2; ++mode)
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            auto p = small_adhesive(60, 8);
            p.max_steps = 200000;
            p.seed = seed;
            p.sleeping = mode == 0;
            Deposition d(p);
            ASSERT_EQ(d.run(RunControl{}), StopReason::rest) << "seed " << seed << " mode " << mode;
            const auto b = d.bulk();
            phi[mode].push_back(b.phi);
            z[mode].push_back(b.z_mean);
        }
    auto mean = [](const std::vector<double>& v) { double s = 0; for (double x : v) s += x; return s / double(v.size()); };
    auto var = [&](const std::vector<double>& v) {
        const double m = mean(v);
        double s = 0;
        for (double x : v) s += (x - m) * (x - m);
        return s / double(v.size() - 1);
    };
    for (auto* q : {phi, z}) {
        const double diff = mean(q[0]) - mean(q[1]);
        const double se = std::sqrt(var(q[0]) / 4 + var(q[1]) / 4);
        EXPECT_LT(std::abs(diff), 3 * se + 1e-3) << (q == phi ? "phi" : "Z") << ": sleeping " << mean(q[0])
                                                 << ", integrating everything " << mean(q[1]);
    }
}

TEST(Sleeping, InterruptedWhileSomeSleepThenResumedEndsBitwiseIdentical) {
    auto p = small_adhesive(60, 8);
    p.max_steps = 80000;
    Deposition whole(p);
    ASSERT_EQ(whole.run(RunControl{}), StopReason::rest);
    // The first check at which part of the bed sleeps, found on a third run.
    Deposition probe(p);
    RunControl control;
    std::int64_t stop = 0;
    for (std::int64_t step = p.check_every; step < whole.step() && stop == 0; step += p.check_every) {
        control.stop_after_step = step;
        probe.run(control);
        if (probe.system().sleeping() > 0 && probe.system().sleeping() < probe.system().particles().size())
            stop = step + p.check_every / 2;
    }
    ASSERT_GT(stop, 0) << "no check with some spheres asleep and some awake before rest";
    const std::string path = testing::TempDir() + "deposit_sleeping_resume_test.ckpt.h5";
    Deposition first(p);
    control.checkpoint = path;
    control.stop_after_step = stop;
    ASSERT_EQ(first.run(control), StopReason::interrupted);
    auto resumed = Deposition::resume(path);
    EXPECT_EQ(resumed->system().sleeping(), first.system().sleeping());
    resumed->run(RunControl{});
    std::remove(path.c_str());
    EXPECT_EQ(resumed->step(), whole.step());
    const auto &a = whole.system().particles(), &b = resumed->system().particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.position[i], b.position[i]) << i;
        EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
    }
}
