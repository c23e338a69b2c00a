// The granocentric Monte Carlo: the closed-form monodisperse all-contact limit, <Omega_tot> =
// Omega*, thread-count independence, fast path vs the plain reference loop, the paper's
// qualitative facts for the two presets, and rejection of bad parameters.
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include <cstdio>
#include "core/error.hpp"
#include "core/simd.hpp"
#include "model/geometry.hpp"
#include "model/monte_carlo.hpp"
#include "model/presets.hpp"
#include "model_runs.hpp"

using namespace sizetopo;
using namespace sizetopo::model;
using namespace sizetopo::model::testing;
constexpr double pi = std::numbers::pi;

namespace {
ModelParams preset(const char* name, SizeKind kind = SizeKind::mono, double sigma = 0) {
    ModelParams p;
    apply_preset(name, p);
    p.sizes.kind = kind;
    p.sizes.sigma = sigma;
    return p;
}
}  // namespace

TEST(Model, MonodisperseAllContactLimitIsClosedForm) {
    // docs/model.md, Validation: mono, p_c = 1, z_min = 0, Omega* = 3.2 pi. Every Omega_i is
    // 2 pi (1 - sqrt 3 / 2); 11 of them stay below Omega*, so n_b is 11 or 12 and
    // phi(n) = 4 c^2 / (n (1 - c^2)), c = 1 - 2/n.
    ModelParams p = preset("non-adhesive");
    p.p_c = 1.0;
    const RunResult r = run(p, 200000, 5, 1, true);
    auto phi = [](int n) { const double c = 1 - 2.0 / n; return 4 * c * c / (n * (1 - c * c)); };
    EXPECT_NEAR(phi(11), 0.736364, 1e-6);
    EXPECT_NEAR(phi(12), 0.757576, 1e-6);
    for (const Cell& c : r.cells) {
        ASSERT_TRUE(c.n_b == 11 || c.n_b == 12);
        ASSERT_EQ(c.z, c.n_b);
        ASSERT_NEAR(c.phi_local, phi(c.n_b), 1e-12);
        ASSERT_NEAR(c.omega_tot, c.n_b * 2 * pi * (1 - std::sqrt(3.0) / 2), 1e-12);
    }
    // Bernoulli(1/2): <phi> = (phi(11) + phi(12)) / 2 = 0.74697 within 4 standard errors
    EXPECT_NEAR(r.stats.phi.mean(), 0.5 * (phi(11) + phi(12)), 4 * r.stats.phi.sem());
    EXPECT_NEAR(0.5 * (phi(11) + phi(12)), 0.74697, 1e-5);
    EXPECT_NEAR(r.stats.nb.mean(), 11.5, 4 * r.stats.nb.sem());
    EXPECT_EQ(r.stats.flagged, 0u);
}

TEST(Model, MeanTotalSolidAngleIsOmegaStar) {
    // Bernoulli(1/2) inclusion makes <Omega_tot> = Omega* (docs/model.md, open choice 8; the
    // reference verified it to 0.001 pi). Allowed: 4 standard errors plus 0.003 pi for the
    // finite-Omega* renewal bias.
    for (const auto& [name, kind, sigma] : {std::tuple{"ad12", SizeKind::lognormal, 0.4},
                                             std::tuple{"non-adhesive", SizeKind::gaussian, 0.2},
                                             std::tuple{"ad12", SizeKind::mono, 0.0}}) {
        const ModelParams p = preset(name, kind, sigma);
        const RunResult r = run(p, 300000, 17, 2);
        EXPECT_NEAR(r.stats.omega_tot.mean() / pi, p.omega_star / pi, 0.003 + 4 * r.stats.omega_tot.sem() / pi)
            << name << " " << sigma;
    }
    // and it does not hold when the next neighbour is never / always included
    ModelParams never = preset("ad12", SizeKind::lognormal, 0.4);
    never.include_next = IncludeNext::never;
    EXPECT_LT(run(never, 100000, 3).stats.omega_tot.mean() / pi, 2.2 - 0.05);
}

