// Issue 20, item 4: fits that cannot be trusted are not reported as if they could.
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include "core/error.hpp"
#include "fit/exp_law.hpp"
#include "fit/params_output.hpp"

using namespace sizetopo;
using namespace sizetopo::fit;

TEST(FitGuards, ThreePointsGiveAnInterpolationWithoutUncertainties) {
    const std::vector<double> x{0.48, 2.4, 12}, y{8.48, 7.99, 7.77}, s{0.11, 0.10, 0.09};
    const LawFit f = fit_exponential_law(x, y, s, {}, "test");
    EXPECT_EQ(f.dof, 0);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(f.evaluate(x[i]), y[i], 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(f.uncertainties[k])) << k;
    // One more point: a fit with one degree of freedom, and finite uncertainties.
    const LawFit g = fit_exponential_law({0.015, 0.48, 2.4, 12}, {8.9, 8.48, 7.99, 7.77}, {0.1, 0.11, 0.10, 0.09}, {}, "test");
    EXPECT_EQ(g.dof, 1);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(g.uncertainties[k])) << k;
}

TEST(FitGuards, GroupValuesOutsideTheirPhysicalBoundsAreErrors) {
    GroupParams g;
    g.ad = 12;
    g.omega_tot_mean = 8.0;
    g.p_c = 0.3;
    g.p_c_pooled = 0.4;
    EXPECT_NO_THROW(check_group_bounds(g, "group"));
    g.omega_tot_mean = 4 * std::numbers::pi * 1.01;  // more than the whole sphere
    EXPECT_THROW(check_group_bounds(g, "group"), Error);
    g.omega_tot_mean = 0;
    EXPECT_THROW(check_group_bounds(g, "group"), Error);
    g.omega_tot_mean = 8.0;
    g.p_c_pooled = 1.2;
    try {
        check_group_bounds(g, "group ad=12");
        FAIL() << "p_c_pooled 1.2 accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("p_c_pooled = 1.2 is outside [0, 1]"), std::string::npos) << e.what();
    }
}

TEST(FitGuards, LawsRecordTheirDataRangeAndBounds) {
    std::vector<GroupParams> groups(3);
    const double ad[] = {0.48, 2.4, 12}, om[] = {8.48, 7.99, 7.77}, pc[] = {0.24, 0.10, 0.077};
    for (int i = 0; i < 3; ++i) {
        groups[i].ad = ad[i];
        groups[i].distribution = "gaussian";
        groups[i].sigma = 0.3;
        groups[i].omega_tot_mean = om[i];
        groups[i].omega_tot_sem = 0.1;
        groups[i].p_c = pc[i];
        groups[i].p_c_sem = 0.01;
    }
    const auto laws = fit_laws(groups, {});
    ASSERT_FALSE(laws.empty());
    for (const auto& l : laws) EXPECT_TRUE(l.in_bounds) << l.quantity << " " << l.subset;
    const std::string text = laws_csv(laws).str();
    // The exact interpolations say so, with their data range, and have no uncertainties.
    EXPECT_NE(text.find(",ad_min,ad_max,in_bounds"), std::string::npos);
    EXPECT_NE(text.find(",nan,"), std::string::npos);
    EXPECT_NE(text.find("none_dof0_interpolation"), std::string::npos);
    EXPECT_NE(text.find(",0.48,12,yes"), std::string::npos) << text;
}
