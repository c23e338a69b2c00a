// Paying only for the spheres that move: closed-form flight (flight.hpp), the column heights
// that say when a falling sphere joins, the wake-on-force rule, sleeping during the fill and the
// skipped idle time, checked against integrating everything.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.hpp"
#include "dem/units.hpp"
#include "deposit/deposition.hpp"
#include "deposit/flight.hpp"
#include "deposit/system.hpp"
#include "small_deposition.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;
using fixtures::small_adhesive;

TEST(Flight, ClosedFormIsTheVelocityVerletTrajectory) {
    // A free sphere under gravity integrated by the System against the closed form: equal to
    // rounding at every step (velocity Verlet is exact for a constant force).
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, units.scale(dem::Material{}));
    const double dt = 0.01, g = 0.3, u0 = 2.0;
    System s(model, PeriodicBox{10, 10}, dt, Vec3(0, 0, -g), 0.3, false);
    const Vec3 x0(3, 4, 500);
    s.add_particle(x0, Vec3(0, 0, -u0), Vec3::Zero(), 1.0);
    s.start();
    const Flights flights(u0, g, dt);
    const FallingSphere f{0, x0, 1.0, 7};
    for (int k = 1; k <= 4000; ++k) {
        s.step();
        if (k % 500 != 0) continue;
        const Vec3 x = flights.position(f, 7 + k), v = flights.velocity(f, 7 + k);
        EXPECT_NEAR(s.particles().position[0].z(), x.z(), 1e-12 * x0.z()) << k;
        EXPECT_NEAR(s.particles().velocity[0].z(), v.z(), 1e-12 * std::abs(v.z())) << k;
        EXPECT_EQ(s.particles().position[0].x(), x.x());
    }
}

TEST(Flight, StepReachingIsTheFirstStepAtTheHeightAtMostOneEarly) {
    const Flights flights(1.5, 0.2, 0.003);
    for (const double h : {0.0, 10.0, 99.0, 150.0}) {
        const FallingSphere f{0, Vec3(1, 1, 100), 0.7, 1000};
        const std::int64_t s = flights.step_reaching(f, h, 0);
        const double bottom = [&](std::int64_t k) { return flights.position(f, k).z() - f.radius; }(s);
        if (h >= 100 - 0.7) {
            EXPECT_EQ(s, 0) << "already below: the step asked from";
            continue;
        }
        EXPECT_GT(flights.position(f, s - 1).z() - f.radius, h) << h;
        EXPECT_LE(flights.position(f, s + 1).z() - f.radius, h) << h;
        EXPECT_NEAR(bottom, h, 1.5 * 0.003 * 30) << h;  // within a step's fall (speed < 30)
    }
}

TEST(Flight, ColumnHeightsGiveExactlyTheHighestHeightWithinReach) {
    // Random spheres on a periodic footprint; for random falling spheres, below() equals the
    // brute-force maximum over all spheres of the height at which the falling one comes within
    // the reach (and the floor's r + reach), for a footprint wider and narrower than the span.
    for (const double edge : {10.0, 3.0}) {
        const PeriodicBox box{edge, 0.8 * edge};
        const double r_max = 1.6, reach = 0.3;
        ColumnHeights columns(box.lx, box.ly, 1.0, r_max);
        Rng rng(7, 1);
        std::vector<Vec3> x;
        std::vector<double> r;
        for (int k = 0; k < 200; ++k) {
            x.emplace_back(box.lx * rng.uniform(), box.ly * rng.uniform(), 20 * rng.uniform());
            r.push_back(0.2 + 1.4 * rng.uniform());
            columns.add(x.back(), r.back());
        }
        int above_floor = 0;
        for (int t = 0; t < 2000; ++t) {
            const Vec3 f(box.lx * rng.uniform(), box.ly * rng.uniform(), 50);
            const double rf = 0.2 + 1.4 * rng.uniform();
            double expected = rf + reach;
            for (std::size_t j = 0; j < x.size(); ++j) {
                const Vec3 d = box.separation(f, x[j]);
                const double R = rf + r[j] + reach, d2 = d.x() * d.x() + d.y() * d.y();
                if (d2 < R * R) expected = std::max(expected, x[j].z() + std::sqrt(R * R - d2));
            }
            EXPECT_DOUBLE_EQ(columns.below(box, f, rf, reach), expected) << edge << " " << t;
            above_floor += expected > rf + reach;
        }
        EXPECT_GT(above_floor, 1500);
    }
    const PeriodicBox box{10, 10};
    EXPECT_EQ(ColumnHeights(10, 10, 1.0, 1).below(box, Vec3(5, 5, 0), 0.5, 0.3), 0.8) << "an empty grid: the floor";
}

namespace {
/// One sphere on the adhesive floor, at rest and asleep, with a second one stuck on its top
/// (awake, no gravity, held by adhesion).
System stack_of_two(double wake_force) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, units.scale(dem::Material{}));
    System s(model, PeriodicBox{12, 12}, 0.002, Vec3::Zero(), 0.3, true);
    s.add_particle({6, 6, 1.0}, Vec3::Zero(), Vec3::Zero(), 1.0);
    s.add_particle({6, 6, 2.999}, Vec3::Zero(), Vec3::Zero(), 1.0);
    s.start();
    s.set_settling_damping(0.7);
    for (int k = 0; k < 30000; ++k) s.step();
    s.set_settling_damping(0.0);
    s.set_wake_speed(10.0);  // only the force rule can wake it
    s.set_wake_force(wake_force);
    s.sleep({0});
    return s;
}
}  // namespace