TEST(Model, IdenticalForOneAndTwoThreads) {
    const ModelParams p = preset("ad12", SizeKind::lognormal, 0.4);
    const RunResult a = run(p, 50000, 42, 1, true), b = run(p, 50000, 42, 2, true);
    ASSERT_EQ(a.cells.size(), b.cells.size());
    for (std::size_t i = 0; i < a.cells.size(); ++i) {
        const Cell &x = a.cells[i], &y = b.cells[i];
        ASSERT_TRUE(x.r_c == y.r_c && x.n_b == y.n_b && x.z == y.z && x.omega_tot == y.omega_tot &&
                    x.phi_local == y.phi_local && x.valid == y.valid) << "cell " << i;
    }
    EXPECT_EQ(a.stats.phi.mean(), b.stats.phi.mean());
    EXPECT_EQ(a.stats.phi.m2(), b.stats.phi.m2());
    EXPECT_EQ(a.stats.phi_global(), b.stats.phi_global());
    EXPECT_EQ(a.stats.nb_pdf.counts, b.stats.nb_pdf.counts);
    for (std::size_t i = 0; i < a.stats.profile.size(); ++i)
        EXPECT_EQ(a.stats.profile[i].phi.mean(), b.stats.profile[i].phi.mean());
    // another seed gives other cells
    const RunResult c = run(p, 50000, 43, 2);
    EXPECT_NE(a.stats.phi.mean(), c.stats.phi.mean());
}

TEST(Model, IdenticalOnEverySimdLevel) {
    // The kernels' variants (baseline SSE2, AVX2, AVX-512; core/simd.hpp) compute the same bits:
    // every cell of every option path, including the generic gap law (hist) and the tails.
    std::vector<ModelParams> cases = {preset("ad12", SizeKind::lognormal, 0.4), preset("non-adhesive", SizeKind::gaussian, 0.3)};
    cases[1].gap_scaling = GapScaling::pair;
    cases[1].max_neighbours = 12;
    cases[1].include_next = IncludeNext::always;
    ModelParams hist = preset("ad12", SizeKind::gaussian, 0.2);
    hist.redistribution = Redistribution::equal;
    hist.gap = "hist:" + std::string(::testing::TempDir()) + "ds_pdf_levels.csv";
    {
        std::FILE* f = std::fopen(hist.gap.c_str() + 5, "w");
        std::fputs("ds_over_r0,pdf\n0.25,1\n0.75,3\n1.25,2\n1.75,0.5\n", f);
        std::fclose(f);
    }
    cases.push_back(hist);
    ModelParams occlusion = preset("ad12", SizeKind::lognormal, 0.4);
    occlusion.redistribution = Redistribution::occlusion;
    cases.push_back(occlusion);
    for (const ModelParams& p : cases) {
        std::vector<Cell> reference;
        for (int l = 0; l <= int(simd::detected()); ++l) {
            simd::set_level(simd::Level(l));
            const RunResult r = run(p, 20000, 77, 1, true);
            if (reference.empty()) { reference = r.cells; continue; }
            ASSERT_EQ(r.cells.size(), reference.size());
            for (std::size_t i = 0; i < reference.size(); ++i) {
                const Cell &x = reference[i], &y = r.cells[i];
                ASSERT_TRUE(x.r_c == y.r_c && x.n_b == y.n_b && x.z == y.z && x.omega_tot == y.omega_tot &&
                            (x.v_c == y.v_c || (std::isinf(x.v_c) && std::isinf(y.v_c))) && x.phi_local == y.phi_local &&
                            x.valid == y.valid && x.saturated == y.saturated)
                    << p.describe() << ", level " << simd::name(simd::Level(l)) << ", cell " << i;
            }
        }
        simd::set_level(simd::detected());
    }
}

TEST(Model, FastPathAgreesWithThePlainReferenceLoop) {
    // The reference draws with lib/core's samplers, in the paper's step order: the same model,
    // different random numbers, so the means must agree statistically.
    for (const ModelParams& p : {preset("ad12", SizeKind::lognormal, 0.4), preset("non-adhesive", SizeKind::gaussian, 0.3),
                                 preset("ad12", SizeKind::mono)}) {
        const std::uint64_t n = 100000;
        const RunResult fast = run(p, n, 11);
        const McStatistics ref = reference_statistics(p, n, 12);
        const McStatistics& f = fast.stats;
        EXPECT_LT(z_score(f.nb, ref.nb), 4.5) << p.describe();
        EXPECT_LT(z_score(f.z, ref.z), 4.5) << p.describe();
        EXPECT_LT(z_score(f.phi, ref.phi), 4.5) << p.describe();
        EXPECT_LT(z_score(f.omega_tot, ref.omega_tot), 4.5) << p.describe();
        EXPECT_LT(z_score(f.r_c, ref.r_c), 4.5) << p.describe();
        EXPECT_NEAR(f.flagged_fraction(), ref.flagged_fraction(), 5 * std::sqrt((f.flagged_fraction() + 1e-5) / n));
        // the spreads too: standard deviations within 3%
        EXPECT_NEAR(f.phi.sd() / ref.phi.sd(), 1.0, 0.03) << p.describe();
        EXPECT_NEAR(f.nb.sd() / ref.nb.sd(), 1.0, 0.03) << p.describe();
    }
}

