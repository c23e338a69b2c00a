// Neighbour search and contact bookkeeping: the Verlet list against brute force, and the many-body
// system against the DEM core's all-pairs FewBodySystem, bit for bit, across periodic wraps.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <set>

#include "core/rng.hpp"
#include "dem/few_body.hpp"
#include "dem/units.hpp"
#include "deposit/neighbour_list.hpp"
#include "deposit/system.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

namespace {
dem::Material scaled_glass(const dem::ScaledUnits& u) {
    dem::Material m;  // docs/notes/dem-model-validation.md, "Validation": E = 1e8, ν = 0.33, γ = 0.015, ρ = 2500
    return u.scale(m);
}

/// 600 spheres at random in a 12 × 9 × 30 periodic box, radii 0.2 … 2.0 (ratio 10, as σ = 0.4).
struct RandomSpheres {
    PeriodicBox box{12.0, 9.0};
    std::vector<Vec3> x;
    std::vector<double> r;
    explicit RandomSpheres(Rng& rng) {
        for (int k = 0; k < 600; ++k) add(rng, 0.0, 30.0);
    }
    /// One more, at random with z in [z_low, z_high).
    void add(Rng& rng, double z_low, double z_high) {
        x.emplace_back(box.lx * rng.uniform(), box.ly * rng.uniform(), z_low + (z_high - z_low) * rng.uniform());
        r.push_back(0.2 + 1.8 * rng.uniform() * rng.uniform());
    }
};
}  // namespace

TEST(VerletList, EqualsBruteForceWithMinimumImageAtSizeRatioTen) {
    Rng rng(7, 1);
    RandomSpheres spheres(rng);
    auto& [box, x, r] = spheres;
    const double skin = 0.3;
    VerletList list;
    list.build(box, x, r, skin);
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected, got;
    for (std::uint32_t i = 0; i < x.size(); ++i)
        for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            const double reach = r[i] + r[j] + skin;
            if (box.separation(x[i], x[j]).squaredNorm() < reach * reach) expected.insert({i, j});
        }
    for (const auto& p : list.pairs()) EXPECT_TRUE(got.insert({p.i, p.j}).second) << "duplicate pair";
    EXPECT_EQ(got, expected);
    EXPECT_GT(expected.size(), 100u);
    for (std::size_t k = 1; k < list.pairs().size(); ++k) {
        const auto &a = list.pairs()[k - 1], &b = list.pairs()[k];
        EXPECT_TRUE(a.i < b.i || (a.i == b.i && a.j < b.j)) << "not sorted";
    }
    // Pairs that straddle the periodic boundary are found (the minimum image works).
    int wrapped = 0;
    for (const auto& p : list.pairs()) wrapped += std::abs(x[p.i].x() - x[p.j].x()) > 0.5 * box.lx;
    EXPECT_GT(wrapped, 0);
}

TEST(VerletList, RebuildAroundTheMovedEqualsAFullBuildWhenTheOthersStayPut) {
    // Sleeping's case: a fifth of the spheres move, the others (asleep) do not: the partial
    // rebuild equals a full build at the new positions, in the same order, twice in a row.
    Rng rng(11, 2);
    RandomSpheres spheres(rng);
    auto& [box, x, r] = spheres;
    const double skin = 0.3;
    VerletList partial;
    partial.build(box, x, r, skin);
    for (int round = 0; round < 2; ++round) {
        for (std::size_t k = 0; k < x.size(); k += 5) {
            x[k] += Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
            box.wrap(x[k]);
        }
        partial.rebuild_around(box, x, r, 0.25 * skin);
        VerletList full;
        full.build(box, x, r, skin);
        ASSERT_EQ(partial.pairs().size(), full.pairs().size()) << "round " << round;
        for (std::size_t k = 0; k < full.pairs().size(); ++k) {
            EXPECT_EQ(partial.pairs()[k].i, full.pairs()[k].i) << k;
            EXPECT_EQ(partial.pairs()[k].j, full.pairs()[k].j) << k;
        }
    }
}

