// Every statistic exact on SC and FCC lattices (touching and separated), both contact criteria,
// the face-area threshold, and global bulk values.
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include "core/error.hpp"
#include "lattices.hpp"
#include "stats/local_stats.hpp"

using namespace sizetopo;
using namespace sizetopo::stats;

namespace {
const double pi = 3.14159265358979323846;
const double omega_touching_equal = 0.841787214477;  // Omega(1,1,0), paper Eq. 4: 2 pi (1 - sqrt(3)/2)

LocalStatsOptions no_margin() {
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 0;
    return o;
}
void expect_all_included(const LocalStats& s, const std::string& name, double value, double tol) {
    const auto v = s.bulk_values(name);
    ASSERT_FALSE(v.empty());
    for (double x : v) ASSERT_NEAR(x, value, tol) << name;
}
}  // namespace

TEST(Lattices, SimpleCubicTouching) {
    const double r0 = 3e-6;  // SI lengths, as in a real packing
    const CellComplex c = lattice::simple_cubic(6, 6, 12, 2 * r0, r0, r0);
    c.validate("sc");
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 3;
    const LocalStats s = compute_local_stats(c, o, "sc");
    expect_all_included(s, "phi_local", pi / 6, 1e-12);
    expect_all_included(s, "n_neighbours", 6, 0);
    expect_all_included(s, "z_local", 6, 0);
    expect_all_included(s, "omega_tot", 6 * omega_touching_equal, 1e-11);
    expect_all_included(s, "r_over_r0", 1.0, 1e-15);
    EXPECT_NEAR(s.global_phi, pi / 6, 1e-12);
    EXPECT_DOUBLE_EQ(s.mean_z, 6);
    EXPECT_TRUE(s.bulk_gaps.empty());  // every neighbour touches
    for (double w : s.pairs.omega) EXPECT_NEAR(w, omega_touching_equal, 1e-12);
}

TEST(Lattices, FaceCentredCubicTouching) {
    const double r0 = 1.0, cube = 2 * std::sqrt(2.0) * r0;
    const CellComplex c = lattice::face_centred_cubic(3, cube, r0, r0);
    c.validate("fcc");
    const LocalStats s = compute_local_stats(c, no_margin(), "fcc");
    EXPECT_EQ(s.bulk.n_included, c.size());
    expect_all_included(s, "phi_local", pi / (3 * std::sqrt(2.0)), 1e-12);  // 0.74048
    expect_all_included(s, "n_neighbours", 12, 0);
    expect_all_included(s, "z_local", 12, 0);
    expect_all_included(s, "omega_tot", 12 * omega_touching_equal, 1e-11);
    EXPECT_NEAR(s.global_phi, 0.7404804896930610, 1e-12);
}

TEST(Lattices, SeparatedSpheresHaveGapsAndNoContacts) {
    // SC at spacing 2.5 r: gap 0.5 r, phi = (4/3) pi / 2.5^3, Omega from Eq. 4 at d_s = 0.5.
    const CellComplex c = lattice::simple_cubic(5, 5, 14, 2.5, 1.0, 1.0);
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 4;
    const LocalStats s = compute_local_stats(c, o, "sc");
    expect_all_included(s, "phi_local", 4.0 / 3 * pi / (2.5 * 2.5 * 2.5), 1e-12);
    expect_all_included(s, "z_local", 0, 0);
    expect_all_included(s, "n_neighbours", 6, 0);
    const double x = 1.0 / 2.5;
    expect_all_included(s, "omega_tot", 6 * 2 * pi * (1 - std::sqrt(1 - x * x)), 1e-11);
    // Each pair with at least one bulk end, once.
    std::set<std::pair<std::int64_t, std::int64_t>> pairs;
    for (std::size_t i = 0; i < c.size(); ++i)
        for (auto k = c.offsets[i]; k < c.offsets[i + 1]; ++k)
            if (s.bulk.included[i] || s.bulk.included[c.neighbours[k]])
                pairs.emplace(std::min<std::int64_t>(i, c.neighbours[k]), std::max<std::int64_t>(i, c.neighbours[k]));
    EXPECT_EQ(s.bulk_gaps.size(), pairs.size());
    for (double g : s.bulk_gaps) EXPECT_NEAR(g, 0.5, 1e-14);
}