TEST(Model, CloseCellMatchesTheReferenceOnIdenticalNeighbours) {
    // Steps (vi)-(vii) of the fast path against Eq. 5 + printed Eq. 7 on the same neighbours.
    const ModelParams p = preset("ad12");
    const Granocentric model(p);
    const double r_p[] = {1.2, 0.8, 1.0, 0.9, 1.1, 1.3, 0.7, 1.0, 1.0, 0.95, 1.05, 1.15};
    const double d_s[] = {0, 0, 0.3, 1.1, 0, 2.0, 0.5, 0.1, 0.8, 1.5, 0, 0.4};
    double omega[12], omega_tot = 0;
    for (int i = 0; i < 12; ++i) { omega[i] = solid_angle(1.1, r_p[i], d_s[i]); omega_tot += omega[i]; }
    Cell c;
    c.r_c = 1.1; c.n_b = 12;
    model.close_cell(c, r_p, d_s, omega);
    double v = 0;
    for (int i = 0; i < 12; ++i) {
        const double theta = std::acos(1 - omega[i] * 4 * pi / omega_tot / (2 * pi));
        v += capped_cone_volume_eq7(1.1, r_p[i], d_s[i], theta);
    }
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR(c.v_c, v, 1e-10 * v);
    EXPECT_NEAR(c.phi_local, 4.0 / 3 * pi * std::pow(1.1, 3) / v, 1e-12);
    EXPECT_NEAR(c.omega_tot, omega_tot, 1e-12);
    // one neighbour: the cone of 4 pi never closes -> flagged, not garbage
    Cell one;
    one.r_c = 0.3; one.n_b = 1;
    model.close_cell(one, r_p, d_s, omega);
    EXPECT_FALSE(one.valid);
    EXPECT_TRUE(std::isinf(one.v_c));
    EXPECT_EQ(one.phi_local, 0.0);
}

TEST(Model, PaperQualitativeFacts) {
    // phi lower for ad12 than for non-adhesive; <phi_local>(r) and <n_b>(r) increasing; n_b(r)
    // close to linear (paper, Figs. 2-3 and Conclusions).
    const RunResult ad = run(preset("ad12", SizeKind::lognormal, 0.3), 400000, 21, 2);
    const RunResult na = run(preset("non-adhesive", SizeKind::lognormal, 0.3), 400000, 22, 2);
    EXPECT_LT(ad.stats.phi.mean() + 0.1, na.stats.phi.mean());
    EXPECT_LT(ad.stats.phi_global(), na.stats.phi_global());
    for (const RunResult* r : {&ad, &na}) {
        const auto& prof = r->stats.profile;
        std::vector<double> x, y;
        for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
            const ProfileBin &a = prof[i], &b = prof[i + 1];
            if (a.nb.n < 2000 || b.nb.n < 2000) continue;
            EXPECT_GT(b.nb.mean(), a.nb.mean()) << "bin " << i;
            EXPECT_GT(b.phi.mean(), a.phi.mean() - 3 * std::hypot(a.phi.sem(), b.phi.sem())) << "bin " << i;
        }
        for (std::size_t i = 0; i < prof.size(); ++i)
            if (prof[i].nb.n >= 2000) { x.push_back(r->stats.binning.centre(int(i))); y.push_back(prof[i].nb.mean()); }
        ASSERT_GE(x.size(), 8u);
        // "quasilinear" (paper): a straight line explains >= 99% of the variance of the bin
        // means (the model's n_b(r) is slightly convex, as the area around the sphere grows).
        double mx = 0, my = 0;
        for (std::size_t i = 0; i < x.size(); ++i) { mx += x[i]; my += y[i]; }
        mx /= x.size(); my /= y.size();
        double sxx = 0, sxy = 0;
        for (std::size_t i = 0; i < x.size(); ++i) { sxx += (x[i] - mx) * (x[i] - mx); sxy += (x[i] - mx) * (y[i] - my); }
        const double slope = sxy / sxx;
        EXPECT_GT(slope, 0);
        double ss_res = 0, ss_tot = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            ss_res += std::pow(y[i] - (my + slope * (x[i] - mx)), 2);
            ss_tot += std::pow(y[i] - my, 2);
        }
        EXPECT_GT(1 - ss_res / ss_tot, 0.99);
        // and phi rises over the populated range by far more than its noise
        EXPECT_GT(prof[r->stats.binning.index(x.back())].phi.mean() - prof[r->stats.binning.index(x.front())].phi.mean(), 0.1);
    }
}

