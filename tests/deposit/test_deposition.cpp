// Deposition: slab volumes, rest, determinism across thread counts, bitwise resume, and the
// physics checks of issue 5 (N = 300, 10 r_p0 footprint, Ad = 12 against Ad = 0.015).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "deposit/deposition.hpp"
#include "deposit/bulk_measure.hpp"
#include "dem/jkr.hpp"
#include "io/h5.hpp"
#include "small_deposition.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;
using fixtures::contact_pairs;
using fixtures::small_adhesive;

TEST(Measure, SphereSlabVolumeIsExact) {
    const double pi = std::numbers::pi;
    EXPECT_NEAR(sphere_slab_volume(0, 1, -5, 5), 4.0 / 3.0 * pi, 1e-14);
    EXPECT_NEAR(sphere_slab_volume(0, 1, 0, 5), 2.0 / 3.0 * pi, 1e-14);
    // Cap of height h: π h² (3r − h)/3.
    const double h = 0.3;
    EXPECT_NEAR(sphere_slab_volume(2, 1, 2.7, 9), pi * h * h * (3 - h) / 3, 1e-14);
    EXPECT_EQ(sphere_slab_volume(0, 1, 2, 3), 0.0);
}

TEST(Measure, BulkOfASimpleCubicLatticeHasPhiPiOverSixAndZSix) {
    std::vector<Vec3> x;
    std::vector<double> r;
    const int n = 6, layers = 14;
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                x.emplace_back(2.0 * i + 1, 2.0 * j + 1, 2.0 * k + 1);
                r.push_back(1.0);
            }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<double> overlap;
    auto index = [&](int i, int j, int k) { return std::uint32_t((k * n + j) * n + i); };
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                pairs.push_back({index(i, j, k), index((i + 1) % n, j, k)});
                pairs.push_back({index(i, j, k), index(i, (j + 1) % n, k)});
                if (k + 1 < layers) pairs.push_back({index(i, j, k), index(i, j, k + 1)});
            }
    overlap.assign(pairs.size(), 0.0);
    const auto m = measure_bulk(x, r, 2.0 * n, 2.0 * n, pairs, overlap, 4.0);
    EXPECT_NEAR(m.bed_top, 2.0 * layers, 1e-12);
    EXPECT_NEAR(m.phi, std::numbers::pi / 6, 1e-12);  // slab [4, 24] spans whole lattice periods
    EXPECT_DOUBLE_EQ(m.z_mean, 6.0);
    EXPECT_EQ(m.without_contact, 0);
}

TEST(Measure, SpheresInFlightDoNotRaiseTheBedTop) {
    // Two touching layers on the floor and one rebounding sphere far above: the bed top is the
    // layers', and the slab measures the bed, not the empty space below the flying sphere.
    std::vector<Vec3> x;
    std::vector<double> r;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    const int n = 4;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                x.emplace_back(2.0 * i + 1, 2.0 * j + 1, 2.0 * k + 1);
                r.push_back(1.0);
            }
    for (std::uint32_t c = 0; c < std::uint32_t(n * n); ++c) pairs.push_back({c, c + std::uint32_t(n * n)});
    const std::vector<double> overlap(pairs.size(), 0.0);
    const auto settled = measure_bulk(x, r, 2.0 * n, 2.0 * n, pairs, overlap, 0.5);
    x.emplace_back(3.0, 3.0, 500.0);
    r.push_back(1.0);
    const auto with_flyer = measure_bulk(x, r, 2.0 * n, 2.0 * n, pairs, overlap, 0.5);
    EXPECT_DOUBLE_EQ(settled.bed_top, 4.0);
    EXPECT_DOUBLE_EQ(with_flyer.bed_top, settled.bed_top);
    EXPECT_DOUBLE_EQ(with_flyer.phi, settled.phi);
}

namespace {
bool same_state(const Deposition& a, const Deposition& b) {
    const auto &pa = a.system().particles(), &pb = b.system().particles();
    if (pa.size() != pb.size()) return false;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.position[i] != pb.position[i] || pa.velocity[i] != pb.velocity[i] ||
            pa.angular_velocity[i] != pb.angular_velocity[i])
            return false;
    return true;
}
}  // namespace

