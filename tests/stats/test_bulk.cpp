// Bulk selection on a synthetic slab: floor and surface layers excluded by the margin, status
// flags honoured, a lone tall sphere does not move the height-map surface, no-bulk rejected.
#include <gtest/gtest.h>
#include <cmath>
#include "core/error.hpp"
#include "lattices.hpp"
#include "stats/local_stats.hpp"
#include "stats/bulk.hpp"

using namespace sizetopo;
using namespace sizetopo::stats;

namespace {
// Layers k of an SC slab (spacing 2 r0, centres at z = (2k+1) r0) that are included.
std::vector<int> included_layers(const CellComplex& c, const BulkSelection& s) {
    std::vector<int> layers;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (s.included[i]) {
            const int k = int(std::lround((c.position[i].z() / c.r0 - 1) / 2));
            if (layers.empty() || layers.back() != k) layers.push_back(k);
        }
    return layers;
}
}  // namespace

TEST(Bulk, MarginExcludesFloorAndSurfaceLayers) {
    const CellComplex c = lattice::simple_cubic(8, 8, 30, 2.0, 1.0, 1.0);
    BulkOptions o;  // margin 5 r0: floor at 0, surface at 60 -> centres in [5, 55] -> layers 2..27
    const BulkSelection s = select_bulk(c, o);
    EXPECT_DOUBLE_EQ(s.floor_z, 0.0);
    for (double h : s.surface_height) EXPECT_DOUBLE_EQ(h, 60.0);
    const auto layers = included_layers(c, s);
    ASSERT_FALSE(layers.empty());
    EXPECT_EQ(layers.front(), 2);
    EXPECT_EQ(layers.back(), 27);
    EXPECT_EQ(s.n_included, 26u * 64u);
    // Status is checked first: layer 0 touches the floor and layer 29 is unbounded.
    EXPECT_EQ(s.excluded_status, 2u * 64u);
    EXPECT_EQ(s.excluded_floor, 1u * 64u);  // layer 1
    EXPECT_EQ(s.excluded_top, 1u * 64u);    // layer 28
}

TEST(Bulk, StatusFlagsExcludeEvenWithoutMargin) {
    const CellComplex c = lattice::simple_cubic(4, 4, 10, 2.0, 1.0, 1.0);
    BulkOptions o;
    o.margin_over_r0 = 0;
    const BulkSelection s = select_bulk(c, o);
    const auto layers = included_layers(c, s);
    EXPECT_EQ(layers.front(), 1);  // layer 0 touches the floor
    EXPECT_EQ(layers.back(), 8);   // layer 9 is unbounded
}

TEST(Bulk, LoneTallSphereDoesNotMoveTheSurface) {
    const CellComplex flat = lattice::simple_cubic(8, 8, 30, 2.0, 1.0, 1.0);
    CellComplex spiky = flat;
    // A sphere stuck 140 r0 above the bed in one column (a dendrite tip, a stray particle).
    spiky.position.emplace_back(5.0, 5.0, 200.0);
    spiky.radius.push_back(1.0);
    spiky.id.push_back(spiky.id.size());
    spiky.cell_volume.push_back(NAN);
    spiky.status.push_back(cell_unbounded);
    spiky.offsets.push_back(spiky.offsets.back());
    spiky.validate("spiky");
    const BulkSelection a = select_bulk(flat, {}), b = select_bulk(spiky, {});
    EXPECT_EQ(a.n_included, b.n_included);
    for (std::size_t i = 0; i < flat.size(); ++i) ASSERT_EQ(a.included[i], b.included[i]);
    // The raw column maximum did see it.
    EXPECT_DOUBLE_EQ(b.raw_height[b.column(5.0, 5.0)], 201.0);
    EXPECT_DOUBLE_EQ(b.surface_height[b.column(5.0, 5.0)], 60.0);
}

TEST(Bulk, RoughSurfaceFollowedLocally) {
    // Half the slab is 10 layers taller: the surface is local, so the tall half keeps more layers.
    CellComplex c = lattice::simple_cubic(16, 8, 40, 2.0, 1.0, 1.0);
    CellComplex cut;
    cut.r0 = 1;
    cut.edges = c.edges;
    cut.offsets = {0};
    for (std::size_t i = 0; i < c.size(); ++i) {
        const bool tall_half = c.position[i].x() < 16.0;
        if (!tall_half && c.position[i].z() > 60.0) continue;
        cut.position.push_back(c.position[i]);
        cut.radius.push_back(1.0);
        cut.id.push_back(cut.id.size());
        cut.cell_volume.push_back(8.0);
        cut.status.push_back(0);
        cut.offsets.push_back(0);
    }
    const BulkSelection s = select_bulk(cut, {});
    // Columns two away from the steps (x = 16 and, periodically, x = 0 = 32) see one height only.
    double max_z_tall = 0, max_z_low = 0;
    for (std::size_t i = 0; i < cut.size(); ++i) {
        const double x = cut.position[i].x(), z = cut.position[i].z();
        if (!s.included[i]) continue;
        if (x > 2 && x < 12) max_z_tall = std::max(max_z_tall, z);
        if (x > 20 && x < 28) max_z_low = std::max(max_z_low, z);
    }
    EXPECT_DOUBLE_EQ(max_z_tall, 75.0);  // surface 80 - margin 5
    EXPECT_DOUBLE_EQ(max_z_low, 55.0);   // surface 60 - margin 5
}

TEST(Bulk, NoBulkParticlesIsABadInput) {
    const CellComplex c = lattice::simple_cubic(4, 4, 4, 2.0, 1.0, 1.0);  // 8 r0 tall
    LocalStatsOptions o;  // margin 5 on both sides leaves nothing
    try {
        compute_local_stats(c, o, "thin.h5");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("no bulk particles"), std::string::npos);
    }
}