TEST(Model, BadParametersAreRejected) {
    auto code = [](auto f) { try { f(); } catch (const Error& e) { return int(e.code()); } return 0; };
    auto with = [](auto change) { ModelParams p; change(p); return [p] { Granocentric g(p); }; };
    EXPECT_EQ(code(with([](ModelParams& p) { p.p_c = 1.1; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.p_c = -0.1; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.p_c = NAN; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.omega_star = 0; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.omega_star = 4.01 * pi; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.sizes.kind = SizeKind::gaussian; p.sizes.sigma = -0.1; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.gap = "rayleigh:-1.28"; })), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.z_min = -1; })), 2);
    EXPECT_EQ(code([] { ModelParams p; apply_preset("ad13", p); }), 2);
    EXPECT_EQ(code(with([](ModelParams& p) { p.omega_star = 4 * pi; })), 0);
    EXPECT_EQ(code(with([](ModelParams& p) { p.p_c = 0; })), 0);
}

TEST(Model, AgreesWithTheIndependentReferenceImplementation) {
    // Means from an independent implementation of the model (open choices 4 and 11 of docs/model.md)
    // with 3e5 cells. Allowed: half a unit of the printed last digit plus 4 combined standard
    // errors (theirs taken equal to ours).
    struct Expect { const char* preset; int z_min; double nb, nb_digit, z, z_digit, phi, phi_digit; };
    for (const Expect e : {Expect{"non-adhesive", 0, 15.06, 0.01, 6.12, 0.01, 0.572, 0.001},
                           Expect{"non-adhesive", 2, 14.54, 0.01, 7.09, 0.01, 0.596, 0.001},
                           Expect{"ad12", 2, NAN, 0, 5.37, 0.01, NAN, 0},
                           Expect{"ad12", 0, 15.34, 0.01, 4.47, 0.01, 0.304, 0.001}}) {
        ModelParams p = preset(e.preset);
        p.z_min = e.z_min;
        const McStatistics s = run(p, 300000, 31, 2).stats;
        auto tol = [](double digit, const Moments& m) { return digit / 2 + 4 * std::sqrt(2.0) * m.sem(); };
        if (!std::isnan(e.nb)) { EXPECT_NEAR(s.nb.mean(), e.nb, tol(e.nb_digit, s.nb)) << e.preset << " z_min " << e.z_min; }
        EXPECT_NEAR(s.z.mean(), e.z, tol(e.z_digit, s.z)) << e.preset << " z_min " << e.z_min;
        if (!std::isnan(e.phi)) { EXPECT_NEAR(s.phi.mean(), e.phi, tol(e.phi_digit, s.phi)) << e.preset << " z_min " << e.z_min; }
    }
    // Ad12 with Gaussian sigma = 0.4: 0.38% of the cells are flagged (§5 item 11)
    const McStatistics g = run(preset("ad12", SizeKind::gaussian, 0.4), 300000, 32, 2).stats;
    EXPECT_NEAR(g.flagged_fraction(), 0.0038, 0.0005 + 4 * std::sqrt(0.0038 / 3e5));
}

TEST(Model, LargestCellShareOfTheVolume) {
    // Cells of volume 1, 1, 2 and a flagged one (infinite, out of the volume statistics): the
    // largest holds 2/4 of sum V_c, whatever the order of adding and merging.
    auto cell = [](double v, bool valid) {
        Cell c;
        c.r_c = 1;
        c.n_b = 10;
        c.v_c = valid ? v : INFINITY;
        c.phi_local = valid ? 4.18879 / v : 0;
        c.valid = valid;
        return c;
    };
    const ProfileBinning binning = default_binning(SizeDistribution{});
    McStatistics a(binning, FlaggedPolicy::exclude_volume), b(binning, FlaggedPolicy::exclude_volume);
    a.add(cell(1, true));
    a.add(cell(2, true));
    b.add(cell(1, true));
    b.add(cell(5, false));
    EXPECT_DOUBLE_EQ(a.max_cell_share(), 2.0 / 3.0);
    b.merge(a);
    EXPECT_DOUBLE_EQ(b.max_cell_share(), 0.5);
    b.clear();
    EXPECT_EQ(b.max_cell_share(), 0.0);
}