TEST(Deposition, ComesToRestByTheStatedCriterion) {
    // The default thresholds (KE < 1e-8 N ½m̄U0², max|v| < 1e-4 U0): the settling damping starts
    // once the network is fixed and brings the bed there in ~1e4 steps after it.
    auto p = small_adhesive(60, 8);
    ASSERT_EQ(p.rest_kinetic, 1e-8);
    ASSERT_EQ(p.rest_speed, 1e-4);
    p.max_steps = 60000;
    Deposition d(p);
    EXPECT_EQ(d.run(RunControl{}), StopReason::rest);
    EXPECT_TRUE(d.at_rest());
    // The criterion itself, re-evaluated on the final state.
    const auto& s = d.system();
    const double u0 = p.u0 / d.units().velocity();
    double mean_mass = 0;
    for (double m : s.particles().mass) mean_mass += m / double(p.n);
    EXPECT_LT(s.kinetic_energy(), p.rest_kinetic * double(p.n) * 0.5 * mean_mass * u0 * u0);
    EXPECT_LT(s.max_speed(), p.rest_speed * u0);
    for (auto c : s.contact_count()) EXPECT_GT(c, 0);
    EXPECT_GT(d.relaxation_time_si(), 0);
    EXPECT_GT(d.settling_start_si(), 0);
}

TEST(Deposition, SettlingDampsTheRingingWithoutChangingTheStructure) {
    // Without the settling damping the same bed still rings (its slowest modes have damping
    // ratios of a few 1e-3, docs/deposit.md) and is not at rest after the same number of steps;
    // with the network gate it has the same contacts, and the settled positions lie well inside
    // its ringing.
    auto p = small_adhesive(60, 8);
    p.settling_gate = SettlingGate::network;
    p.sleeping = false;  // integrate everything: the fill's damping would quieten the ringing bed too
    p.max_steps = 60000;
    Deposition settled(p);
    ASSERT_EQ(settled.run(RunControl{}), StopReason::rest);
    auto q = p;
    q.settling_damping = 0;
    q.max_steps = settled.step() + 100000;
    Deposition ringing(q);
    RunControl control;
    control.stop_after_step = settled.step();
    EXPECT_EQ(ringing.run(control), StopReason::interrupted);
    EXPECT_FALSE(ringing.at_rest());
    EXPECT_LT(ringing.settling_start_si(), 0);
    EXPECT_EQ(contact_pairs(settled), contact_pairs(ringing));
    // Positions: the ringing bed's time average over a window (at 200-step samples) against the
    // settled bed, measured against the ringing's own half-range.
    const auto& a = settled.system().particles();
    const auto& box = settled.system().box();
    const std::size_t n = a.size();
    std::vector<Vec3> sum(n, Vec3::Zero()), lo(n, Vec3::Constant(1e300)), hi(n, Vec3::Constant(-1e300));
    int samples = 0;
    for (std::int64_t step = ringing.step() + 200; step <= settled.step() + 40000; step += 200, ++samples) {
        control.stop_after_step = step;
        ringing.run(control);
        const auto& b = ringing.system().particles();
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3 d = box.separation(a.position[i], b.position[i]);
            sum[i] += d;
            lo[i] = lo[i].cwiseMin(d);
            hi[i] = hi[i].cwiseMax(d);
        }
    }
    double offset2 = 0, range2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        offset2 += (sum[i] / samples).squaredNorm();
        range2 += (0.5 * (hi[i] - lo[i])).squaredNorm();
    }
    // Measured: 1e-4 r_p0 against 1.2e-2 r_p0.
    EXPECT_LT(std::sqrt(offset2 / n), 0.1 * std::sqrt(range2 / n)) << "rms half-range " << std::sqrt(range2 / n);
}