TEST(Sleeping, APushWithoutANewContactWakesTheSleeperByItsForce) {
    // The top sphere is pushed down slowly (below the wake speed, its contact kept): the force on
    // the sleeper rises; past the stated fraction of its capacity it wakes, and not before.
    for (const double fraction : {0.05, 1e9}) {
        auto s = stack_of_two(fraction);
        ASSERT_EQ(s.contact_count()[1], 1u);
        bool woke = false;
        for (int k = 0; k < 3000 && !woke; ++k) {
            s.particles().velocity[1] = Vec3(0, 0, -0.05);
            s.step();
            woke = s.asleep()[0] == 0;
        }
        ASSERT_EQ(s.contact_count()[1], 1u);
        EXPECT_EQ(woke, fraction < 1) << "wake-force fraction " << fraction;
    }
}

TEST(Deposit, TheFillSleepsAndFallsInClosedFormSkippingIdleTime) {
    // A dilute feed on a small footprint: spheres land one by one on a bed that sleeps; the time
    // between a sphere falling asleep and the next one coming within reach is skipped.
    auto p = small_adhesive(20, 8);
    p.feed_fraction = 0.002;
    p.max_steps = 3000000;
    p.sleep_speed = 1e-2;  // the fast settings (docs/deposit.md): the machinery, not the default
    p.wake_speed = 5e-2;
    p.fill_damping = 0.7;
    Deposition d(p);
    ASSERT_EQ(d.run(RunControl{}), StopReason::rest);
    EXPECT_GT(d.skipped_steps(), d.step() / 4) << "idle time skipped";
    EXPECT_LT(d.particle_steps(), d.released_particle_steps() / 3) << "integrated far fewer than released";
    const auto& q = d.packing().parameters;
    EXPECT_EQ(q.number("particle_steps"), double(d.particle_steps()));
    EXPECT_EQ(q.number("skipped_steps"), double(d.skipped_steps()));
}

TEST(Deposit, TheFeedKeepsItsTimesWhenIdleTimeIsSkipped) {
    // The insertion count at every check is the same with and without sleeping, closed-form
    // flight and skipping, up to the last insertion: the protocol is unchanged.
    auto p = small_adhesive(12, 8);
    p.feed_fraction = 0.002;
    p.max_steps = 3000000;
    p.observable_samples = 0;   // every check's sample, compared one by one
    Deposition fast(p);
    fast.run(RunControl{});
    auto q = p;
    q.sleeping = false;
    Deposition full(q);
    full.run(RunControl{});
    const auto a = fast.packing().observables.at("inserted"), b = full.packing().observables.at("inserted");
    const auto ta = fast.packing().observables.at("time"), tb = full.packing().observables.at("time");
    std::size_t compared = 0;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()) && b[k] < double(p.n); ++k, ++compared) {
        ASSERT_EQ(ta[k], tb[k]) << k;
        EXPECT_EQ(a[k], b[k]) << "check " << k;
    }
    EXPECT_GT(compared, 100u);
}

TEST(Deposit, ClosedFormFlightArrivesWhereTheIntegratedFlightArrives) {
    // Up to the first impact the two runs differ by rounding only: at step 1500 the first sphere
    // has joined the system 0.3 r_p0 above the floor (in closed form until step ~1350, then
    // integrated) and agrees with the sphere integrated from its release to 1e-9 r_p0.
    auto p = small_adhesive(3, 8);
    p.feed_fraction = 0.002;
    auto q = p;
    q.sleeping = false;
    Deposition a(p), b(q);
    RunControl control;
    control.stop_after_step = 1500;
    a.run(control);
    b.run(control);
    ASSERT_EQ(a.step(), b.step());
    const auto sa = a.spheres(), sb = b.spheres();
    ASSERT_EQ(sa.radius.size(), sb.radius.size());
    for (std::size_t k = 0; k < sa.radius.size(); ++k) {
        EXPECT_LT((sa.position[k] - sb.position[k]).norm(), 1e-9) << k;
        EXPECT_LT((sa.velocity[k] - sb.velocity[k]).norm(), 1e-9) << k;
    }
    EXPECT_EQ(a.system().particles().size(), 1u) << "the first sphere joined, in reach of the floor";
    EXPECT_EQ(a.system().contact_count()[0], 0u) << "before its impact";
}

