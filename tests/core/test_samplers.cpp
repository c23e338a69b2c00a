// Sampler moments and Kolmogorov-Smirnov tests against the exact CDFs, with fixed seeds: the
// polar-method samplers, the size distributions, and the ziggurat samplers (one at a time and
// in batches).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include "core/error.hpp"
#include "core/samplers.hpp"
#include "core/size_distribution.hpp"
#include "core/ziggurat.hpp"
#include "../support/sample_checks.hpp"

using namespace sizetopo;
using namespace sizetopo::testing;

namespace {
void moments(const std::vector<double>& x, double& mean, double& var) {
    double s = 0, s2 = 0;
    for (double v : x) { s += v; s2 += v * v; }
    mean = s / x.size();
    var = s2 / x.size() - mean * mean;
}
}  // namespace

TEST(Samplers, NormalMomentsAndKS) {
    Rng rng(11, 0);
    NormalSampler normal;
    std::vector<double> x(50000);
    for (auto& v : x) v = normal(rng);
    double m, var;
    moments(x, m, var);
    EXPECT_NEAR(m, 0.0, 4 / std::sqrt(50000.0));
    EXPECT_NEAR(var, 1.0, 4 * std::sqrt(2.0 / 50000));
    EXPECT_LT(ks_distance(x, normal_cdf), ks_critical(x.size()));
}

TEST(Samplers, RayleighMomentsAndKS) {
    Rng rng(12, 0);
    const double s = 1.28;
    std::vector<double> x(50000);
    for (auto& v : x) v = sample_rayleigh(rng, s);
    double m, var;
    moments(x, m, var);
    EXPECT_NEAR(m, s * std::sqrt(M_PI / 2), 4 * s * std::sqrt((4 - M_PI) / 2 / 50000));
    EXPECT_NEAR(var, (4 - M_PI) / 2 * s * s, 0.03 * s * s);
    EXPECT_LT(ks_distance(x, [&](double v) { return 1 - std::exp(-v * v / (2 * s * s)); }), ks_critical(x.size()));
}

TEST(Samplers, UniformKS) {
    Rng rng(13, 0);
    std::vector<double> x(50000);
    for (auto& v : x) v = sample_uniform(rng, -1.0, 3.0);
    EXPECT_LT(ks_distance(x, [](double v) { return std::clamp((v + 1) / 4, 0.0, 1.0); }), ks_critical(x.size()));
}

TEST(Samplers, TruncatedNormalStaysInsideAndMatchesCDF) {
    Rng rng(14, 0);
    TruncatedNormalSampler t(1.0, 0.5, 0.2, 1.5);
    std::vector<double> x(50000);
    for (auto& v : x) {
        v = t(rng);
        ASSERT_GT(v, 0.2);
        ASSERT_LT(v, 1.5);
    }
    const double lo = normal_cdf((0.2 - 1) / 0.5), hi = normal_cdf((1.5 - 1) / 0.5);
    EXPECT_NEAR(t.acceptance_probability(), hi - lo, 1e-12);
    EXPECT_LT(ks_distance(x, [&](double v) { return (normal_cdf((v - 1) / 0.5) - lo) / (hi - lo); }), ks_critical(x.size()));
}

TEST(Samplers, TruncatedNormalInFarTailThrows) {
    Rng rng(15, 0);
    TruncatedNormalSampler t(0.0, 1.0, 40.0, 41.0);
    EXPECT_THROW(t(rng), Error);
}

class SizeDistributionTest : public ::testing::TestWithParam<std::tuple<SizeKind, double>> {};

TEST_P(SizeDistributionTest, MeanOneSdSigmaAndKS) {
    const auto [kind, sigma] = GetParam();
    SizeDistribution d{kind, sigma};
    SizeSampler sample(d);
    Rng rng(100 + int(sigma * 10), std::uint64_t(kind));
    const size_t n = 40000;
    std::vector<double> x(n);
    for (auto& v : x) { v = sample(rng); ASSERT_GT(v, 0.0); }
    double m, var;
    moments(x, m, var);
    // Moment-matched before truncation; the (0, inf) window moves the Gaussian mean by at most
    // +0.0075 at sigma 0.4 (docs/size-distributions.md, the truncated Gaussian), so allow that plus 5 standard errors.
    const double trunc = kind == SizeKind::gaussian ? 0.008 : 0.0;
    EXPECT_NEAR(m, 1.0, trunc + 5 * sigma / std::sqrt(double(n)) + 1e-12);
    EXPECT_NEAR(std::sqrt(var), sigma, 0.02 * sigma + 1e-12 + (kind == SizeKind::gaussian ? 0.01 * sigma : 0.0));
    if (sigma > 0) { EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(n)); }
}