TEST(Deposition, TheFillGateSettlesAtTheLastLandingWithNearlyTheSameContacts) {
    // The default gate starts the settling damping as soon as the last sphere has reached the
    // bed, long before the network gate does; the end states share almost all their contacts
    // (docs/deposit.md, "Settling": measured at N = 1000, Z 0.010 lower, φ the same).
    auto p = small_adhesive(60, 8);
    p.max_steps = 80000;
    ASSERT_EQ(p.settling_gate, SettlingGate::fill);
    Deposition fill(p);
    ASSERT_EQ(fill.run(RunControl{}), StopReason::rest);
    auto q = p;
    q.settling_gate = SettlingGate::network;
    Deposition network(q);
    ASSERT_EQ(network.run(RunControl{}), StopReason::rest);
    // The last sphere is inserted insertion_gap r_p0 above the bed top at U0 (plus g): it lands
    // within about gap/U0, and checks come every check_every steps.
    const double fall = p.insertion_gap * p.r0 / p.u0 + 2 * p.check_every * p.dt;
    const double last_insertion = fill.time_si() - fill.relaxation_time_si();
    EXPECT_GT(fill.settling_start_si(), last_insertion);
    EXPECT_LT(fill.settling_start_si(), last_insertion + fall);
    EXPECT_LT(fill.settling_start_si(), network.settling_start_si());
    const auto a = contact_pairs(fill), b = contact_pairs(network);
    std::size_t shared = 0;
    for (const auto& c : a) shared += b.count(c);
    // Measured: 92 contacts against 94, all 92 shared.
    EXPECT_GE(double(shared), 0.95 * double(b.size()));
    EXPECT_LE(double(a.size() - shared), 0.05 * double(b.size()));
}

TEST(Deposition, BitwiseIdenticalForOneAndTwoThreads) {
    const std::size_t saved = dem::parallel_threshold;
    dem::parallel_threshold = 0;  // run every loop in parallel even at this size
    auto p = small_adhesive(30, 8);
    p.max_steps = 15000;
    omp_set_num_threads(1);
    Deposition one(p);
    one.run(RunControl{});
    omp_set_num_threads(2);
    Deposition two(p);
    two.run(RunControl{});
    dem::parallel_threshold = saved;
    EXPECT_EQ(one.inserted(), 30);
    EXPECT_GT(one.system().pair_contacts(), 5u);
    EXPECT_TRUE(same_state(one, two));
}

TEST(Deposition, InterruptedThenResumedEndsBitwiseIdentical) {
    auto p = small_adhesive(60, 8);
    p.max_steps = 30000;
    Deposition whole(p);
    whole.run(RunControl{});
    const std::string path = testing::TempDir() + "deposit_resume_test.ckpt.h5";
    Deposition first(p);
    RunControl stop;
    stop.checkpoint = path;
    stop.stop_after_step = 13579;  // mid-insertion, with contacts and airborne spheres
    EXPECT_EQ(first.run(stop), StopReason::interrupted);
    EXPECT_GT(first.system().pair_contacts(), 5u);
    auto resumed = Deposition::resume(path);
    EXPECT_EQ(resumed->step(), 13579);
    resumed->run(RunControl{});
    std::remove(path.c_str());
    EXPECT_EQ(resumed->step(), whole.step());
    EXPECT_TRUE(same_state(whole, *resumed));
}

// run() hands the steps between two things due (checks, frames, checkpoints, insertions...) to
// System::steps() at once; where those fall cannot change a result. Checkpoints every 37 steps cut
// the run into other chunks than the plain run's.
TEST(Deposition, WhereTheRunIsCutIntoChunksChangesNoBit) {
    auto p = small_adhesive(40, 8);
    p.max_steps = 12000;
    Deposition plain(p);
    plain.run(RunControl{});
    const std::string path = testing::TempDir() + "deposit_chunks_test.ckpt.h5";
    RunControl cut;
    cut.checkpoint = path;
    cut.checkpoint_every = 37;
    Deposition other(p);
    other.run(cut);
    std::remove(path.c_str());
    EXPECT_EQ(plain.step(), other.step());
    EXPECT_GT(plain.system().pair_contacts(), 10u);
    EXPECT_TRUE(same_state(plain, other));
}

// A run killed after a periodic checkpoint (no signal: e.g. a session's end) and resumed from it
// must still report the wall time of the segment before it.
TEST(Deposition, APeriodicCheckpointCarriesTheWallTimeSoFar) {
    auto p = small_adhesive(40, 8);
    p.max_steps = 4000;
    const std::string path = testing::TempDir() + "deposit_wall_test.ckpt.h5";
    RunControl c;
    c.checkpoint = path;
    c.checkpoint_every = 4000;  // one checkpoint, at the last step
    Deposition d(p);
    d.run(c);
    const double at_checkpoint = io::H5In::open(path).attr_double("/checkpoint", "elapsed_wall").value();
    std::remove(path.c_str());
    EXPECT_GT(at_checkpoint, 0.0);
    EXPECT_LE(at_checkpoint, d.packing().parameters.number("wall_time").value());
}

