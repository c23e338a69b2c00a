// Whole tessellations against voro++ (monodisperse navigation map = ordinary Voronoi; radical =
// voro++'s radical), exact lattices, box volume, invariances, symmetry and bad input.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <tuple>
#include "core/error.hpp"
#include "tess_test_util.hpp"
#include "voro_cells.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;
using namespace sizetopo::tess::testing;

namespace {

struct VoroCell { double volume; std::vector<std::pair<long, double>> faces; };

// voro++'s cells of `in` (volume and faces to other particles, sorted; voro_cells.hpp).
std::vector<VoroCell> voro_cells(const Input& in, double height, bool radical) {
    std::vector<VoroCell> cells(in.positions.size());
    std::vector<int> nb;
    std::vector<double> areas;
    for_each_voro_cell(in, height, radical, [&](std::size_t i, voro::voronoicell_neighbor& c) {
        VoroCell& out = cells[i];
        out.volume = c.volume();
        c.neighbors(nb);
        c.face_areas(areas);
        for (std::size_t f = 0; f < nb.size(); ++f)
            if (nb[f] >= 0) out.faces.emplace_back(nb[f], areas[f]);
        std::sort(out.faces.begin(), out.faces.end());
    });
    return cells;
}

// Faces above `fraction` of the cell's sphere-face area.
std::vector<std::pair<long, double>> significant(const std::vector<std::pair<long, double>>& faces, double fraction) {
    double total = 0.0;
    for (const auto& f : faces) total += f.second;
    std::vector<std::pair<long, double>> out;
    for (const auto& f : faces)
        if (f.second > fraction * total) out.push_back(f);
    return out;
}

void expect_same_cells_as_voro(const Input& in, const Result& r, const std::vector<VoroCell>& ref, double tol) {
    int volume_failures = 0, face_failures = 0;
    for (std::size_t i = 0; i < in.positions.size(); ++i) {
        if (std::abs(r.volume[i] / ref[i].volume - 1.0) > tol && ++volume_failures <= 5)
            ADD_FAILURE() << "cell " << i << ": volume " << r.volume[i] << " vs voro++ " << ref[i].volume;
        const auto mine = significant(faces_of(r, i), 1e-9), theirs = significant(ref[i].faces, 1e-9);
        bool same = mine.size() == theirs.size();
        for (std::size_t f = 0; same && f < mine.size(); ++f)
            same = mine[f].first == theirs[f].first && std::abs(mine[f].second / theirs[f].second - 1.0) < 1e-8;
        if (!same && ++face_failures <= 5) ADD_FAILURE() << "cell " << i << ": faces differ from voro++ (" << mine.size() << " vs " << theirs.size() << ")";
    }
    EXPECT_EQ(volume_failures, 0);
    EXPECT_EQ(face_failures, 0);
}

}  // namespace

TEST(Tessellation, MonodisperseNavigationMapIsVoronoiOfVoroPlusPlus) {
    // Equal radii: the navigation map is the ordinary Voronoi tessellation.
    const Input in = rsa(400, 0.0, 0.3, 11);
    ASSERT_EQ(in.positions.size(), 400u);
    Options opt;
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    expect_same_cells_as_voro(in, r, voro_cells(in, in.box.z(), false), 1e-10);
}

TEST(Tessellation, RadicalBackendIsVoroPlusPlusRadical) {
    const Input in = rsa(400, 0.4, 0.3, 12);
    Options opt;
    opt.method = "radical";
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    expect_same_cells_as_voro(in, r, voro_cells(in, in.box.z(), true), 1e-10);
}

TEST(Tessellation, PolydisperseCellsFillTheClippedBox) {
    const Input in = rsa(600, 0.4, 0.35, 13);
    Options opt;
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    double sum = 0.0;
    for (double v : r.volume) sum += v;
    EXPECT_NEAR(sum / (in.box.x() * in.box.y() * in.box.z()), 1.0, 1e-12);
    for (std::int32_t s : r.status) EXPECT_EQ(s & status_unbounded, 0);
}

