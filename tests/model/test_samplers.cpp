// The ziggurat samplers and the gap laws against their exact CDFs (Kolmogorov-Smirnov at
// significance 1e-3, fixed seeds) and exact moments; gap-law specs and their rejections.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include "core/error.hpp"
#include "core/samplers.hpp"
#include "model/gap_law.hpp"
#include "model/ziggurat.hpp"

using namespace sizetopo;
using namespace sizetopo::model;

namespace {
template <class F>
double ks_distance(std::vector<double> x, F cdf) {
    std::sort(x.begin(), x.end());
    const double n = double(x.size());
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double f = cdf(x[i]);
        d = std::max({d, f - double(i) / n, double(i + 1) / n - f});
    }
    return d;
}
double ks_critical(std::size_t n) { return std::sqrt(-0.5 * std::log(0.0005)) / std::sqrt(double(n)); }
template <class Draw>
std::vector<double> draws(std::size_t n, std::uint64_t seed, Draw draw) {
    Rng rng(seed, 0);
    std::vector<double> x(n);
    for (auto& v : x) v = draw(rng);
    return x;
}
double mean_of(const std::vector<double>& x) { double s = 0; for (double v : x) s += v; return s / double(x.size()); }
double var_of(const std::vector<double>& x) { const double m = mean_of(x); double s = 0; for (double v : x) s += (v - m) * (v - m); return s / double(x.size() - 1); }
}  // namespace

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

TEST(GapLaws, EachLawMatchesItsCdfAndMean) {
    for (const char* spec : {"rayleigh:1.28", "rayleigh-mean:1.6", "uniform:1", "uniform:2.5"}) {
        const auto law = make_gap_law(spec);
        const auto x = draws(200000, 9, [&](Rng& r) { return law->sample(r); });
        EXPECT_LT(ks_distance(x, [&](double v) { return law->cdf(v); }), ks_critical(x.size())) << spec;
        const auto y = draws(200000, 10, [&](Rng& r) { return law->sample_reference(r); });
        EXPECT_LT(ks_distance(y, [&](double v) { return law->cdf(v); }), ks_critical(y.size())) << spec;
        EXPECT_NEAR(mean_of(x), law->mean(), 5 * std::sqrt(var_of(x) / 2e5)) << spec;
    }
    EXPECT_NEAR(make_gap_law("rayleigh:1.28")->mean(), 1.28 * std::sqrt(std::numbers::pi / 2), 1e-12);
    EXPECT_NEAR(make_gap_law("rayleigh-mean:1.6")->mean(), 1.6, 1e-12);
    EXPECT_EQ(make_gap_law("rayleigh:1.28")->spec(), "rayleigh:1.28");
}

TEST(GapLaws, HistogramIsSampledByItsPiecewiseDensity) {
    // Three bins with weights 1:0:3 on [0, 0.5, 1, 2): mass 0.25 in the first, 0 in the second.
    const auto law = make_histogram_gap({0, 0.5, 1, 2}, {1, 0, 3}, "test.csv");
    EXPECT_NEAR(law->cdf(0.5), 0.25, 1e-15);
    EXPECT_NEAR(law->cdf(1.0), 0.25, 1e-15);
    EXPECT_NEAR(law->cdf(1.5), 0.625, 1e-15);
    EXPECT_NEAR(law->mean(), 0.25 * 0.25 + 0.75 * 1.5, 1e-15);
    const auto x = draws(200000, 11, [&](Rng& r) { return law->sample(r); });
    EXPECT_LT(ks_distance(x, [&](double v) { return law->cdf(v); }), ks_critical(x.size()));
    for (double v : x) ASSERT_FALSE(v > 0.5 && v < 1.0);
}

TEST(GapLaws, BadSpecsAreRejected) {
    auto code = [](auto f) { try { f(); } catch (const Error& e) { return int(e.code()); } return 0; };
    EXPECT_EQ(code([] { make_gap_law("rayleigh:-1"); }), 2);
    EXPECT_EQ(code([] { make_gap_law("rayleigh:0"); }), 2);
    EXPECT_EQ(code([] { make_gap_law("uniform:abc"); }), 2);
    EXPECT_EQ(code([] { make_gap_law("uniform:1x"); }), 2);
    EXPECT_EQ(code([] { make_gap_law("gamma:2"); }), 2);
    EXPECT_EQ(code([] { make_gap_law("rayleigh"); }), 2);
    EXPECT_EQ(code([] { make_histogram_gap({0, 1}, {1, 2}, "h.csv"); }), 3);
    EXPECT_EQ(code([] { make_histogram_gap({0, 1, 0.5}, {1, 2}, "h.csv"); }), 3);
    EXPECT_EQ(code([] { make_histogram_gap({0, 1, 2}, {-1, 2}, "h.csv"); }), 3);
    EXPECT_EQ(code([] { make_histogram_gap({0, 1, 2}, {0, 0}, "h.csv"); }), 3);
    EXPECT_EQ(code([] { make_histogram_gap({-1, 1, 2}, {1, 1}, "h.csv"); }), 3);
    try { make_gap_law("rayleigh:-1"); } catch (const Error& e) { EXPECT_NE(std::string(e.what()).find("rayleigh"), std::string::npos); }
}

TEST(Ziggurat, BatchFillMatchesTheDistributionAndVectorExpIsAccurate) {
    // exp_in_place (libmvec where AVX2 exists) within 4 ulp of std::exp
    std::vector<double> x(1003), y;
    Rng rng(13, 0);
    for (auto& v : x) v = -5 + 10 * rng.uniform();
    y = x;
    exp_in_place(y.data(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(y[i], std::exp(x[i]), 4 * std::exp(x[i]) * 2.3e-16) << x[i];
    // fill() draws the same truncated law as operator()
    for (SizeKind kind : {SizeKind::lognormal, SizeKind::gaussian}) {
        SizeDistribution d;
        d.kind = kind; d.sigma = 0.4; d.r_min = 0.5; d.r_max = 2.0;
        FastSizeSampler fast(d);
        std::vector<double> r(100000);
        Rng g(14, 0);
        for (std::size_t i = 0; i < r.size(); i += 250) fast.fill(g, r.data() + i, 250);
        EXPECT_LT(ks_distance(r, [&](double v) { return d.cdf(v); }), ks_critical(r.size())) << d.describe();
        EXPECT_GT(*std::min_element(r.begin(), r.end()), 0.5);
        EXPECT_LT(*std::max_element(r.begin(), r.end()), 2.0);
    }
}
