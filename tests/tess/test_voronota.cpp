// Neighbour pairs of a fully periodic polydisperse packing against Voronota's exact vertices of the
// additively weighted Voronoi diagram (Olechnovič & Venclovas 2014; Debian package `voronota`).
#include <gtest/gtest.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unistd.h>
#include "tess_test_util.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;
using namespace sizetopo::tess::testing;

namespace {

using Pair = std::tuple<long, long, int, int, int>;  // i <= j, image shift of j seen from i

// Orders a pair so that i < j (or i == j with the shift lexicographically positive).
Pair canonical(long i, long j, std::array<int, 3> s) {
    if (i > j || (i == j && s < std::array<int, 3>{0, 0, 0})) { std::swap(i, j); s = {-s[0], -s[1], -s[2]}; }
    return {i, j, s[0], s[1], s[2]};
}

bool have_voronota() { return std::system("command -v voronota > /dev/null 2>&1") == 0; }

}  // namespace

TEST(Voronota, NeighbourPairsEqualThoseOfExactVertices) {
    if (!have_voronota()) GTEST_SKIP() << "voronota not installed (Debian package voronota); neighbour cross-check skipped";
    Input in = rsa(120, 0.4, 0.35, 31);
    in.periodic = {true, true, true};
    const Result r = tessellate(in, Options{});
    std::set<Pair> mine;
    for (std::size_t i = 0; i < r.size(); ++i)
        for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
            const auto& s = r.image_shift[static_cast<std::size_t>(k)];
            mine.insert(canonical(static_cast<long>(i), static_cast<long>(r.neighbours[static_cast<std::size_t>(k)]), {s[0], s[1], s[2]}));
        }

    // Balls: the packing and its 26 periodic images; vertices are kept once, inside the box.
    const std::string dir = ::testing::TempDir();
    const std::string balls = dir + "/voronota_balls_" + std::to_string(getpid()) + ".txt", out = balls + ".out";
    std::vector<std::pair<long, std::array<int, 3>>> ball_of;
    {
        std::ofstream f(balls);
        f.precision(17);
        for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy)
                for (int sz = -1; sz <= 1; ++sz)
                    for (std::size_t j = 0; j < in.positions.size(); ++j) {
                        const Vec3 p = in.positions[j] + Vec3(sx * in.box.x(), sy * in.box.y(), sz * in.box.z());
                        f << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << in.radii[j] << '\n';
                        ball_of.push_back({static_cast<long>(j), {sx, sy, sz}});
                    }
    }
    ASSERT_EQ(std::system(("voronota calculate-vertices < " + balls + " > " + out).c_str()), 0);
    std::set<Pair> theirs;
    std::ifstream v(out);
    std::string line;
    std::size_t vertices = 0;
    while (std::getline(v, line)) {
        std::istringstream row(line);
        long q[4];
        double x, y, z, radius;
        if (!(row >> q[0] >> q[1] >> q[2] >> q[3] >> x >> y >> z >> radius)) continue;
        if (!(x >= 0 && x < in.box.x() && y >= 0 && y < in.box.y() && z >= 0 && z < in.box.z())) continue;
        ++vertices;
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) {
                const auto& [ia, sa] = ball_of[static_cast<std::size_t>(q[a])];
                const auto& [ib, sb] = ball_of[static_cast<std::size_t>(q[b])];
                theirs.insert(canonical(ia, ib, {sb[0] - sa[0], sb[1] - sa[1], sb[2] - sa[2]}));
            }
    }
    std::remove(balls.c_str());
    std::remove(out.c_str());
    ASSERT_GT(vertices, 100u);
    int missing = 0, extra = 0;
    for (const Pair& p : theirs) missing += !mine.count(p);
    for (const Pair& p : mine) extra += !theirs.count(p);
    // Every pair of a vertex is a face; a face without vertices (a closed loop) would be ours only.
    EXPECT_EQ(missing, 0) << "pairs of Voronota vertices that are not our neighbours";
    EXPECT_EQ(extra, 0) << "our neighbour pairs without a Voronota vertex (faces without vertices?)";
    EXPECT_GT(mine.size(), 600u);
}
