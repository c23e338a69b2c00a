// Size profiles (equal width and equal count) and histograms on hand-computed data.
#include <gtest/gtest.h>
#include <cmath>
#include "core/error.hpp"
#include "stats/binning.hpp"

using namespace sizetopo;
using namespace sizetopo::stats;

TEST(Binning, EqualWidthMeansAndErrors) {
    const std::vector<double> r{0.5, 0.6, 0.7, 1.4, 1.5};
    const std::vector<std::vector<double>> q{{1, 2, 3, 10, 12}};
    const auto bins = bin_profiles(r, q, 2, BinMode::equal_width);  // edges 0.5, 1.0, 1.5
    ASSERT_EQ(bins.size(), 2u);
    EXPECT_EQ(bins[0].count, 3u);
    EXPECT_DOUBLE_EQ(bins[0].r_centre, 0.75);
    EXPECT_DOUBLE_EQ(bins[0].mean[0], 2.0);
    EXPECT_NEAR(bins[0].sem[0], 1.0 / std::sqrt(3.0), 1e-15);  // sd 1
    EXPECT_DOUBLE_EQ(bins[1].mean[0], 11.0);
    EXPECT_NEAR(bins[1].sem[0], std::sqrt(2.0) / std::sqrt(2.0), 1e-15);  // sd sqrt 2
}

TEST(Binning, EqualCountAndMonodisperse) {
    const std::vector<double> r{3, 1, 2, 6, 5, 4};
    const auto bins = bin_profiles(r, {{30, 10, 20, 60, 50, 40}}, 3, BinMode::equal_count);
    ASSERT_EQ(bins.size(), 3u);
    for (const auto& b : bins) EXPECT_EQ(b.count, 2u);
    EXPECT_DOUBLE_EQ(bins[1].r_centre, 3.5);
    EXPECT_DOUBLE_EQ(bins[1].mean[0], 35.0);
    const auto mono = bin_profiles({1, 1, 1}, {{4, 5, 6}}, 10, BinMode::equal_width);
    ASSERT_EQ(mono.size(), 1u);
    EXPECT_DOUBLE_EQ(mono[0].mean[0], 5.0);
    EXPECT_THROW(parse_bin_mode("log"), Error);
}

TEST(Binning, HistogramsNormalise) {
    const auto h = histogram({4, 5, 5, 6, 6, 6, 8}, 10, true);
    ASSERT_EQ(h.size(), 5u);  // 4..8
    EXPECT_DOUBLE_EQ(h[2].centre, 6);
    EXPECT_DOUBLE_EQ(h[2].pdf, 3.0 / 7);
    EXPECT_DOUBLE_EQ(h[3].count, 0);
    EXPECT_DOUBLE_EQ(h.back().cdf, 1.0);
    const auto c = histogram({0.0, 0.25, 0.5, 0.75, 1.0}, 4, false);
    double integral = 0;
    for (const auto& b : c) integral += b.pdf * (b.hi - b.lo);
    EXPECT_NEAR(integral, 1.0, 1e-14);
    EXPECT_DOUBLE_EQ(c[0].cdf, 0.2);
    EXPECT_EQ(c.back().count, 2u);  // 0.75 and the maximum
}