TEST(Tessellation, TriangulationPairsEqualAllPairs) {
    // The regular-triangulation proposal of face pairs loses nothing against testing every pair.
    const Input in = rsa(150, 0.4, 0.35, 14);
    Options fast, slow;
    fast.top_clip = slow.top_clip = in.box.z();
    slow.all_pairs = true;
    const Result a = tessellate(in, fast), b = tessellate(in, slow);
    ASSERT_EQ(a.neighbours, b.neighbours);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a.volume[i] / b.volume[i], 1.0, 1e-12);
    for (std::size_t k = 0; k < a.face_area.size(); ++k) EXPECT_NEAR(a.face_area[k] / b.face_area[k], 1.0, 1e-10);
}

TEST(Tessellation, SimpleCubicLatticeIsExactIncludingFloorAndTopCells) {
    // Unit cubes; the clip planes z = 0 and z = 4 are mirror planes of the lattice.
    const Input in = simple_cubic(4, 4, 0.5);
    Options opt;
    opt.top_clip = 4.0;
    const Result r = tessellate(in, opt);
    for (std::size_t i = 0; i < r.size(); ++i) {
        EXPECT_NEAR(r.volume[i], 1.0, 1e-12) << i;
        EXPECT_NEAR(r.phi_local[i], std::numbers::pi / 6.0, 1e-12);
        const double z = in.positions[i].z();
        const int expected = 6 - (z < 1 ? 1 : 0) - (z > 3 ? 1 : 0);
        ASSERT_EQ(r.neighbour_offsets[i + 1] - r.neighbour_offsets[i], expected) << i;
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            EXPECT_NEAR(r.face_area[static_cast<std::size_t>(k)], 1.0, 1e-12);
            EXPECT_NEAR(r.gap[static_cast<std::size_t>(k)], 0.0, 1e-12);
        }
        EXPECT_EQ((r.status[i] & status_touches_floor) != 0, z < 1);
        EXPECT_EQ((r.status[i] & status_touches_top) != 0, z > 3);
        EXPECT_NEAR(r.wall_area[i], (z < 1) + (z > 3), 1e-12);
    }
}

TEST(Tessellation, FaceCentredCubicLatticeIsExactIncludingFloorAndTopCells) {
    // 3x3x4 conventional cells of edge 1; layers at z = 1/4 + k/2. Cells not next to a clip plane
    // are rhombic dodecahedra of volume 1/4 with 12 faces of area sqrt(2)/8.
    Input in;
    const int n = 3, nz = 4;
    in.box = Vec3(n, n, nz);
    const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                for (const Vec3& b : basis) {
                    in.positions.push_back(Vec3(x, y, z) + b + Vec3(0.25, 0.25, 0.25));
                    in.radii.push_back(std::sqrt(2.0) / 4.0);
                }
    Options opt;
    opt.top_clip = nz;
    const Result r = tessellate(in, opt);
    double sum = 0.0;
    int interior = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        sum += r.volume[i];
        const double z = in.positions[i].z();
        if (z < 0.5 || z > nz - 0.5) {
            // Next to a clip plane the layer beyond is missing: upper half of the dodecahedron on a
            // square prism of height 1/4 (volume still 1/4); 8 neighbours, the 4 in-plane faces
            // 3/2 of sqrt(2)/8 (half a rhombus plus a 1/sqrt(2) x 1/4 rectangle).
            EXPECT_NEAR(r.volume[i], 0.25, 1e-12);
            ASSERT_EQ(r.neighbour_offsets[i + 1] - r.neighbour_offsets[i], 8);
            int big = 0;
            for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
                const double x = r.face_area[static_cast<std::size_t>(k)] / (std::sqrt(2.0) / 8.0);
                big += std::abs(x - 1.5) < 1e-11;
                EXPECT_TRUE(std::abs(x - 1.5) < 1e-11 || std::abs(x - 1.0) < 1e-11) << x;
            }
            EXPECT_EQ(big, 4);
            EXPECT_NEAR(r.wall_area[i], 0.5, 1e-12);  // the square a/sqrt(2) x a/sqrt(2)
            continue;
        }
        ++interior;
        EXPECT_EQ(r.status[i], status_interior);
        EXPECT_NEAR(r.volume[i], 0.25, 1e-12);
        ASSERT_EQ(r.neighbour_offsets[i + 1] - r.neighbour_offsets[i], 12);
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k)
            EXPECT_NEAR(r.face_area[static_cast<std::size_t>(k)], std::sqrt(2.0) / 8.0, 1e-12);
    }
    EXPECT_GT(interior, 0);
    EXPECT_NEAR(sum, n * n * nz, 1e-11);
}