TEST(Deposition, CorruptCheckpointIsABadDataError) {
    const std::string path = testing::TempDir() + "deposit_not_a_checkpoint.h5";
    io::Packing packing;  // a valid packing.h5 is still not a checkpoint
    packing.edges = {1e-4, 1e-4, 1e-4};
    packing.position = {Vec3(5e-5, 5e-5, 1e-5)};
    packing.radius = {1e-5};
    io::write_packing(packing, path, io::Provenance());
    try {
        Deposition::resume(path);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("not a deposit checkpoint"), std::string::npos);
    }
    std::remove(path.c_str());
    std::remove((path.substr(0, path.size() - 3) + ".xmf").c_str());
}

namespace {
struct PhysicsResult {
    BulkMeasure bulk;
    double max_overlap_over_delta0 = 0;
    bool finite = true, inside = true;
};

/// Runs for `simulated_time` s (insertion plus some settling; full rest is tested above on a
/// smaller bed, to keep CI short).
PhysicsResult run_physics(Parameters p, double simulated_time) {
    p.max_time = simulated_time;
    Deposition d(p);
    d.run(RunControl{});
    PhysicsResult out;
    out.bulk = d.bulk();
    const auto packing = d.packing();
    for (std::size_t i = 0; i < packing.size(); ++i) {
        out.finite &= packing.position[i].allFinite() && packing.velocity[i].allFinite();
        const auto& x = packing.position[i];
        out.inside &= x.x() >= 0 && x.x() < packing.edges[0] && x.y() >= 0 && x.y() < packing.edges[1] &&
                      x.z() > 0 && x.z() <= packing.edges[2];
    }
    out.max_overlap_over_delta0 = *packing.parameters.number("max_overlap_over_delta0");
    EXPECT_EQ(d.inserted(), p.n);
    return out;
}
}  // namespace

// Issue 5's CI physics check: loose adhesive packing at Ad = 12 against a dense one at
// Ad = 0.015 (r_p0 = 100 µm, U0 = 2 m/s), N = 300 in a 10 r_p0 footprint.
TEST(Deposition, PhysicsAdhesiveIsLooserThanNearlyNonAdhesive) {
    auto adhesive = small_adhesive(300, 10);
    const auto a = run_physics(adhesive, 6e-4);
    Parameters dense = adhesive;
    dense.r0 = 100e-6;
    dense.u0 = 2.0;
    dense.resolve_adhesion(false, true, true);
    EXPECT_NEAR(dense.ad, 0.015, 1e-12);
    dense.dt = 1e-7;  // T_R/27 of the 100 µm spheres; the snap-in is not resolved (nearly non-adhesive)
    const auto b = run_physics(dense, 8e-3);
    for (const auto* r : {&a, &b}) {
        EXPECT_TRUE(r->finite);
        EXPECT_TRUE(r->inside);
        EXPECT_EQ(r->bulk.without_contact, 0) << "every bulk particle has a contact";
        EXPECT_GT(r->bulk.bulk_particles, 100);
    }
    EXPECT_GE(a.bulk.z_mean, 2.0);
    EXPECT_LT(a.bulk.phi, b.bulk.phi);
    EXPECT_LT(a.bulk.z_mean, b.bulk.z_mean);
    // At rest a contact sits near δ_0; "a few δ_0" at Ad = 12. The Ad = 0.015 bed carries
    // mg = 14 F_C per sphere at g = 1000 m/s², so its Hertzian overlaps are larger (still < 1% r_p0).
    EXPECT_LT(a.max_overlap_over_delta0, 5.0);
    EXPECT_LT(b.max_overlap_over_delta0, 60.0);
    std::printf("Ad=12: phi=%.4f Z=%.3f necks=%.3f n=%lld max overlap/delta0=%.2f\n", a.bulk.phi, a.bulk.z_mean,
                a.bulk.neck_mean, (long long)a.bulk.bulk_particles, a.max_overlap_over_delta0);
    std::printf("Ad=0.015: phi=%.4f Z=%.3f necks=%.3f n=%lld max overlap/delta0=%.2f\n", b.bulk.phi, b.bulk.z_mean,
                b.bulk.neck_mean, (long long)b.bulk.bulk_particles, b.max_overlap_over_delta0);
}
