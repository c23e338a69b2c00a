// The occlusion variant of step (vi) (docs/model.md, "The occlusion variant"): the shadowing rule
// on explicit neighbours, its closed form in the monodisperse all-contact limit, the fast path
// against the plain reference loop (which walks a sorted order instead of the O(n^2) products).
// The same cells on every SIMD level: Model.IdenticalOnEverySimdLevel.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include "model/geometry.hpp"
#include "model/monte_carlo.hpp"
#include "model/presets.hpp"
#include "model_runs.hpp"

using namespace sizetopo;
using namespace sizetopo::model;
using namespace sizetopo::model::testing;
constexpr double pi = std::numbers::pi;

namespace {
ModelParams occlusion(const char* preset, SizeKind kind, double sigma) {
    ModelParams p;
    apply_preset(preset, p);
    p.sizes.kind = kind;
    p.sizes.sigma = sigma;
    p.redistribution = Redistribution::occlusion;
    return p;
}
}  // namespace

TEST(Occlusion, ShadowsInTheOrderOfTheGaps) {
    // three neighbours given far, near, middle: the nearest keeps its whole cap, the middle one
    // what the nearest leaves, the farthest what both leave; a tie goes to the earlier index.
    const double d_s[] = {1.0, 0.0, 0.5, 0.0};
    const double omega[] = {0.4, 1.0, 0.7, 0.9};
    double visible[4];
    const double sum = occluded_solid_angles(4, d_s, omega, visible);
    const double q = [](double o) { return 1 - o / (4 * pi); }(1.0), q3 = 1 - 0.9 / (4 * pi), q2 = 1 - 0.7 / (4 * pi);
    EXPECT_DOUBLE_EQ(visible[1], 1.0);
    EXPECT_DOUBLE_EQ(visible[3], 0.9 * q);
    EXPECT_DOUBLE_EQ(visible[2], 0.7 * q * q3);
    EXPECT_DOUBLE_EQ(visible[0], 0.4 * q * q3 * q2);
    EXPECT_DOUBLE_EQ(sum, visible[0] + visible[1] + visible[2] + visible[3]);
}

TEST(Occlusion, MonodisperseAllContactLimitIsClosedForm) {
    // Mono, every neighbour a contact (p_c = 1, Omega* = 3.2 pi): n_b = 11 or 12 caps of
    // Omega_0 = 2 pi (1 - sqrt 3 / 2), shadowed one after the other: visible_k = Omega_0 q^k,
    // q = 1 - Omega_0 / (4 pi), scaled to 4 pi: w_k = Omega'_k / (2 pi) = 2 q^k (1 - q) / (1 - q^n).
    // With r_c = r_p = 1, d_s = 0, Eq. 7 is V = (pi/3) w (2 - w) / (1 - w)^2, so
    // phi(n) = 4 / sum_k w_k (2 - w_k) / (1 - w_k)^2 (for equal shares, w = 2/n, this is the
    // paper's 4 c^2 / (n (1 - c^2)), c = 1 - 2/n).
    ModelParams p = occlusion("non-adhesive", SizeKind::mono, 0.0);
    p.p_c = 1.0;
    const double omega0 = 2 * pi * (1 - std::sqrt(3.0) / 2), q = 1 - omega0 / (4 * pi);
    auto phi = [&](int n) {
        double s = 0;
        for (int k = 0; k < n; ++k) {
            const double w = 2 * std::pow(q, k) * (1 - q) / (1 - std::pow(q, n));
            s += w * (2 - w) / ((1 - w) * (1 - w));
        }
        return 4 / s;
    };
    auto phi_equal = [](int n) { const double c = 1 - 2.0 / n; return 4 * c * c / (n * (1 - c * c)); };
    EXPECT_LT(phi(12), phi_equal(12));  // unequal shares of one sphere: a larger cell (Eq. 7 is convex in w)
    const RunResult r = run(p, 100000, 5, 1, true);
    for (const Cell& c : r.cells) {
        ASSERT_TRUE(c.n_b == 11 || c.n_b == 12);
        ASSERT_NEAR(c.phi_local, phi(c.n_b), 1e-12) << c.n_b;
    }
    EXPECT_NEAR(r.stats.phi.mean(), 0.5 * (phi(11) + phi(12)), 4 * r.stats.phi.sem());
}

TEST(Occlusion, CloseCellMatchesASortedWalk) {
    const Granocentric model(occlusion("ad12", SizeKind::mono, 0.0));
    const double r_c = 0.9;
    const double r_p[] = {1.2, 0.8, 1.0, 0.9, 1.1, 1.3, 0.7, 1.0, 1.0, 0.95, 1.05, 1.15, 1.4, 0.6};
    const double d_s[] = {0, 0, 0.3, 1.1, 0, 2.0, 0.5, 0.1, 0.8, 1.5, 0, 0.4, 0.9, 0.05};
    const int n = 14;
    double omega[n];
    for (int i = 0; i < n; ++i) omega[i] = solid_angle(r_c, r_p[i], d_s[i]);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d_s[a] < d_s[b]; });
    double uncovered = 1, visible[n], total = 0;
    for (int i : order) { visible[i] = omega[i] * uncovered; uncovered *= 1 - omega[i] / (4 * pi); total += visible[i]; }
    double v = 0;
    for (int i = 0; i < n; ++i) v += capped_cone_volume_eq7(r_c, r_p[i], d_s[i], std::acos(1 - 2 * visible[i] / total));
    Cell c;
    c.r_c = r_c; c.n_b = n;
    model.close_cell(c, r_p, d_s, omega);
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR(c.v_c, v, 1e-10 * v);
}

TEST(Occlusion, FastPathAgreesWithThePlainReferenceLoop) {
    for (const ModelParams& p : {occlusion("ad12", SizeKind::lognormal, 0.4), occlusion("non-adhesive", SizeKind::gaussian, 0.3)}) {
        const std::uint64_t n = 100000;
        const RunResult fast = run(p, n, 11);
        const McStatistics ref = reference_statistics(p, n, 12);
        EXPECT_LT(z_score(fast.stats.phi, ref.phi), 4.5) << p.describe();
        EXPECT_NEAR(fast.stats.phi.sd() / ref.phi.sd(), 1.0, 0.03) << p.describe();
        EXPECT_NEAR(fast.stats.flagged_fraction(), ref.flagged_fraction(), 5 * std::sqrt((ref.flagged_fraction() + 1e-5) / n));
    }
    // and it is another model than the paper's: <phi> moves by many standard errors
    ModelParams paper = occlusion("ad12", SizeKind::lognormal, 0.4);
    paper.redistribution = Redistribution::proportional;
    EXPECT_GT(z_score(run(paper, 100000, 11).stats.phi, run(occlusion("ad12", SizeKind::lognormal, 0.4), 100000, 11).stats.phi), 20);
}
