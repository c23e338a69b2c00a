// KS and W1 between samples and histograms against closed-form values.
#include <gtest/gtest.h>
#include <cmath>
#include "compare/distance.hpp"
#include "core/rng.hpp"

using namespace sizetopo;
using namespace sizetopo::compare;

TEST(Distance, IdenticalInputsGiveZero) {
    Rng rng(1, 0);
    std::vector<double> x(1000);
    for (auto& v : x) v = rng.uniform();
    const auto a = PiecewiseCdf::from_samples(x), b = PiecewiseCdf::from_samples(x);
    EXPECT_EQ(ks_distance(a, b), 0.0);
    EXPECT_EQ(wasserstein1(a, b), 0.0);
    const auto h = PiecewiseCdf::from_histogram({0, 1, 2, 3}, {1, 2, 1});
    EXPECT_EQ(ks_distance(h, h), 0.0);
    EXPECT_EQ(wasserstein1(h, h), 0.0);
}

TEST(Distance, ShiftedUniformHistogramsGiveTheShift) {
    // U[0,1] vs U[a, 1+a]: KS = a and W1 = a exactly.
    for (double a : {0.1, 0.25, 0.5, 0.9}) {
        const auto f = PiecewiseCdf::from_histogram({0, 1}, {1});
        const auto g = PiecewiseCdf::from_histogram({a, 1 + a}, {1});
        EXPECT_NEAR(ks_distance(f, g), a, 1e-14);
        EXPECT_NEAR(wasserstein1(f, g), a, 1e-14);
    }
    // Disjoint supports: KS = 1, W1 = difference of means.
    const auto f = PiecewiseCdf::from_histogram({0, 1}, {1}), g = PiecewiseCdf::from_histogram({3, 5}, {1});
    EXPECT_NEAR(ks_distance(f, g), 1.0, 1e-14);
    EXPECT_NEAR(wasserstein1(f, g), 4.0 - 0.5, 1e-14);
}

TEST(Distance, ShiftedSamplesGiveTheShiftInW1) {
    Rng rng(2, 0);
    std::vector<double> x(500), y(500);
    for (size_t i = 0; i < x.size(); ++i) { x[i] = rng.uniform(); y[i] = x[i] + 0.3; }
    EXPECT_NEAR(wasserstein1(PiecewiseCdf::from_samples(x), PiecewiseCdf::from_samples(y)), 0.3, 1e-12);
}

TEST(Distance, DiscreteDistributionsFromWeights) {
    // P = {1: .5, 2: .5} vs Q = {2: .5, 3: .5}: KS 0.5, W1 1.
    const auto p = PiecewiseCdf::from_weighted({1, 2}, {0.5, 0.5});
    const auto q = PiecewiseCdf::from_weighted({2, 3}, {0.5, 0.5});
    EXPECT_NEAR(ks_distance(p, q), 0.5, 1e-15);
    EXPECT_NEAR(wasserstein1(p, q), 1.0, 1e-15);
    EXPECT_NEAR(p.mean(), 1.5, 1e-15);
}

TEST(Distance, SampleAgainstItsHistogramIsSmall) {
    // Samples of U[0,1] against the exact uniform: KS below the 1e-3 critical value, W1 ~ 1/sqrt(n).
    Rng rng(3, 0);
    std::vector<double> x(20000);
    for (auto& v : x) v = rng.uniform();
    const auto s = PiecewiseCdf::from_samples(x), u = PiecewiseCdf::from_histogram({0, 1}, {1});
    EXPECT_LT(ks_distance(s, u), 1.95 / std::sqrt(20000.0));
    EXPECT_LT(wasserstein1(s, u), 3.0 / std::sqrt(20000.0));
    EXPECT_GT(ks_distance(s, u), 0.0);
}

TEST(Distance, ProfileErrorStandardises) {
    const auto e = profile_error({1, 2, 3, NAN}, {0.1, 0.1, 0.0, 0.1}, {1.1, 1.8, 5, 1});
    EXPECT_EQ(e.bins, 2);
    EXPECT_NEAR(e.rms_z, std::sqrt((1.0 + 4.0) / 2), 1e-12);
}