TEST(Lattices, ContactToleranceDecidesNearlyTouchingPairs) {
    const CellComplex c = lattice::simple_cubic(4, 4, 12, 2 * (1 + 1e-3), 1.0, 1.0);
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 3;
    expect_all_included(compute_local_stats(c, o, "sc"), "z_local", 0, 0);
    o.pairs.contact_tolerance = 3e-3;  // gap is 2e-3 r0
    expect_all_included(compute_local_stats(c, o, "sc"), "z_local", 6, 0);
}

TEST(Lattices, DemContactListGivesSecondCount) {
    CellComplex c = lattice::simple_cubic(4, 4, 12, 2.0, 1.0, 1.0);
    // DEM contacts only along x (e.g. chains): z_dem = 2 while geometry says 6.
    for (std::size_t i = 0; i < c.size(); ++i)
        for (auto k = c.offsets[i]; k < c.offsets[i + 1]; ++k) {
            const auto j = c.neighbours[k];
            if (std::size_t(j) > i && std::fabs(c.position[j].y() - c.position[i].y()) < 1e-9 &&
                std::fabs(c.position[j].z() - c.position[i].z()) < 1e-9)
                c.dem_contacts.push_back({std::int64_t(i), j});
        }
    c.has_dem_contacts = true;
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 3;
    LocalStats s = compute_local_stats(c, o, "sc");
    expect_all_included(s, "z_geometric", 6, 0);
    expect_all_included(s, "z_dem", 2, 0);
    expect_all_included(s, "z_local", 6, 0);
    EXPECT_DOUBLE_EQ(s.mean_z_dem, 2);
    o.pairs.contact = "dem";
    s = compute_local_stats(c, o, "sc");
    expect_all_included(s, "z_local", 2, 0);
    EXPECT_EQ(s.pairs.dem_contacts_not_neighbours, 0u);
    // Without a list, --contact dem is a usage error.
    c.has_dem_contacts = false;
    try {
        compute_local_stats(c, o, "sc");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::usage);
    }
}

TEST(Lattices, FaceAreaThresholdDropsSliverFaces) {
    // Add each SC cell's 12 edge neighbours as sliver faces (what a tessellation of a perturbed
    // lattice produces): without a threshold n_b = 18, with 1e-3 n_b = 6 again.
    CellComplex c = lattice::simple_cubic(4, 4, 12, 2.0, 1.0, 1.0);
    CellComplex with_slivers = c;
    with_slivers.neighbours.clear();
    with_slivers.gap.clear();
    with_slivers.face_area.clear();
    with_slivers.offsets = {0};
    for (std::size_t i = 0; i < c.size(); ++i) {
        for (auto k = c.offsets[i]; k < c.offsets[i + 1]; ++k) {
            with_slivers.neighbours.push_back(c.neighbours[k]);
            with_slivers.gap.push_back(c.gap[k]);
            with_slivers.face_area.push_back(c.face_area[k]);
        }
        for (int s = 0; s < 12; ++s) {  // any other particle will do: only the count matters here
            with_slivers.neighbours.push_back((i + 1 + s) % c.size());
            with_slivers.gap.push_back(2 * std::sqrt(2.0) - 2);
            with_slivers.face_area.push_back(1e-9);
        }
        with_slivers.offsets.push_back(with_slivers.neighbours.size());
    }
    LocalStatsOptions o;
    o.bulk.margin_over_r0 = 3;
    expect_all_included(compute_local_stats(with_slivers, o, "sc"), "n_neighbours", 18, 0);
    o.pairs.area_threshold = 1e-3;
    const LocalStats s = compute_local_stats(with_slivers, o, "sc");
    expect_all_included(s, "n_neighbours", 6, 0);
    expect_all_included(s, "omega_tot", 6 * omega_touching_equal, 1e-11);
}

TEST(Lattices, BadCellsRejected) {
    CellComplex c = lattice::simple_cubic(3, 3, 3, 2.0, 1.0, 1.0);
    CellComplex bad = c;
    bad.offsets.pop_back();
    EXPECT_THROW(bad.validate("t"), Error);
    bad = c;
    bad.neighbours[0] = 999;
    EXPECT_THROW(bad.validate("t"), Error);
    bad = c;
    bad.cell_volume[0] = -1;
    try {
        bad.validate("tess.h5");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("/cells/volume[0]"), std::string::npos);
    }
}
