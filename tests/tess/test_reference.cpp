// Cells against an independent direction-quadrature integration of R(w), written here from the
// geometry (ray-surface distances and face normals), not from lib/tess's (a, b) sites:
// polydisperse random configurations, a two-size CsCl lattice and the floor as an object.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <numbers>
#include "tess_test_util.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;
using namespace sizetopo::tess::testing;

namespace {

struct Reference { double volume; std::map<long, double> area; };

// Gauss-Legendre nodes/weights on [-1, 1] by Newton iteration on P_n.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
    x.resize(static_cast<std::size_t>(n));
    w.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = z;
            for (int k = 2; k <= n; ++k) { const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k; p0 = p1; p1 = p2; }
            dp = n * (z * p1 - p0) / (z * z - 1.0);
            const double dz = p1 / dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        x[static_cast<std::size_t>(i)] = z;
        w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
}

// Cell i of the navigation map by brute force over every sphere and periodic image (x, y within
// +-1 box), clip floor z = 0 (or the floor as an object) and clip top z = top:
// R(w) = min over boundaries of the distance along w; V = 1/3 ∫ R^3 dΩ; a face's area element is
// R^2 dΩ / |n̂·w| with n̂ the normal of the surface |x - c_j| - r_j = |x - c_i| - r_i.
Reference ray_reference(const Input& in, std::size_t i, double top, bool floor_object, int n_theta, int n_phi) {
    std::vector<double> gx, gw;
    gauss_legendre(n_theta, gx, gw);
    const Vec3 c = in.positions[i];
    const double ri = in.radii[i];
    struct Other { Vec3 d; double delta; long j; };
    std::vector<Other> others;
    for (std::size_t j = 0; j < in.positions.size(); ++j)
        for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy) {
                if (j == i && sx == 0 && sy == 0) continue;
                const Vec3 d = in.positions[j] + Vec3(sx * in.box.x(), sy * in.box.y(), 0) - c;
                others.push_back({d, in.radii[j] - ri, static_cast<long>(j)});
            }
    Reference ref{0.0, {}};
    for (int a = 0; a < n_theta; ++a) {
        const double u = gx[static_cast<std::size_t>(a)], s = std::sqrt(1.0 - u * u);
        for (int b = 0; b < n_phi; ++b) {
            const double phi = 2.0 * std::numbers::pi * (b + 0.5) / n_phi;
            const Vec3 w(s * std::cos(phi), s * std::sin(phi), u);
            const double d_omega = gw[static_cast<std::size_t>(a)] * 2.0 * std::numbers::pi / n_phi;
            double t = std::numeric_limits<double>::infinity();
            long owner = -1;
            // |t w - D| - r_j = t - r_i  <=>  t = (|D|^2 - delta^2) / (2 (w·D + delta)) when w·D + delta > 0.
            for (const Other& o : others) {
                const double den = 2.0 * (w.dot(o.d) + o.delta);
                if (den <= 0.0) continue;
                const double tj = (o.d.squaredNorm() - o.delta * o.delta) / den;
                if (tj < t) { t = tj; owner = o.j; }
            }
            double t_floor = std::numeric_limits<double>::infinity();
            if (floor_object) { if (w.z() < 1.0) t_floor = (c.z() + ri) / (1.0 - w.z()); }  // t - r_i = z_i + t w_z
            else if (w.z() < 0.0) t_floor = c.z() / -w.z();
            const double t_top = w.z() > 0.0 ? (top - c.z()) / w.z() : std::numeric_limits<double>::infinity();
            if (t_floor < t) { t = t_floor; owner = -1; }
            if (t_top < t) { t = t_top; owner = -1; }
            ref.volume += t * t * t / 3.0 * d_omega;
            if (owner >= 0) {
                const Other* o = nullptr;
                for (const Other& x : others)
                    if (x.j == owner) {
                        const double den = 2.0 * (w.dot(x.d) + x.delta);
                        if (den > 0.0 && std::abs((x.d.squaredNorm() - x.delta * x.delta) / den - t) <= 1e-12 * t) { o = &x; break; }
                    }
                const Vec3 p = t * w;
                const Vec3 normal = ((p - o->d).normalized() - w).normalized();
                ref.area[owner] += t * t * d_omega / std::abs(normal.dot(w));
            }
        }
    }
    return ref;
}