TEST(Tessellation, InvariantUnderUniformRadiusShiftTranslationAndScaling) {
    const Input in = rsa(300, 0.4, 0.3, 15);
    Options opt;
    opt.top_clip = in.box.z();
    const Result base = tessellate(in, opt);

    Input shrunk = in;  // r -> r - 0.05 for every sphere: only radius differences matter
    for (double& r : shrunk.radii) r -= 0.05;
    const Result s = tessellate(shrunk, opt);
    ASSERT_EQ(s.neighbours, base.neighbours);
    for (std::size_t i = 0; i < base.size(); ++i) EXPECT_NEAR(s.volume[i] / base.volume[i], 1.0, 1e-11);
    for (std::size_t k = 0; k < base.face_area.size(); ++k) EXPECT_NEAR(s.face_area[k] / base.face_area[k], 1.0, 1e-9);

    Input moved = in;  // periodic translation by (L/3, L/5) modulo L
    for (Vec3& p : moved.positions) {
        p.x() = std::fmod(p.x() + in.box.x() / 3.0, in.box.x());
        p.y() = std::fmod(p.y() + in.box.y() / 5.0, in.box.y());
    }
    const Result t = tessellate(moved, opt);
    for (std::size_t i = 0; i < base.size(); ++i) {
        EXPECT_NEAR(t.volume[i] / base.volume[i], 1.0, 1e-11);
        const auto a = faces_of(base, i), b = faces_of(t, i);
        ASSERT_EQ(a.size(), b.size()) << i;
        for (std::size_t f = 0; f < a.size(); ++f) {
            EXPECT_EQ(a[f].first, b[f].first);
            EXPECT_NEAR(a[f].second / b[f].second, 1.0, 1e-9);
        }
    }

    const double scale = 2.5;
    Input big = in;
    for (Vec3& p : big.positions) p *= scale;
    for (double& r : big.radii) r *= scale;
    big.box *= scale;
    Options big_opt = opt;
    big_opt.top_clip = opt.top_clip * scale;
    const Result g = tessellate(big, big_opt);
    ASSERT_EQ(g.neighbours, base.neighbours);
    for (std::size_t i = 0; i < base.size(); ++i) EXPECT_NEAR(g.volume[i] / (base.volume[i] * scale * scale * scale), 1.0, 1e-11);
    for (std::size_t k = 0; k < base.face_area.size(); ++k) {
        EXPECT_NEAR(g.face_area[k] / (base.face_area[k] * scale * scale), 1.0, 1e-9);
        EXPECT_NEAR(g.gap[k], base.gap[k] * scale, 1e-9 * scale);
    }
}

TEST(Tessellation, NeighbourRelationIsSymmetricWithEqualAreas) {
    const Input in = rsa(500, 0.4, 0.35, 16);
    const Result r = tessellate(in, Options{});  // free top: some cells unbounded
    std::map<std::tuple<long, long, int, int, int>, double> face;
    for (std::size_t i = 0; i < r.size(); ++i)
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            const auto& s = r.image_shift[static_cast<std::size_t>(k)];
            face[{static_cast<long>(i), static_cast<long>(r.neighbours[static_cast<std::size_t>(k)]), s[0], s[1], s[2]}] = r.face_area[static_cast<std::size_t>(k)];
        }
    int asymmetric = 0, unbounded = 0;
    for (const auto& [key, area] : face) {
        const auto [i, j, sx, sy, sz] = key;
        const auto it = face.find({j, i, -sx, -sy, -sz});
        if (it == face.end()) { ++asymmetric; continue; }
        EXPECT_NEAR(it->second / area, 1.0, 1e-9) << i << " " << j;
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
        if (r.status[i] & status_unbounded) { ++unbounded; EXPECT_TRUE(std::isnan(r.volume[i])); }
        else EXPECT_TRUE(std::isfinite(r.volume[i]) && r.volume[i] > 0.0);
    }
    EXPECT_EQ(asymmetric, 0);
    EXPECT_GT(unbounded, 0);
}