TEST(VerletList, RebuildAroundKeepsEveryPairThatCanTouchBeforeTheNextRebuild) {
    // A fill's case: a fifth of the spheres move far, the others creep by less than keep_within
    // (θ), and 50 new spheres are added. Every pair is decided at its references, each within θ
    // of the current positions, so the list holds every pair closer than r_i + r_j + skin − 2θ
    // now and none farther than r_i + r_j + skin + 2θ; sorted, no duplicates.
    Rng rng(13, 3);
    RandomSpheres spheres(rng);
    auto& [box, x, r] = spheres;
    const double skin = 0.3, keep = 0.25 * skin;
    VerletList list;
    list.build(box, x, r, skin);
    for (int round = 0; round < 3; ++round) {
        for (std::size_t k = 0; k < x.size(); ++k) {
            const double step = k % 5 == 0 ? 1.0 : 0.5 * keep / std::sqrt(3.0) / 3.0;  // creepers: θ/6 a round
            x[k] += step * Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5) * 2.0;
            box.wrap(x[k]);
        }
        for (int k = 0; k < 50; ++k) spheres.add(rng, 0.0, 30.0);
        list.rebuild_around(box, x, r, keep);
        // Insertions between rebuilds, above the spheres as in a fill: one out of everybody's reach
        // joins without a search (the others are refused here; the System rebuilds for them).
        std::size_t isolated = 0;
        for (int k = 0; k < 50; ++k) {
            spheres.add(rng, 30.0, 50.0);
            if (list.add_if_isolated(box, x.back(), r)) {
                ++isolated;
            } else {
                x.pop_back();
                r.pop_back();
            }
        }
        EXPECT_GT(isolated, 5u);
        EXPECT_TRUE(list.covers(x.size()));
        std::set<std::pair<std::uint32_t, std::uint32_t>> got;
        for (std::size_t k = 0; k < list.pairs().size(); ++k) {
            const auto& p = list.pairs()[k];
            EXPECT_TRUE(got.insert({p.i, p.j}).second) << "duplicate pair";
            if (k > 0) {
                const auto& q = list.pairs()[k - 1];
                EXPECT_TRUE(q.i < p.i || (q.i == p.i && q.j < p.j)) << "not sorted";
            }
        }
        std::size_t near = 0;
        for (std::uint32_t i = 0; i < x.size(); ++i)
            for (std::uint32_t j = i + 1; j < x.size(); ++j) {
                const double d = box.separation(x[i], x[j]).norm();
                if (d < r[i] + r[j] + skin - 2 * keep) {
                    ++near;
                    EXPECT_TRUE(got.count({i, j})) << "missing " << i << " " << j << " round " << round;
                }
                if (d >= r[i] + r[j] + skin + 2 * keep) {
                    EXPECT_FALSE(got.count({i, j})) << "far " << i << " " << j;
                }
            }
        EXPECT_GT(near, 100u);
        // The guarantee itself: any later positions that do not trigger a rebuild (each within
        // skin/2 of its reference) bring no pair outside the list into contact. Each sphere is
        // pushed towards its nearest neighbour by as much as the test allows.
        std::vector<Vec3> y = x;
        for (std::size_t k = 0; k < x.size(); ++k) {
            std::size_t nearest = k;
            double best = 1e300;
            for (std::size_t j = 0; j < x.size(); ++j) {
                const double d = box.separation(x[k], x[j]).norm() - r[k] - r[j];
                if (j != k && d < best && !got.count({std::min<std::uint32_t>(k, j), std::max<std::uint32_t>(k, j)}))
                    best = d, nearest = j;
            }
            if (nearest == k) continue;
            const Vec3 towards = box.separation(x[k], x[nearest]).normalized();
            double s = 0.5 * skin + keep;
            while (s > 0 && list.moved_far(box, k, x[k] + s * towards)) s -= 0.005;
            y[k] = x[k] + s * towards;
        }
        for (std::uint32_t i = 0; i < y.size(); ++i)
            for (std::uint32_t j = i + 1; j < y.size(); ++j)
                if (box.separation(y[i], y[j]).norm() < r[i] + r[j]) {
                    EXPECT_TRUE(got.count({i, j})) << "contact outside the list " << i << " " << j << " round " << round;
                }
    }
}

namespace {
/// Two unit spheres far apart in a 10 × 10 periodic box, listed with a skin of 0.4.
struct TwoSpheres {
    PeriodicBox box{10, 10};
    std::vector<Vec3> x{{1, 1, 1}, {5, 5, 5}};
    std::vector<double> r{1, 1};
    double skin = 0.4;
    VerletList list;
    TwoSpheres() { list.build(box, x, r, skin); }
};
}  // namespace

