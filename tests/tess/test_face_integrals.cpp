// Per-face solid angle and cone volume (Result::face_solid_angle, face_volume): closure (4π and
// the cell volume), the radical backend's planar faces against voro++'s polygons (Van Oosterom &
// Strackee's solid angle of a triangle, the pyramid volume area · distance / 3), and the curved
// navigation-map faces against a brute-force census of directions.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <numbers>
#include "tess_test_util.hpp"
#include "voro_cells.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;
using namespace sizetopo::tess::testing;

namespace {

constexpr double four_pi = 4.0 * std::numbers::pi;

// Solid angle of the triangle (a, b, c) seen from the origin: Van Oosterom & Strackee, IEEE
// Trans. Biomed. Eng. 30, 125 (1983), tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|).
double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    return std::abs(2.0 * std::atan2(num, den));
}

void expect_closed_cells_sum_up(const Result& r) {
    int checked = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        if (r.status[i] != status_interior) continue;
        double omega = 0.0, volume = 0.0;
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            omega += r.face_solid_angle[static_cast<std::size_t>(k)];
            volume += r.face_volume[static_cast<std::size_t>(k)];
            EXPECT_GT(r.face_solid_angle[static_cast<std::size_t>(k)], 0.0);
        }
        EXPECT_NEAR(omega, four_pi, 1e-9) << "cell " << i;
        EXPECT_NEAR(volume / r.volume[i], 1.0, 1e-12) << "cell " << i;
        ++checked;
    }
    EXPECT_GT(checked, 50);
}

}  // namespace

// The solid angles close independently of how they were integrated; the face volumes add up to
// the cell's volume by construction (the solver sums them), so that half only checks that no face
// is lost between the solver and the output. The volumes are validated against voro++ and the
// census below.
TEST(FaceIntegrals, InteriorCellsCloseInSolidAngleAndVolume) {
    const Input in = rsa(300, 0.4, 0.35, 21);
    Options opt;
    opt.top_clip = in.box.z();
    expect_closed_cells_sum_up(tessellate(in, opt));
    opt.method = "radical";
    expect_closed_cells_sum_up(tessellate(in, opt));
}

TEST(FaceIntegrals, SimpleCubicFacesAreSixthsOfTheSphere) {
    const Input in = simple_cubic(4, 4, 0.3);
    Options opt;
    opt.top_clip = 4.0;
    const Result r = tessellate(in, opt);
    for (std::size_t k = 0; k < r.face_solid_angle.size(); ++k) {
        EXPECT_NEAR(r.face_solid_angle[k], four_pi / 6.0, 1e-12);
        EXPECT_NEAR(r.face_volume[k], 1.0 / 6.0, 1e-12);  // a pyramid of the unit cube: 1 · (1/2) / 3
    }
}

TEST(FaceIntegrals, RadicalFacesMatchVoroPlusPlusPolygons) {
    const Input in = rsa(300, 0.4, 0.3, 22);
    Options opt;
    opt.method = "radical";
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    std::vector<int> nb, fv;
    std::vector<double> verts, areas, normals;
    int compared = 0, failures = 0;
    for_each_voro_cell(in, in.box.z(), true, [&](std::size_t i, voro::voronoicell_neighbor& c) {
        if (r.status[i] != status_interior) return;
        c.neighbors(nb);
        c.face_vertices(fv);
        c.vertices(0.0, 0.0, 0.0, verts);  // relative to the particle
        c.face_areas(areas);
        c.normals(normals);
        // voro++ faces per neighbour (one face each in a periodic radical tessellation of these sizes)
        std::map<long, std::pair<double, double>> theirs;
        std::size_t at = 0;
        for (std::size_t f = 0; f < nb.size(); ++f) {
            const int count = fv[at];
            auto vertex = [&](int q) { const int v = fv[at + 1 + static_cast<std::size_t>(q)]; return Vec3(verts[3 * v], verts[3 * v + 1], verts[3 * v + 2]); };
            double omega = 0.0;
            for (int q = 1; q + 1 < count; ++q) omega += triangle_solid_angle(vertex(0), vertex(q), vertex(q + 1));
            const Vec3 normal(normals[3 * f], normals[3 * f + 1], normals[3 * f + 2]);
            const double distance = std::abs(normal.dot(vertex(0)));
            theirs[nb[f]] = {omega, areas[f] * distance / 3.0};
            at += static_cast<std::size_t>(count) + 1;
        }
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            const std::size_t f = static_cast<std::size_t>(k);
            const auto it = theirs.find(static_cast<long>(r.neighbours[f]));
            ASSERT_NE(it, theirs.end());
            ++compared;
            if ((std::abs(r.face_solid_angle[f] - it->second.first) > 1e-9 || std::abs(r.face_volume[f] / it->second.second - 1.0) > 1e-8) &&
                ++failures <= 5)
                ADD_FAILURE() << "cell " << i << " face " << r.neighbours[f] << ": solid angle " << r.face_solid_angle[f] << " vs "
                              << it->second.first << ", volume " << r.face_volume[f] << " vs " << it->second.second;
        }
    });
    EXPECT_GT(compared, 1000);
    EXPECT_EQ(failures, 0);
}

