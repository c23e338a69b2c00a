// The floor's own contact law (deposit --floor-normal): System evaluates the floor with its floor
// model, the pairs with theirs; Parameters carries the choice and the sds options through records.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dem/units.hpp"
#include "deposit/parameters.hpp"
#include "deposit/system.hpp"
#include "io/parameter_set.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

// A sphere pressed δ into the floor next to a touching neighbour: with floor model dmt the floor
// force is Hertz − 4πγr (E* of the rigid floor, R = r), the pair stays JKR; with one model both JKR.
TEST(Floor, SystemUsesTheFloorModelForTheFloorOnly) {
    const dem::ScaledUnits u = dem::ScaledUnits::for_particles(10e-6, dem::Material{});
    const dem::Material m = u.scale(dem::Material{});
    dem::ContactOptions pairs;
    pairs.rolling = "sds";
    dem::ContactOptions floor = pairs;
    floor.normal = "dmt";
    const dem::ContactModel pair_model(pairs, m), floor_model(floor, m);
    const double delta = 2e-4;  // r_p0
    for (bool own_floor : {true, false}) {
        System s = own_floor ? System(pair_model, floor_model, PeriodicBox{20, 20}, 1e-3, Vec3::Zero(), 0.3, true)
                             : System(pair_model, PeriodicBox{20, 20}, 1e-3, Vec3::Zero(), 0.3, true);
        s.add_particle(Vec3(5, 5, 1 - delta), Vec3::Zero(), Vec3::Zero(), 1.0);
        s.add_particle(Vec3(7 - delta, 5, 1 - delta), Vec3::Zero(), Vec3::Zero(), 1.0);
        s.start();
        const auto reports = s.report_contacts();
        int floors = 0, pairs_seen = 0;
        for (const auto& c : reports) {
            const auto& r = c.result;
            if (c.j == UINT32_MAX) {
                ++floors;
                const auto pc = (own_floor ? floor_model : pair_model).wall(1.0, s.particles().mass[c.i]);
                const double hertz = 4.0 / 3.0 * pc.effective_modulus * std::pow(delta, 1.5);
                if (own_floor) {
                    EXPECT_NEAR(pc.pulloff_force, 4 * std::numbers::pi * m.surface_energy, 1e-14);
                    EXPECT_NEAR(r.normal_force, hertz - pc.pulloff_force, 1e-9 * pc.pulloff_force);
                } else {
                    EXPECT_NEAR(pc.pulloff_force, 3 * std::numbers::pi * m.surface_energy, 1e-14);
                    dem::ContactHistory h;
                    const auto jkr = pair_model.evaluate_wall(pc, dem::Wall{}, s.particles().position[c.i], Vec3::Zero(),
                                                              Vec3::Zero(), h, 0.0);
                    EXPECT_EQ(r.normal_force, jkr.normal_force);
                    EXPECT_GT(std::abs(r.normal_force - (hertz - pc.pulloff_force)), 0.01 * pc.pulloff_force);
                }
            } else {
                ++pairs_seen;
                const auto pc = pair_model.pair(1.0, s.particles().mass[0], 1.0, s.particles().mass[1]);
                EXPECT_GT(r.contact_radius, std::sqrt(pc.effective_radius * delta));  // JKR: a > Hertz's √(Rδ)
            }
        }
        EXPECT_EQ(floors, 2);
        EXPECT_EQ(pairs_seen, 1);
    }
}

TEST(Floor, ParametersRecordTheFloorNormalAndTheSdsOptions) {
    Parameters p;
    p.floor_normal = "dmt";
    p.contact.rolling = "sds";
    p.contact.rolling_stiffness = 0.7;
    p.contact.rolling_friction = 0.03;  // rolling_gamma stays derived ("auto")
    p.validate();
    EXPECT_EQ(p.floor_contact().normal, "dmt");
    EXPECT_EQ(p.floor_contact().rolling, "sds");
    io::ParameterSet record;
    p.record(record);
    EXPECT_EQ(record.as_text("floor_normal"), "dmt");
    EXPECT_EQ(record.as_text("rolling_gamma"), "auto");
    const Parameters q = Parameters::from_record(record, "test");
    EXPECT_EQ(q.floor_normal, "dmt");
    EXPECT_EQ(q.contact.rolling_stiffness, 0.7);
    EXPECT_EQ(q.contact.rolling_friction, 0.03);
    EXPECT_TRUE(std::isnan(q.contact.rolling_gamma));
    Parameters d;  // default: the floor takes the pairs' normal law
    EXPECT_EQ(d.floor_contact().normal, "jkr");
    io::ParameterSet record_d;
    d.record(record_d);
    EXPECT_TRUE(Parameters::from_record(record_d, "test").floor_normal.empty());
    // dmt + the default rolling marshall cannot be a floor law: a usage error naming both.
    Parameters bad;
    bad.floor_normal = "dmt";
    EXPECT_THROW(bad.validate(), Error);
}

// Every contact option goes through the record (the option table's record keys) and back.
TEST(Floor, RecordCarriesEveryContactOption) {
    Parameters p;
    p.contact.rolling = "sds";
    p.contact.rupture = dem::Rupture::lammps;
    p.contact.lever_arm = dem::LeverArm::radius;
    p.contact.friction = 0.45;
    p.contact.rolling_damping = 0.125;
    p.contact.rolling_gamma = 1e-6;
    p.contact.synchronized_history = true;
    io::ParameterSet record;
    p.record(record);
    EXPECT_EQ(record.as_text("rupture"), "lammps");
    EXPECT_EQ(record.number("mu"), 0.45);
    EXPECT_EQ(record.number("rolling_damping"), 0.125);
    EXPECT_EQ(record.as_text("rolling_stiffness"), "auto");
    const Parameters q = Parameters::from_record(record, "test");
    EXPECT_EQ(dem::describe(q.contact), dem::describe(p.contact));
    // An unreadable word is bad data naming the file and the attribute.
    io::ParameterSet bad = record;
    bad.set("lever_arm", "sideways");
    try {
        Parameters::from_record(bad, "run.h5");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("run.h5: /parameters"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("lever_arm"), std::string::npos) << e.what();
    }
}

// deposit --from: r_p0 = the mean radius unless given, U0 from Ad and r_p0, no settling damping
// unless given.
TEST(Floor, ContinuationParameters) {
    const std::vector<double> radii{1e-6, 2e-6, 3e-6};
    Parameters p;
    p.ad = 12;
    p.resolve_continuation(radii, false, true, false, false);
    EXPECT_DOUBLE_EQ(p.r0, 2e-6);
    EXPECT_NEAR(adhesion_number(p.material.surface_energy, p.material.density, p.u0, p.r0), 12, 1e-9);
    EXPECT_EQ(p.settling_damping, 0.0);
    Parameters q;
    q.r0 = 5e-6;
    q.settling_damping = 0.3;
    q.resolve_continuation(radii, true, false, false, true);  // r_p0 and the damping given; Ad follows
    EXPECT_EQ(q.r0, 5e-6);
    EXPECT_EQ(q.settling_damping, 0.3);
    EXPECT_NEAR(q.ad, adhesion_number(q.material.surface_energy, q.material.density, q.u0, 5e-6), 1e-12);
}