void expect_matches_reference(const Input& in, const Result& r, std::size_t i, double top, bool floor_object) {
    const Reference ref = ray_reference(in, i, top, floor_object, 400, 800);
    // Direction quadrature of a function with kinks along the cell edges converges as ~N^-1.25
    // (measured with this test's reference): 3.2e5 directions give ~1e-6; allow 2e-5. Face areas converge
    // more slowly (grazing faces weigh 1/|n·w|): 5e-3 on faces above 5 % of the cell's surface.
    EXPECT_NEAR(r.volume[i] / ref.volume, 1.0, 2e-5) << "cell " << i;
    double total = 0.0;
    for (const auto& [j, a] : ref.area) total += a;
    std::map<long, double> mine;
    for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k)
        mine[static_cast<long>(r.neighbours[static_cast<std::size_t>(k)])] += r.face_area[static_cast<std::size_t>(k)];
    for (const auto& [j, a] : ref.area) {
        if (a < 0.05 * total) continue;  // small faces are poorly resolved by the directions
        ASSERT_TRUE(mine.count(j)) << "cell " << i << " misses neighbour " << j;
        EXPECT_NEAR(mine[j] / a, 1.0, 5e-3) << "cell " << i << " face " << j;
    }
    for (const auto& [j, a] : mine)
        if (a > 0.05 * total) { EXPECT_TRUE(ref.area.count(j)) << "cell " << i << " has a face " << j << " the rays never hit"; }
}

}  // namespace

TEST(ReferenceQuadrature, RandomPolydisperseCells) {
    // Gaussian radii sigma = 0.4 (size ratios up to ~19): the cells a voro++ check cannot cover.
    const Input in = rsa(60, 0.4, 0.3, 21, 1.5);
    Options opt;
    opt.top_clip = in.box.z();
    const Result r = tessellate(in, opt);
    for (std::size_t i : {0u, 23u, 59u}) expect_matches_reference(in, r, i, in.box.z(), false);
}

TEST(ReferenceQuadrature, TwoSizeCsClLattice) {
    // Big spheres (r = 0.45) at the corners of unit cubes, small ones (r = 0.2) at the centres.
    Input in;
    const int n = 3;
    in.box = Vec3(n, n, n);
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                in.positions.emplace_back(x + 0.25, y + 0.25, z + 0.25);
                in.radii.push_back(0.45);
                in.positions.emplace_back(x + 0.75, y + 0.75, z + 0.75);
                in.radii.push_back(0.2);
            }
    Options opt;
    opt.top_clip = n;
    const Result r = tessellate(in, opt);
    // Middle layer: cell volumes repeat exactly across the lattice.
    for (std::size_t i = 0; i < r.size(); ++i)
        if (std::abs(in.positions[i].z() - in.positions[18].z()) < 1e-12 || std::abs(in.positions[i].z() - in.positions[19].z()) < 1e-12) {
            EXPECT_NEAR(r.volume[i], r.volume[18 + i % 2], 1e-12);
        }
    EXPECT_NEAR(r.volume[18] + r.volume[19], 1.0, 1e-12);  // the two cells tile the unit cube
    expect_matches_reference(in, r, 18, n, false);
    expect_matches_reference(in, r, 19, n, false);
    expect_matches_reference(in, r, 0, n, false);  // at the floor
    expect_matches_reference(in, r, 53, n, false);  // at the top
}

TEST(ReferenceQuadrature, FloorAsAnObject) {
    const Input in = rsa(40, 0.4, 0.3, 22, 1.0);
    Options opt;
    opt.top_clip = in.box.z();
    opt.floor = Floor::object;
    const Result r = tessellate(in, opt);
    int floor_cells = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        if (!(r.status[i] & status_touches_floor)) continue;
        if (++floor_cells > 3) break;
        expect_matches_reference(in, r, i, in.box.z(), true);
    }
    EXPECT_GT(floor_cells, 0);
}