TEST(VerletList, AddsOnlyASphereOutOfEverybodysReach) {
    TwoSpheres spheres;
    auto& [box, x, r, skin, list] = spheres;
    // 2.41 from sphere 0 through the periodic boundary (reach r + r + skin = 2.4): added.
    x.push_back({8.59, 1, 1});
    r.push_back(1);
    EXPECT_TRUE(list.add_if_isolated(box, x.back(), r));
    EXPECT_TRUE(list.covers(3));
    EXPECT_TRUE(list.pairs().empty());
    // 2.39 from sphere 1: within reach, refused, and the list still covers only three.
    x.push_back({5, 5, 7.39});
    r.push_back(1);
    EXPECT_FALSE(list.add_if_isolated(box, x.back(), r));
    EXPECT_FALSE(list.covers(4));
    // A list that does not cover the spheres before it (the refused one) refuses the next.
    x.push_back({1, 9, 9});
    r.push_back(0.5);
    EXPECT_FALSE(list.add_if_isolated(box, x.back(), r));
}

TEST(VerletList, RebuildAroundSearchesASphereThatWouldSoonMoveFar) {
    // Sphere 0 has crept 0.2 skin, under keep_within (0.25 skin); at its speed it would pass
    // keep_within within the horizon, so it gets its current position as reference: from there
    // another 0.35 skin is not yet a rebuild (0.55 skin from the old reference would be).
    const double horizon = 2.0;
    for (const double speed : {0.0, 0.1 * 0.4 / horizon}) {
        TwoSpheres spheres;
        auto& [box, x, r, skin, list] = spheres;
        x[0] = {1 + 0.2 * skin, 1, 1};
        const std::vector<Vec3> v{{speed, 0, 0}, {0, 0, 0}};
        list.rebuild_around(box, x, r, 0.25 * skin, &v, horizon);
        EXPECT_EQ(list.moved_far(box, 0, {1 + 0.55 * skin, 1, 1}), speed == 0.0) << "speed " << speed;
    }
}

TEST(VerletList, RebuildIsDueOnlyAfterHalfTheSkin) {
    TwoSpheres spheres;
    auto& [box, x, r, skin, list] = spheres;
    x[0].x() += 0.19;
    EXPECT_FALSE(list.needs_rebuild(box, x));
    x[0].x() += 0.02;
    EXPECT_TRUE(list.needs_rebuild(box, x));
    // A wrap through the boundary is not a displacement.
    x[0] = {9.999, 1, 1};
    list.build(box, x, r, skin);
    x[0] = {0.05, 1, 1};
    EXPECT_FALSE(list.needs_rebuild(box, x));
}

// A cluster of 8 adhesive spheres thrown at each other and at the floor: the System (cell list,
// Verlet list with a tiny skin so it is rebuilt often, contacts carried across rebuilds) must give
// exactly the DEM core's all-pairs result, since both sum each particle's contacts in partner order.
TEST(System, BitwiseEqualToTheCoreFewBodySystem) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, scaled_glass(units));
    const double dt = 0.002;
    const Vec3 g(0, 0, -1e-3);
    System system(model, PeriodicBox{40, 40}, dt, g, 0.05, true);
    dem::FewBodySystem reference(model, dt, g);
    reference.add_wall(dem::Wall{});
    Rng rng(3, 9);
    for (int k = 0; k < 8; ++k) {
        // No initial overlaps; each sphere heads for the cluster's centre (20, 20, 1.5).
        const Vec3 x(17 + 3.0 * (k % 3), 17 + 3.0 * ((k / 3) % 3), 1.5 + 2.9 * (k / 3));
        const Vec3 v = 0.15 * (Vec3(20, 20, 1.5) - x).normalized() + 0.005 * Vec3(rng.uniform(), rng.uniform(), 0);
        const Vec3 w(0.01 * rng.uniform(), 0, -0.01 * rng.uniform());
        const double r = 0.7 + 0.1 * k;
        system.add_particle(x, v, w, r);
        reference.add_particle(x, v, w, r);
    }
    system.start();
    reference.start();
    std::size_t max_contacts = 0;
    int first_difference = -1;
    for (int s = 0; s < 10000; ++s) {
        system.step();
        reference.step();
        max_contacts = std::max(max_contacts, system.pair_contacts());
        if (first_difference < 0)
            for (std::size_t i = 0; i < 8; ++i)
                if (system.particles().velocity[i] != reference.particles().velocity[i]) first_difference = s;
    }
    EXPECT_EQ(first_difference, -1);
    const auto& a = system.particles();
    const auto& b = reference.particles();
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.position[i], b.position[i]) << "particle " << i;
        EXPECT_EQ(a.velocity[i], b.velocity[i]) << "particle " << i;
        EXPECT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "particle " << i;
    }
    EXPECT_GT(system.list().builds(), 10u);
    EXPECT_GE(max_contacts, 3u);
    EXPECT_GT(system.floor_contacts(), 0u);
}

