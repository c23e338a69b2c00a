// Exponential laws in Ad: exact recovery on noiseless data, recovery within the stated errors on
// noisy synthetic data (including error calibration over repeats), and clear rejection of bad input.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/samplers.hpp"
#include "fit/exp_law.hpp"

using namespace sizetopo;
using namespace sizetopo::fit;

namespace {
const double pi = 3.14159265358979323846;
// Ad values of the paper's sweep, the non-adhesive case at the plotting value 1e-5 (Fig. 5 caption).
const std::vector<double> paper_ad{1e-5, 0.015, 0.1, 0.48, 1.0, 2.4, 5.0, 12.0};
double law(const Eigen::Vector3d& p, double x) { return p[0] + p[1] * std::exp(p[2] * x); }
}  // namespace

TEST(ExpLaw, NoiselessDataRecoveredExactly) {
    const Eigen::Vector3d truth(2.2 * pi, 1.0 * pi, -0.8);  // 3.2 pi at Ad -> 0, 2.2 pi at large Ad
    std::vector<double> x = paper_ad, y, s(x.size(), 0.01);
    for (double v : x) y.push_back(law(truth, v));
    const LawFit fit = fit_exponential_law(x, y, s, {}, "omega");
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit.coefficients[k], truth[k], 1e-7 * std::max(1.0, std::fabs(truth[k])));
    EXPECT_LT(fit.rms_residual(), 1e-9);
}

TEST(ExpLaw, NoisyDataRecoveredWithinUncertainties) {
    // p_c(log10 Ad): 0.41 in the non-adhesive limit, falling towards 0.3 (Fig. 5d).
    const Eigen::Vector3d truth(0.41, -0.11, 0.45);
    const auto& forms = law_forms();
    const LawForm& log_form = *forms[1];
    ASSERT_EQ(log_form.name(), "exp_log10_ad");
    const double noise = 0.004;
    // Repeat 200 times: the pulls (estimate - truth)/uncertainty must have mean ~0 and sd ~1,
    // which checks the covariance with absolute sigma.
    double pull_sum[3] = {0, 0, 0}, pull_sq[3] = {0, 0, 0};
    const int repeats = 200;
    std::vector<double> x;
    for (double ad : paper_ad) x.push_back(log_form.abscissa(ad));
    for (int r = 0; r < repeats; ++r) {
        Rng rng(42, r);
        NormalSampler normal;
        std::vector<double> y, s(x.size(), noise);
        for (double v : x) y.push_back(law(truth, v) + noise * normal(rng));
        LawFitOptions options;
        options.absolute_sigma = true;
        const LawFit fit = fit_exponential_law(x, y, s, options, "p_c");
        for (int k = 0; k < 3; ++k) {
            const double pull = (fit.coefficients[k] - truth[k]) / fit.uncertainties[k];
            pull_sum[k] += pull;
            pull_sq[k] += pull * pull;
        }
    }
    for (int k = 0; k < 3; ++k) {
        const double mean = pull_sum[k] / repeats, sd = std::sqrt(pull_sq[k] / repeats - mean * mean);
        EXPECT_NEAR(mean, 0.0, 0.3) << "coefficient " << k;
        EXPECT_NEAR(sd, 1.0, 0.3) << "coefficient " << k;
    }
}

TEST(ExpLaw, RelativeWeightsScaleCovarianceByChiSquare) {
    const Eigen::Vector3d truth(1.0, 2.0, -0.5);
    std::vector<double> x{0, 1, 2, 3, 4, 5}, y, s(6, 1.0);
    Rng rng(5, 1);
    NormalSampler normal;
    for (double v : x) y.push_back(law(truth, v) + 0.01 * normal(rng));
    const LawFit relative = fit_exponential_law(x, y, s, {}, "t");
    LawFitOptions absolute;
    absolute.absolute_sigma = true;
    const LawFit abs_fit = fit_exponential_law(x, y, s, absolute, "t");
    EXPECT_TRUE(relative.scaled_by_chi_square);
    EXPECT_NEAR(relative.uncertainties[0] / abs_fit.uncertainties[0], std::sqrt(relative.chi_square / relative.dof), 1e-9);
}

TEST(ExpLaw, RejectsTooFewPointsAndBadErrors) {
    EXPECT_THROW(fit_exponential_law({1, 2}, {1, 2}, {1, 1}, {}, "t"), Error);
    EXPECT_THROW(fit_exponential_law({1, 1, 2}, {1, 2, 3}, {1, 1, 1}, {}, "t"), Error);
    try {
        fit_exponential_law({1, 2, 3, 4}, {1, 2, 3, 5}, {1, 0, 1, 1}, {}, "omega_tot law");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("omega_tot law"), std::string::npos);
    }
}