TEST(Tessellation, OverlappingSoftSpheresGiveNegativeGapsNotErrors) {
    // Two spheres overlapping by 1 % of the radius (a JKR contact): the face passes through the lens.
    Input in;
    in.box = Vec3(10, 10, 10);
    in.positions = {Vec3(5, 5, 5), Vec3(6.98, 5, 5)};
    in.radii = {1.0, 1.0};
    in.periodic = {false, false, false};  // walls all round: only the pair itself
    Options opt;
    opt.top_clip = 10;
    const Result r = tessellate(in, opt);
    ASSERT_EQ(r.neighbours.size(), 2u);
    EXPECT_NEAR(r.gap[0], -0.02, 1e-12);
    EXPECT_NEAR(r.volume[0] + r.volume[1], 1000.0, 1e-9);
}

TEST(Tessellation, BadInputIsRejectedWithOneClearMessage) {
    auto message = [](const Input& in, const Options& opt) -> std::string {
        try {
            tessellate(in, opt, "p.h5");
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::bad_data);
            return e.what();
        }
        return "no error";
    };
    Input two;
    two.box = Vec3(10, 10, 10);
    two.positions = {Vec3(5, 5, 5), Vec3(5.5, 5, 5)};
    two.radii = {2.0, 0.5};  // the small sphere lies inside the big one
    EXPECT_NE(message(two, Options{}).find("sphere 0 and sphere 1"), std::string::npos);

    Input nan = two;
    nan.radii = {1.0, 1.0};
    nan.positions[1].y() = std::nan("");
    EXPECT_NE(message(nan, Options{}).find("sphere 1 has a non-finite coordinate"), std::string::npos);

    EXPECT_NE(message(Input{}, Options{}).find("no spheres"), std::string::npos);

    Input small = two;
    small.positions[1] = Vec3(2, 2, 2);
    small.radii = {1.0, 1.0};
    small.box = Vec3(1.5, 10, 10);
    EXPECT_NE(message(small, Options{}).find("periodic edge x"), std::string::npos);

    Input below = small;
    below.box = Vec3(10, 10, 10);
    below.positions[1].z() = -0.1;
    EXPECT_NE(message(below, Options{}).find("below the floor"), std::string::npos);
}

TEST(Tessellation, BitwiseIdenticalWhateverTheThreadCount) {
    const Input in = rsa(400, 0.4, 0.35, 17);
    Options one, two;
    one.threads = 1;
    two.threads = 2;
    const Result a = tessellate(in, one), b = tessellate(in, two);
    EXPECT_EQ(a.neighbours, b.neighbours);
    EXPECT_EQ(a.status, b.status);
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(std::isnan(a.volume[i]) && std::isnan(b.volume[i]))) { EXPECT_EQ(a.volume[i], b.volume[i]) << i; }
    EXPECT_EQ(a.face_area, b.face_area);
    EXPECT_EQ(a.wall_area, b.wall_area);
}

// A sphere far above the bed (a rebounding sphere in flight) under a free top: its cell is
// reported unbounded without faces instead of a search over the whole bed, and the bed's interior
// cells are those of the bed alone.
TEST(Tessellation, IsolatedSphereAboveTheBedIsUnboundedWithoutFaces) {
    const Input bed = simple_cubic(4, 4, 0.5);
    Input with_flyer = bed;
    with_flyer.positions.emplace_back(2.0, 2.0, bed.positions.back().z() + 60.0);
    with_flyer.radii.push_back(0.5);
    const Result alone = tessellate(bed, Options{});
    const Result r = tessellate(with_flyer, Options{});
    const std::size_t flyer = with_flyer.positions.size() - 1;
    EXPECT_EQ(r.status[flyer], status_unbounded);
    EXPECT_TRUE(std::isnan(r.volume[flyer]));
    EXPECT_EQ(r.neighbour_offsets[flyer + 1], r.neighbour_offsets[flyer]);
    for (std::size_t i = 0; i < bed.positions.size(); ++i)
        if (alone.status[i] == status_interior) {
            EXPECT_EQ(r.status[i], status_interior) << i;
            EXPECT_NEAR(r.volume[i], alone.volume[i], 1e-12 * alone.volume[i]) << i;
        }
}