TEST(FaceIntegrals, NavigationFacesMatchACensusOfDirections) {
    // Curved faces (polydisperse navigation map): along a direction w from centre i, the sheet of
    // neighbour j (vector d, Δ = r_j - r_i) is at t = (|d|² - Δ²) / (2 (w·d + Δ)) where w·d + Δ > 0
    // (|x| - r_i = |x - d| - r_j squared once). The face owning w is the nearest sheet; counting
    // M quasi-uniform directions (Fibonacci sphere) estimates each face's solid angle, and
    // Σ t³/3 · 4π/M its cone volume.
    const Input in = rsa(200, 0.4, 0.35, 23);
    Options opt;
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    const int directions = 400000;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    int cells = 0;
    for (std::size_t i = 0; i < r.size() && cells < 4; ++i) {
        if (r.status[i] != status_interior) continue;
        ++cells;
        struct Candidate { long j; Vec3 d; double delta; };
        std::vector<Candidate> candidates;
        const double reach = 2.0 * r.max_distance[i];
        for (std::size_t j = 0; j < in.positions.size(); ++j)
            for (int sx = -1; sx <= 1; ++sx)
                for (int sy = -1; sy <= 1; ++sy) {
                    if (j == i && sx == 0 && sy == 0) continue;
                    const Vec3 d = in.positions[j] + Vec3(sx * in.box.x(), sy * in.box.y(), 0.0) - in.positions[i];
                    if (d.norm() < reach + in.radii[j]) candidates.push_back({static_cast<long>(j), d, in.radii[j] - in.radii[i]});
                }
        std::map<long, std::pair<double, double>> census;  // neighbour -> (count, Σ t³)
        for (int q = 0; q < directions; ++q) {
            const double z = 1.0 - (2.0 * q + 1.0) / directions, s = std::sqrt(1.0 - z * z), a = golden * q;
            const Vec3 w(s * std::cos(a), s * std::sin(a), z);
            double best = INFINITY;
            long owner = -1;
            for (const Candidate& c : candidates) {
                const double den = w.dot(c.d) + c.delta;
                if (!(den > 0.0)) continue;
                const double t = (c.d.squaredNorm() - c.delta * c.delta) / (2.0 * den);
                if (t < best) { best = t; owner = c.j; }
            }
            ASSERT_GE(owner, 0);
            auto& e = census[owner];
            e.first += 1.0;
            e.second += best * best * best;
        }
        const double d_omega = four_pi / directions, spacing = std::sqrt(d_omega);
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            const std::size_t f = static_cast<std::size_t>(k);
            const auto& e = census[static_cast<long>(r.neighbours[f])];
            const double omega = e.first * d_omega, volume = e.second * d_omega / 3.0;
            // A census miscounts only directions within a spacing of the face's edge, about
            // P / spacing of them for a perimeter P (at most that of a disc of 6× the face's
            // solid angle, 2π·√(6Ω/π)), with signs that cancel at random along the edge: 4 of
            // √(P / spacing) directions of dΩ each. Each carries at most R³/3 of volume (R: the
            // cell's farthest point). The errors seen stay below 1/8 of this, which is ≈ 1 % of a face of 0.4 sr.
            const double perimeter = 2.0 * std::numbers::pi * std::sqrt(6.0 * r.face_solid_angle[f] / std::numbers::pi);
            const double tol = 4.0 * std::sqrt(perimeter / spacing) * d_omega;
            const double reach3 = r.max_distance[i] * r.max_distance[i] * r.max_distance[i];
            EXPECT_NEAR(r.face_solid_angle[f], omega, tol) << "cell " << i << " face " << r.neighbours[f];
            EXPECT_NEAR(r.face_volume[f], volume, tol * reach3 / 3.0) << "cell " << i << " face " << r.neighbours[f];
        }
    }
    EXPECT_EQ(cells, 4);
}
