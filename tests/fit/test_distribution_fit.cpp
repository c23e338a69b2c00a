// Gap-law fits: special functions against tabulated values, Rayleigh and uniform ML estimates
// recovering known parameters inside their intervals, coverage, KS distances and law choice.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/samplers.hpp"
#include "fit/distribution_fit.hpp"
#include "fit/special_functions.hpp"

using namespace sizetopo;
using namespace sizetopo::fit;

namespace {
std::vector<double> rayleigh_sample(std::uint64_t seed, std::size_t n, double scale) {
    Rng rng(seed, 7);
    std::vector<double> v(n);
    for (auto& x : v) x = sample_rayleigh(rng, scale);
    return v;
}
std::vector<double> uniform_sample(std::uint64_t seed, std::size_t n, double upper) {
    Rng rng(seed, 8);
    std::vector<double> v(n);
    for (auto& x : v) x = upper * rng.uniform_pos();
    return v;
}
}  // namespace

TEST(SpecialFunctions, ChiSquareQuantilesMatchTables) {
    // Abramowitz & Stegun Table 26.8 / NIST e-Handbook 1.3.6.7.4.
    EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841459, 1e-6);
    EXPECT_NEAR(chi_square_quantile(0.05, 10), 3.940299, 1e-6);
    EXPECT_NEAR(chi_square_quantile(0.975, 100), 129.5612, 1e-4);
    EXPECT_NEAR(chi_square_quantile(0.025, 100), 74.22193, 1e-4);
    // Large dof: Wilson-Hilferty is accurate to ~1e-4 relative there.
    const double k = 20000, z = normal_quantile(0.975);
    const double wh = k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
    EXPECT_NEAR(chi_square_quantile(0.975, k) / wh, 1.0, 1e-5);
    EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-9);
    // Student's t, 97.5 % (two-sided 95 %): 12.7062 at 1, 4.3027 at 2, 2.2281 at 10 dof (the
    // tables, e.g. NIST e-Handbook 1.3.6.7.2); towards the normal quantile for many.
    EXPECT_NEAR(students_t_quantile(0.975, 1), 12.7062047, 1e-6);
    EXPECT_NEAR(students_t_quantile(0.975, 2), 4.3026527, 1e-6);
    EXPECT_NEAR(students_t_quantile(0.975, 10), 2.2281389, 1e-6);
    EXPECT_NEAR(students_t_quantile(0.975, 1e6), normal_quantile(0.975), 1e-5);
    EXPECT_NEAR(regularized_gamma_p(1.0, 2.0), 1 - std::exp(-2.0), 1e-14);
    // χ² survival: exp(−x/2) at 2 dof, relative accuracy also far in the tail; 3.841 at 1 dof is the 5 % point
    EXPECT_NEAR(chi_square_survival(0.75674, 2), std::exp(-0.75674 / 2), 1e-14);
    EXPECT_NEAR(chi_square_survival(100, 2) / std::exp(-50.0), 1, 1e-12);
    EXPECT_NEAR(chi_square_survival(3.841459, 1), 0.05, 1e-7);
    // At fit_rayleigh's 2n ~ 1e5 degrees of freedom the quantile inverts the CDF closely.
    for (double p : {0.025, 0.5, 0.975}) EXPECT_NEAR(regularized_gamma_p(1e5, 0.5 * chi_square_quantile(p, 2e5)), p, 1e-12) << p;
    EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404, 1e-9);  // deep tail (A&S 26.2.23 region)
}

TEST(SpecialFunctions, KolmogorovSurvival) {
    // Q(1.3581) = 0.05 and Q(1.6276) = 0.01 (the classical critical values).
    EXPECT_NEAR(kolmogorov_survival(1.3581), 0.05, 2e-4);
    EXPECT_NEAR(kolmogorov_survival(1.6276), 0.01, 1e-4);
    EXPECT_DOUBLE_EQ(kolmogorov_survival(0.0), 1.0);
}

TEST(DistributionFit, RayleighRecoversScaleInsideInterval) {
    const double scale = 1.28;  // the paper's Ad = 12 value
    const auto r = fit_distribution(distribution_law("rayleigh"), rayleigh_sample(1, 20000, scale), 0.95, "test");
    EXPECT_LT(r.ci_low, scale);
    EXPECT_GT(r.ci_high, scale);
    // Half-width ~ 1.96 s / sqrt(4n) for the ML scale.
    EXPECT_NEAR(r.ci_high - r.ci_low, 2 * 1.96 * scale / std::sqrt(4.0 * 20000), 2e-3);
    EXPECT_LT(r.ks_distance, 0.015);
    EXPECT_GT(r.ks_pvalue, 1e-3);
}

TEST(DistributionFit, UniformRecoversUpperBoundInsideInterval) {
    const auto r = fit_distribution(distribution_law("uniform"), uniform_sample(2, 5000, 1.0), 0.95, "test");
    EXPECT_LE(r.ci_low, 1.0);
    EXPECT_GE(r.ci_high, 1.0);
    EXPECT_DOUBLE_EQ(r.ci_low, r.parameter);
    EXPECT_LT(r.ks_distance, 0.03);
}

TEST(DistributionFit, IntervalsCoverAtTheirNominalRate) {
    // 400 small samples: the 90% intervals must cover the truth 90% of the time (binomial sd 1.5%).
    int rayleigh_hits = 0, uniform_hits = 0;
    const int trials = 400;
    for (int t = 0; t < trials; ++t) {
        const auto ray = fit_distribution(distribution_law("rayleigh"), rayleigh_sample(100 + t, 30, 0.7), 0.9, "t");
        const auto uni = fit_distribution(distribution_law("uniform"), uniform_sample(100 + t, 30, 2.5), 0.9, "t");
        rayleigh_hits += ray.ci_low < 0.7 && 0.7 < ray.ci_high;
        uniform_hits += uni.ci_low < 2.5 && 2.5 < uni.ci_high;
    }
    EXPECT_NEAR(rayleigh_hits / double(trials), 0.9, 0.05);
    EXPECT_NEAR(uniform_hits / double(trials), 0.9, 0.05);
}

TEST(DistributionFit, KsDistanceOfKnownSample) {
    // Sample {0.5} against U(0,1): D = 0.5; {0.25, 0.75}: D = 0.25.
    const auto cdf = [](double x) { return x; };
    EXPECT_DOUBLE_EQ(ks_distance({0.5}, cdf), 0.5);
    EXPECT_DOUBLE_EQ(ks_distance({0.25, 0.75}, cdf), 0.25);
}

TEST(DistributionFit, ChoosesTheLawTheSampleCameFrom) {
    std::size_t best = 99;
    auto fits = fit_all_laws(rayleigh_sample(3, 3000, 1.0), 0.95, "t", best);
    EXPECT_EQ(fits[best].law, "rayleigh");
    fits = fit_all_laws(uniform_sample(3, 3000, 1.0), 0.95, "t", best);
    EXPECT_EQ(fits[best].law, "uniform");
}

TEST(DistributionFit, RejectsBadSamples) {
    const auto& law = distribution_law("rayleigh");
    try {
        fit_distribution(law, {1.0}, 0.95, "run.h5 gaps");
        FAIL() << "one value accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("run.h5 gaps"), std::string::npos);
    }
    EXPECT_THROW(fit_distribution(law, {1.0, -0.1}, 0.95, "t"), Error);
    EXPECT_THROW(fit_distribution(law, {1.0, NAN}, 0.95, "t"), Error);
    EXPECT_THROW(distribution_law("gamma"), Error);
}