// A bonded pair travelling across the periodic boundary (and so through many rebuilds and wraps)
// behaves exactly like the same pair far from the boundary: the history survives the wrap.
TEST(System, ContactHistorySurvivesPeriodicWraps) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, scaled_glass(units));
    const double dt = 0.002;
    auto run = [&](double x0, std::size_t& bonded_steps) {
        System s(model, PeriodicBox{8, 8}, dt, Vec3::Zero(), 0.05, false);
        const double d0 = 2.0 - 0.0005;
        s.add_particle({x0, 4, 4}, {0.05, 0.004, 0.001}, {0, 0.01, 0}, 1.0);
        s.add_particle({x0 + d0 * 0.8, 4 + d0 * 0.6, 4}, {0.05, 0, -0.001}, {0, 0, 0.02}, 1.0);
        s.start();
        bonded_steps = 0;
        for (int k = 0; k < 6000; ++k) {
            s.step();
            bonded_steps += s.pair_contacts();
        }
        const auto& p = s.particles();
        return std::pair<Vec3, Vec3>(p.velocity[0] - p.velocity[1], p.angular_velocity[0] + p.angular_velocity[1]);
    };
    std::size_t bonded_far = 0, bonded_wrap = 0;
    const auto far = run(1.0, bonded_far);     // travels 0.6 lengths: never wraps
    const auto wrap = run(7.5, bonded_wrap);   // crosses x = 8 → 0
    EXPECT_EQ(bonded_far, 6000u);
    EXPECT_EQ(bonded_wrap, bonded_far);
    EXPECT_LT((far.first - wrap.first).norm(), 1e-9 * far.first.norm() + 1e-15);
    EXPECT_LT((far.second - wrap.second).norm(), 1e-9 * far.second.norm() + 1e-15);
}

// The lid is a frictionless elastic ceiling: a sphere rising into it comes back down with the
// same speed, mirrored about the plane, and one moving down through the plane is left alone.
TEST(System, LidReflectsRisingSpheresElastically) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, scaled_glass(units));
    System s(model, PeriodicBox{10, 10}, 0.01, Vec3::Zero(), 0.3, false);
    s.add_particle({5, 5, 8.0}, {0.1, 0, 1.0}, Vec3::Zero(), 1.0);
    s.set_lid(10.0);
    s.start();
    double highest = 0;
    for (int k = 0; k < 400; ++k) {
        s.step();
        highest = std::max(highest, s.particles().position[0].z() + 1.0);
    }
    const auto& p = s.particles();
    EXPECT_LE(highest, 10.0);
    EXPECT_DOUBLE_EQ(p.velocity[0].z(), -1.0);
    EXPECT_DOUBLE_EQ(p.velocity[0].x(), 0.1);
    // 4 time units of flight at |v_z| = 1 from z = 8: up 1 to the lid, then down 3 to z = 6.
    EXPECT_NEAR(p.position[0].z(), 6.0, 1e-9);
}