TEST(Deposit, InterruptedDuringTheFillThenResumedEndsBitwiseIdentical) {
    // Checkpoints taken while spheres fall in closed form and part of the bed sleeps.
    auto p = small_adhesive(20, 8);
    p.feed_fraction = 0.01;
    p.max_steps = 3000000;
    p.sleep_speed = 1e-2;  // part of the bed asleep during the fill
    p.wake_speed = 5e-2;
    p.fill_damping = 0.7;
    Deposition whole(p);
    ASSERT_EQ(whole.run(RunControl{}), StopReason::rest);
    const std::string path = testing::TempDir() + "deposit_fill_resume_test.ckpt.h5";
    for (const std::int64_t stop : {whole.step() / 5, whole.step() / 2}) {
        Deposition first(p);
        RunControl control;
        control.checkpoint = path;
        control.stop_after_step = stop;
        ASSERT_EQ(first.run(control), StopReason::interrupted);
        auto resumed = Deposition::resume(path);
        resumed->run(RunControl{});
        std::remove(path.c_str());
        ASSERT_EQ(resumed->step(), whole.step()) << "stopped at " << stop;
        const auto a = whole.spheres(), b = resumed->spheres();
        ASSERT_EQ(a.radius.size(), b.radius.size());
        for (std::size_t i = 0; i < a.radius.size(); ++i) {
            EXPECT_EQ(a.position[i], b.position[i]) << i << " (stopped at " << stop << ")";
            EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
        }
        EXPECT_EQ(resumed->skipped_steps(), whole.skipped_steps());
    }
}

TEST(Deposit, OneAtATimeReleasesASphereOnlyWhenTheBedIsAsleep) {
    // Stepped check by check: a sphere is released at a check exactly when nothing is awake and
    // nothing falls there, never two at once; the run cut at every check ends bitwise as the
    // uncut one, and a checkpoint resumes it (the feed mode is in the record).
    auto p = small_adhesive(8, 8);
    p.feed_one_at_a_time = true;
    p.max_steps = 3000000;
    p.sleep_speed = 1e-2;  // the fast settings: the machinery, not the default
    p.wake_speed = 5e-2;
    p.fill_damping = 0.7;
    Deposition whole(p);
    ASSERT_EQ(whole.run(RunControl{}), StopReason::rest);
    ASSERT_EQ(whole.inserted(), p.n);
    EXPECT_TRUE(std::isnan(whole.packing().parameters.number("insertion_interval").value()));
    Deposition cut(p);
    RunControl control;
    int releases = 0;
    for (std::int64_t k = 0; cut.step() < whole.step(); ++k) {
        const auto inserted = cut.inserted();
        const bool bed_asleep = cut.system().awake_count() == 0 &&
                                cut.spheres().radius.size() == cut.system().particles().size();
        control.stop_after_step = (k + 1) * p.check_every;
        cut.run(control);
        if (cut.step() < control.stop_after_step) break;  // at rest before this check
        const bool due = bed_asleep && inserted < p.n;
        ASSERT_EQ(cut.inserted() - inserted, due ? 1 : 0) << "check " << k;
        releases += due;
    }
    EXPECT_EQ(releases, p.n) << "every sphere released at a check, the first at step 0";
    ASSERT_EQ(cut.step(), whole.step());
    const auto a = whole.spheres(), b = cut.spheres();
    for (std::size_t i = 0; i < a.radius.size(); ++i) EXPECT_EQ(a.position[i], b.position[i]) << i;
    const std::string path = testing::TempDir() + "deposit_one_at_a_time.ckpt.h5";
    Deposition first(p);
    RunControl stop;
    stop.checkpoint = path;
    stop.stop_after_step = whole.step() / 2;
    ASSERT_EQ(first.run(stop), StopReason::interrupted);
    auto resumed = Deposition::resume(path);
    resumed->run(RunControl{});
    std::remove(path.c_str());
    EXPECT_TRUE(resumed->parameters().feed_one_at_a_time);
    ASSERT_EQ(resumed->step(), whole.step());
    const auto c = resumed->spheres();
    for (std::size_t i = 0; i < a.radius.size(); ++i) EXPECT_EQ(a.position[i], c.position[i]) << i;
}

TEST(Deposit, ThePackingKeepsAThinnedSeriesOfTheObservablesAndTheLast) {
    // Every check's samples with --observable-samples 0; at most 20 with 20: every k-th of the
    // same samples and the last (the state at rest), the stride recorded in steps.
    auto p = small_adhesive(12, 8);
    p.observable_samples = 0;
    Deposition all(p);
    all.run(RunControl{});
    p.observable_samples = 20;
    Deposition thin(p);
    thin.run(RunControl{});
    const auto t = all.packing().observables.at("time"), s = thin.packing().observables.at("time");
    ASSERT_GT(t.size(), 60u);
    ASSERT_LE(s.size(), 20u);
    ASSERT_GE(s.size(), 15u);
    const double every = thin.packing().parameters.number("observables_every").value_or(0);
    const std::size_t k = std::size_t(every) / std::size_t(p.check_every);
    EXPECT_EQ(all.packing().parameters.number("observables_every").value_or(0), double(p.check_every));
    for (std::size_t i = 0; i + 1 < s.size(); ++i) EXPECT_EQ(s[i], t[i * k]) << i;
    EXPECT_EQ(s.back(), t.back());
    EXPECT_EQ(thin.packing().observables.at("kinetic_energy").size(), s.size());
    EXPECT_EQ(thin.packing().position, all.packing().position) << "the run itself is the same";
}