INSTANTIATE_TEST_SUITE_P(Kinds, SizeDistributionTest,
                         ::testing::Combine(::testing::Values(SizeKind::gaussian, SizeKind::lognormal),
                                            ::testing::Values(0.1, 0.2, 0.3, 0.4)));

TEST(SizeDistribution, MonoIsExactlyOne) {
    SizeSampler s(SizeDistribution{SizeKind::mono, 0.0});
    Rng rng(1, 1);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(s(rng), 1.0);
}

TEST(SizeDistribution, TruncationWindowIsHonouredAndCDFNormalised) {
    SizeDistribution d{SizeKind::lognormal, 0.4, 0.5, 2.0};
    SizeSampler s(d);
    Rng rng(3, 3);
    std::vector<double> x(30000);
    for (auto& v : x) { v = s(rng); ASSERT_GT(v, 0.5); ASSERT_LT(v, 2.0); }
    EXPECT_DOUBLE_EQ(d.cdf(0.5), 0.0);
    EXPECT_DOUBLE_EQ(d.cdf(2.0), 1.0);
    EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(x.size()));
}

TEST(SizeDistribution, BadParametersAreRejected) {
    EXPECT_THROW((SizeDistribution{SizeKind::gaussian, -0.1}).validate(), Error);
    EXPECT_THROW((SizeDistribution{SizeKind::mono, 0.2}).validate(), Error);
    EXPECT_THROW((SizeDistribution{SizeKind::gaussian, 0.1, 1.5, 1.0}).validate(), Error);
    EXPECT_THROW((SizeDistribution{SizeKind::gaussian, 0.1, 1.5, 3.0}).validate(), Error);  // keeps < 50 %
    EXPECT_THROW(parse_size_kind("weibull"), Error);
    EXPECT_EQ(parse_size_kind("LN"), SizeKind::lognormal);
    EXPECT_EQ(parse_size_kind("Gaussian"), SizeKind::gaussian);
}

TEST(Ziggurat, TablesCloseAtTheTop) {
    // The recursion from x[1] = r must end with a top layer of the same area v (x[256] = 0).
    for (const ZigguratTable* t : {&normal_ziggurat_table, &exponential_ziggurat_table}) {
        const double v = t->x[0] * t->f[0];
        EXPECT_NEAR(t->x[255] * (1.0 - t->f[255]), v, 1e-9 * v);
        for (int i = 1; i < 256; ++i) EXPECT_LT(t->x[i + 1], t->x[i]);
    }
}

TEST(Ziggurat, NormalMatchesExactCdf) {
    const auto x = draws(400000, 3, [](Rng& r) { return sample_normal_zig(r); });
    EXPECT_LT(ks_distance(x, normal_cdf), ks_critical(x.size()));
    EXPECT_NEAR(mean_of(x), 0.0, 5 / std::sqrt(4e5));
    EXPECT_NEAR(var_of(x), 1.0, 5 * std::sqrt(2.0 / 4e5));
    // the tail beyond r = 3.654 is reached with the right frequency (2 * 1.29e-4)
    double tail = 0;
    for (double v : x) tail += std::fabs(v) > 3.6541528853610088;
    const double p = std::erfc(3.6541528853610088 / std::numbers::sqrt2);
    EXPECT_NEAR(tail / 4e5, p, 5 * std::sqrt(p / 4e5));
}

