// The contact-option table (dem/contact_options.hpp): describe() prints it unchanged, every row
// reads back what it writes, and the one default that differs between deposit and collide is
// stated in the table and in both tools' help.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/error.hpp"
#include "dem/contact_options.hpp"

using namespace sizetopo;
using namespace sizetopo::dem;

TEST(ContactOptions, DescribeOfTheDefaultsIsUnchanged) {
    // The provenance string collide and deposit wrote before the table existed.
    EXPECT_EQ(describe(ContactOptions{}),
              "normal=jkr damping=marshall sliding=mindlin twisting=marshall rolling=marshall rupture=marshall "
              "sliding_limit=marshall rolling_velocity=marshall lever_arm=contact-point "
              "twisting_prefactor=0.58904862254808621 friction=0.29999999999999999 "
              "damping_alpha=0.20000000000000001 critical_rolling_angle=0.01 rolling_damping=0 "
              "rolling_stiffness=auto rolling_gamma=auto rolling_friction=auto synchronized_history=false");
}

TEST(ContactOptions, EveryRowReadsBackWhatItWrites) {
    ContactOptions o;
    o.normal = "dmt";
    o.rolling = "sds";
    o.rupture = Rupture::lammps;
    o.sliding_limit = SlidingLimit::seed;
    o.rolling_velocity = RollingVelocity::wang;
    o.lever_arm = LeverArm::lammps;
    o.twisting_prefactor = 2.0 / 3.0;
    o.friction = 0.5;
    o.damping_alpha = 0.1;
    o.critical_rolling_angle = 0.007;
    o.rolling_damping = 0.25;
    o.rolling_stiffness = 0.3;
    o.rolling_friction = 0.02;  // rolling_gamma stays derived
    o.synchronized_history = true;
    ContactOptions back;
    std::set<std::string> options, keys;
    for (const auto& row : contact_option_table()) {
        row.parse(back, row.text(o));
        options.insert(row.option);
        keys.insert(row.record_key);
    }
    EXPECT_EQ(describe(back), describe(o));
    EXPECT_TRUE(std::isnan(back.rolling_gamma));
    EXPECT_EQ(options.size(), contact_option_table().size());  // names are unique
    EXPECT_EQ(keys.size(), contact_option_table().size());
    // Bad words are usage errors naming the option (or the parser's own message).
    const auto& table = contact_option_table();
    for (const auto& row : table) {
        if (row.kind == ContactOptionRow::Kind::slot) continue;  // validated by ContactModel::validate
        EXPECT_THROW(row.parse(back, "nonsense"), Error) << row.option;
    }
}

TEST(ContactOptions, TheToolsDefaultsDifferOnlyInTheRollingDashpot) {
    const ContactOptions deposit = contact_defaults(ContactTool::deposit), collide = contact_defaults(ContactTool::collide);
    EXPECT_EQ(deposit.rolling_damping, 0.5);
    EXPECT_EQ(collide.rolling_damping, 0.0);
    ContactOptions same = deposit;
    same.rolling_damping = collide.rolling_damping;
    EXPECT_EQ(describe(same), describe(collide));
    for (const auto& row : contact_option_table()) {
        if (std::string(row.option) != "rolling-damping") continue;
        EXPECT_NE(row.help_text(ContactTool::collide).find("(default 0; deposit: 0.5"), std::string::npos);
        EXPECT_NE(row.help_text(ContactTool::deposit).find("(default 0.5; collide: 0"), std::string::npos);
    }
}

TEST(ContactOptions, SlotHelpListsTheRegistry) {
    for (const auto& row : contact_option_table())
        if (std::string(row.option) == "rolling") {
            const std::string help = row.help_text(ContactTool::collide);
            for (const auto& e : rolling_models()) EXPECT_NE(help.find(e.keyword), std::string::npos) << e.keyword;
        }
}
