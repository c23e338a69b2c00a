// Issue 20: an empty or inverted bulk slab has no phi or Z (NaN), never phi = 0.
#include <gtest/gtest.h>
#include <cmath>
#include "deposit/bulk_measure.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

TEST(MeasureEmptySlab, ABedThinnerThanTwoMarginsHasNoPhi) {
    // One layer of touching unit spheres on the floor: bed top 2, margin 4 -> slab [4, -2].
    std::vector<Vec3> x;
    std::vector<double> r;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) { x.emplace_back(2.0 * i + 1, 2.0 * j + 1, 1.0); r.push_back(1.0); }
    const auto m = measure_bulk(x, r, 8.0, 8.0, {}, {}, 4.0);
    EXPECT_TRUE(m.empty);
    EXPECT_LT(m.slab_high, m.slab_low);
    EXPECT_TRUE(std::isnan(m.phi));
    EXPECT_TRUE(std::isnan(m.z_mean));
    EXPECT_EQ(m.bulk_particles, 0);
    // A margin that leaves a slab through the layer's centres: measured, not empty.
    const auto thin = measure_bulk(x, r, 8.0, 8.0, {}, {}, 0.5);
    EXPECT_FALSE(thin.empty);
    EXPECT_GT(thin.phi, 0.0);
}

TEST(MeasureEmptySlab, NoSpheresAtAll) {
    const auto m = measure_bulk({}, {}, 8.0, 8.0, {}, {}, 1.0);
    EXPECT_TRUE(m.empty);
    EXPECT_TRUE(std::isnan(m.phi));
}