// steps(K) fuses each step's second kick with the next kick–drift and runs the steps between two
// rebuilds in one parallel region: on two threads, in chunks of any length, it gives the bits of
// one step() at a time, also through rebuilds and with full-step (synchronized) velocities.
TEST(System, StepsInChunksEqualOneStepAtATime) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const std::size_t saved = dem::parallel_threshold;
    dem::parallel_threshold = 0;  // every loop on the team, even at this size
    for (const bool synchronized : {false, true}) {
        dem::ContactOptions options;
        options.synchronized_history = synchronized;
        const dem::ContactModel model(options, scaled_glass(units));
        auto cloud = [&] {
            System s(model, PeriodicBox{10, 10}, 0.002, Vec3(0, 0, -0.1), 0.1, true);
            Rng rng(5, 2);
            for (int k = 0; k < 64; ++k) {
                const Vec3 x(1.25 + 2.5 * (k % 4), 1.25 + 2.5 * ((k / 4) % 4), 1.2 + 2.4 * (k / 16));
                const Vec3 v(0.1 * rng.uniform() - 0.05, 0.1 * rng.uniform() - 0.05, -0.05 * rng.uniform());
                s.add_particle(x, v, Vec3::Zero(), 0.8 + 0.3 * rng.uniform());
            }
            s.start();
            return s;
        };
        omp_set_num_threads(1);
        System one = cloud();
        for (int k = 0; k < 4000; ++k) one.step();
        omp_set_num_threads(2);
        System chunked = cloud();
        for (std::size_t done = 0, k = 0; done < 4000; ++k) {
            const std::size_t chunk = std::min<std::size_t>(std::size_t{1} + (k * 37) % 64, 4000 - done);
            chunked.steps(chunk);
            done += chunk;
        }
        EXPECT_GT(one.list().builds(), 10u);
        EXPECT_GT(one.pair_contacts(), 20u);
        EXPECT_EQ(one.list().builds(), chunked.list().builds());
        const auto &a = one.particles(), &b = chunked.particles();
        int differ = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
            differ += a.position[i] != b.position[i] || a.velocity[i] != b.velocity[i] ||
                      a.angular_velocity[i] != b.angular_velocity[i] || a.force[i] != b.force[i];
        EXPECT_EQ(differ, 0) << "synchronized " << synchronized;
    }
    dem::parallel_threshold = saved;
}

// Spheres inserted one by one above a layer, as in a fill: with a thin skin those high up join the
// list without a rebuild (out of everybody's reach), with a thick one each costs a rebuild; those
// inserted just above a sphere of the layer (within either skin) cost one in both. The list never
// changes a result, so both runs must agree bit for bit, through the impacts.
TEST(System, AnInsertionOutOfReachNeedsNoRebuildAndChangesNoBit) {
    const auto units = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, scaled_glass(units));
    const std::size_t saved = dem::parallel_threshold;
    dem::parallel_threshold = 0;  // the team's paths too
    omp_set_num_threads(2);
    System thin(model, PeriodicBox{10, 10}, 0.002, Vec3(0, 0, -0.1), 0.1, true);
    System thick(model, PeriodicBox{10, 10}, 0.002, Vec3(0, 0, -0.1), 2.5, true);
    for (System* s : {&thin, &thick}) {
        for (int k = 0; k < 16; ++k)
            s->add_particle({1.25 + 2.5 * (k % 4), 1.25 + 2.5 * (k / 4), 1.0}, Vec3::Zero(), Vec3::Zero(), 1.0);
        s->start();
    }
    Rng rng(8, 1);
    std::size_t joined_without_rebuild = 0;
    for (int k = 0; k < 14; ++k) {
        const double r = 0.7 + 0.5 * rng.uniform();
        // First 0.03 above six spheres of the layer (they touch within 100 steps), then high up.
        const std::size_t under = std::size_t(k * 3) % 16;
        const Vec3 x = k < 6 ? thin.particles().position[under] + Vec3(0.2 * rng.uniform() - 0.1, 0, 1.0 + r + 0.03)
                             : Vec3(10 * rng.uniform(), 10 * rng.uniform(), 4.5 + 0.4 * k);
        for (System* s : {&thin, &thick}) s->add_particle(x, {0, 0, -0.15}, Vec3::Zero(), r);
        const std::size_t builds = thin.list().builds();
        thin.step();
        thick.step();
        joined_without_rebuild += thin.list().builds() == builds;
        for (int s = 0; s < 400; ++s) thin.step(), thick.step();
    }
    for (int s = 0; s < 6000; ++s) thin.step(), thick.step();
    EXPECT_GE(joined_without_rebuild, 6u);
    EXPECT_GT(thin.pair_contacts(), 10u);
    const auto &a = thin.particles(), &b = thick.particles();
    int differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        differ += a.position[i] != b.position[i] || a.velocity[i] != b.velocity[i] ||
                  a.angular_velocity[i] != b.angular_velocity[i];
    EXPECT_EQ(differ, 0);
    dem::parallel_threshold = saved;
}
