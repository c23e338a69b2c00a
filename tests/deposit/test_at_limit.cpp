// contacts_at_limit (the network settling gate's "no contact at a limit"): each slot reports its
// own cap, so a `rolling sds` contact is judged by sds's force cap (not Marshall's θ_crit R on
// |ξ_L|) and a floor contact by the floor's law (not the pairs').
#include <gtest/gtest.h>

#include <cstdint>

#include "dem/units.hpp"
#include "deposit/deposition.hpp"
#include "deposit/system.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

namespace {
constexpr std::uint32_t floor_index = UINT32_MAX;

const dem::Material& scaled_material() {
    static const dem::Material m = dem::ScaledUnits::for_particles(10e-6, dem::Material{}).scale(dem::Material{});
    return m;
}

/// The one report of a system with one contact.
dem::ContactResult only_report(const System& s) {
    const auto reports = s.report_contacts();
    EXPECT_EQ(reports.size(), 1u);
    return reports.empty() ? dem::ContactResult{} : reports.front().result;
}
}  // namespace

// Two unit spheres pressed together (F_ne > 0) with a rolling displacement ξ_L along y. sds caps
// the force k_roll|ξ_L| at μ_roll|F_ne + 2F_C|; Marshall's cap |ξ_L| ≤ θ_crit R does not apply.
// With k_roll|ξ_L| = 0.9 of the sds cap and |ξ_L| > θ_crit R the contact is below its limit
// (the old re-derivation counted it); at 1.01 of the cap it is at its limit.
TEST(AtLimit, RollingSdsUsesItsOwnForceCap) {
    dem::ContactOptions o;
    o.rolling = "sds";
    const dem::ContactModel model(o, scaled_material());
    const double overlap = 0.02;  // r_p0: well past the zero-load overlap, so F_ne > 0
    for (const double fraction : {0.9, 1.01}) {
        System s(model, PeriodicBox{20, 20}, 1e-3, Vec3::Zero(), 0.3, false);
        s.add_particle(Vec3(5, 5, 5), Vec3::Zero(), Vec3::Zero(), 1.0);
        s.add_particle(Vec3(7 - overlap, 5, 5), Vec3::Zero(), Vec3::Zero(), 1.0);
        s.start();
        const auto fresh = only_report(s);
        const auto pc = model.pair(1.0, s.particles().mass[0], 1.0, s.particles().mass[1]);
        const auto& c = model.coefficients();
        ASSERT_GT(fresh.elastic_normal_force, 0.5 * pc.pulloff_force);
        const double cap = c.rolling_friction * (fresh.elastic_normal_force + 2.0 * pc.pulloff_force);
        dem::ContactHistory h;
        h.touching = true;
        h.rolling = Vec3(0, fraction * cap / c.rolling_stiffness, 0);
        ASSERT_GT(h.rolling.norm(), 1.001 * c.critical_rolling_angle * pc.effective_radius);  // past Marshall's cap
        s.restore_contacts({{0, 1, h}});
        s.start();
        const auto r = only_report(s);
        EXPECT_EQ(r.rolling_at_limit, fraction > 1.0) << fraction;
        EXPECT_FALSE(r.sliding_at_limit);
        EXPECT_FALSE(r.twisting_at_limit);
        EXPECT_EQ(contacts_at_limit(s), fraction > 1.0 ? 1u : 0u) << fraction;
    }
}

// A unit sphere on a Hertz floor (pairs JKR): the floor's sliding cap is μ F_ne (no pull-off),
// not the pairs' μ|F_ne + 2F_C|. A sliding spring at 1.01 μ F_ne is at the floor's limit (the old
// re-derivation, with the JKR pull-off, did not count it); at 0.9 μ F_ne it is not.
TEST(AtLimit, FloorContactsUseTheFloorsLaw) {
    dem::ContactOptions pairs;
    pairs.rolling = "sds";  // Marshall's rolling needs the JKR x = a/a0, which Hertz has not
    dem::ContactOptions floor = pairs;
    floor.normal = "hertz";
    const dem::ContactModel pair_model(pairs, scaled_material()), floor_model(floor, scaled_material());
    const double overlap = 1e-4;
    for (const double fraction : {0.9, 1.01}) {
        System s(pair_model, floor_model, PeriodicBox{20, 20}, 1e-3, Vec3::Zero(), 0.3, true);
        s.add_particle(Vec3(5, 5, 1 - overlap), Vec3::Zero(), Vec3::Zero(), 1.0);
        s.start();
        const auto fresh = only_report(s);
        const auto pc = floor_model.wall(1.0, s.particles().mass[0]);
        const auto jkr = pair_model.wall(1.0, s.particles().mass[0]);
        ASSERT_EQ(pc.pulloff_force, 0.0);
        ASSERT_GT(fresh.elastic_normal_force, 0.0);
        const double mu = floor_model.coefficients().friction;
        const double cap = mu * fresh.elastic_normal_force;
        ASSERT_LT(1.01 * cap, mu * (fresh.elastic_normal_force + 2.0 * jkr.pulloff_force));  // below the JKR cap
        const double k_t = 8.0 * pc.effective_shear_modulus * fresh.contact_radius;
        dem::ContactHistory h;
        h.touching = true;
        h.sliding = Vec3(fraction * cap / k_t, 0, 0);
        s.restore_contacts({{0, floor_index, h}});
        s.start();
        const auto r = only_report(s);
        EXPECT_EQ(r.sliding_at_limit, fraction > 1.0) << fraction;
        EXPECT_EQ(contacts_at_limit(s), fraction > 1.0 ? 1u : 0u) << fraction;
    }
}