TEST(Ziggurat, ExponentialAndRayleighMatchExactCdf) {
    const auto e = draws(400000, 4, [](Rng& r) { return sample_exponential_zig(r); });
    EXPECT_LT(ks_distance(e, [](double x) { return -std::expm1(-x); }), ks_critical(e.size()));
    EXPECT_NEAR(mean_of(e), 1.0, 5 / std::sqrt(4e5));
    double tail = 0;
    for (double v : e) tail += v > 7.69711747013104972;
    EXPECT_NEAR(tail / 4e5, std::exp(-7.69711747013104972), 5 * std::sqrt(std::exp(-7.697) / 4e5) + 1e-6);
    const auto r = draws(200000, 5, [](Rng& g) { return sample_rayleigh_zig(g, 1.28); });
    EXPECT_LT(ks_distance(r, [](double x) { return -std::expm1(-x * x / (2 * 1.28 * 1.28)); }), ks_critical(r.size()));
}

TEST(Ziggurat, SizeSamplerMatchesTheDistribution) {
    struct Case { SizeKind kind; double sigma, r_min, r_max; };
    for (const Case c : {Case{SizeKind::gaussian, 0.4, 0, INFINITY}, Case{SizeKind::gaussian, 0.2, 0.7, 1.5},
                         Case{SizeKind::lognormal, 0.4, 0, INFINITY}, Case{SizeKind::lognormal, 0.1, 0, INFINITY}}) {
        SizeDistribution d;
        d.kind = c.kind; d.sigma = c.sigma; d.r_min = c.r_min; d.r_max = c.r_max;
        FastSizeSampler fast(d);
        const auto x = draws(200000, 6, [&](Rng& r) { return fast(r); });
        EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(x.size())) << d.describe();
        EXPECT_GT(*std::min_element(x.begin(), x.end()), c.r_min);
        EXPECT_LT(*std::max_element(x.begin(), x.end()), c.r_max);
    }
    SizeDistribution ln;
    ln.kind = SizeKind::lognormal; ln.sigma = 0.4;
    FastSizeSampler fast(ln);
    const auto x = draws(400000, 8, [&](Rng& r) { return fast(r); });
    EXPECT_NEAR(mean_of(x), 1.0, 5 * 0.4 / std::sqrt(4e5));       // moment-matched: mean r_p0
    EXPECT_NEAR(std::sqrt(var_of(x)), 0.4, 0.004);                 // and sd sigma r_p0
    SizeDistribution mono;
    FastSizeSampler one(mono);
    Rng rng(1, 1);
    EXPECT_EQ(one(rng), 1.0);
}

TEST(Ziggurat, BatchFillsMatchTheDistribution) {
    // fill_normal_zig: the exact normal CDF, the tail reached with the right frequency
    {
        Rng base(12, 0), fallback(12, 1);
        LaneRng lanes(base);
        std::vector<double> z(400000);
        fill_normal_zig(lanes, fallback, z.data(), z.size());
        EXPECT_LT(ks_distance(z, normal_cdf), ks_critical(z.size()));
        double tail = 0;
        for (double v : z) tail += std::fabs(v) > 3.6541528853610088;
        const double p = std::erfc(3.6541528853610088 / std::numbers::sqrt2);
        EXPECT_NEAR(tail / 4e5, p, 5 * std::sqrt(p / 4e5));
    }
    // FastSizeSampler::fill draws the same truncated law as operator()
    for (SizeKind kind : {SizeKind::lognormal, SizeKind::gaussian}) {
        for (double r_min : {0.0, 0.5}) {
            SizeDistribution d;
            d.kind = kind; d.sigma = 0.4; d.r_min = r_min; d.r_max = r_min > 0 ? 2.0 : INFINITY;
            FastSizeSampler fast(d);
            std::vector<double> r(100000);
            Rng base(14, 0), fallback(14, 1);
            LaneRng lanes(base);
            for (std::size_t i = 0; i < r.size(); i += 400) fast.fill(lanes, fallback, r.data() + i, 400);
            EXPECT_LT(ks_distance(r, [&](double v) { return d.cdf(v); }), ks_critical(r.size())) << d.describe();
            EXPECT_GT(*std::min_element(r.begin(), r.end()), d.r_min);
            EXPECT_LT(*std::max_element(r.begin(), r.end()), d.r_max);
        }
    }
}
