// The neighbour-number-weighted size law of the potential neighbours (--neighbour-bias K,
// lib/model/neighbour_sizes.cpp): the neighbours' radii against the weighted law's exact moments,
// the centres still from P(r), no effect for one size, the expected effect on n_b, bad K rejected.
#include <gtest/gtest.h>
#include <cmath>
#include <numbers>
#include <vector>
#include "core/error.hpp"
#include "model/monte_carlo.hpp"
#include "model/presets.hpp"
#include "../support/sample_checks.hpp"

using namespace sizetopo;
using namespace sizetopo::testing;
using namespace sizetopo::model;

namespace {
ModelParams lognormal(double sigma, double bias) {
    ModelParams p;
    apply_preset("ad12", p);
    p.sizes.kind = SizeKind::lognormal;
    p.sizes.sigma = sigma;
    p.neighbour_bias = bias;
    return p;
}
RunResult run(const ModelParams& p, std::uint64_t cells, bool keep) {
    Granocentric model(p);
    RunSettings s;
    s.cells = cells; s.seed = 7; s.threads = 1; s.keep_cells = keep;
    s.binning = default_binning(p.sizes);
    return run_monte_carlo(model, s);
}
}  // namespace

TEST(NeighbourBias, NeighbourRadiiFollowTheWeightedLawAndCentresDoNot) {
    // Moment-matched lognormal: E r = 1, E r^2 = 1 + s2, E r^3 = (1 + s2)^3 (s2 = sigma^2).
    // Weighted by w = 1 + K (r - 1) (> 0 everywhere for K < 1): E_w r = 1 + K s2,
    // E_w r^2 = (1 + s2) + K ((1 + s2)^3 - (1 + s2)).
    const double sigma = 0.4, K = 0.7, s2 = sigma * sigma;
    const double mean_w = 1 + K * s2, m2_w = (1 + s2) + K * (std::pow(1 + s2, 3) - (1 + s2));
    const ModelParams p = lognormal(sigma, K);
    const Granocentric model(p);
    ASSERT_TRUE(model.biased_neighbours());
    CellStream stream(model.neighbour_sizes(), 5, 3, model.centre_sizes());
    std::vector<double> r, r2;
    while (r.size() < 400000) {
        stream.next = stream.filled;
        model.refill(stream);
        for (std::size_t i = 0; i < stream.filled; ++i) { r.push_back(stream.radius[i]); r2.push_back(stream.radius[i] * stream.radius[i]); }
    }
    const double n = double(r.size());
    EXPECT_NEAR(mean_of(r), mean_w, 4 * std::sqrt(var_of(r) / n));
    EXPECT_NEAR(mean_of(r2), m2_w, 4 * std::sqrt(var_of(r2) / n));
    EXPECT_GT(mean_of(r) - 1, 0.1);  // the bias is large against the SE: the test can fail
    // the centres: the size law itself (mean 1, E r^2 = 1 + s2)
    const RunResult res = run(p, 200000, true);
    std::vector<double> rc, rc2;
    for (const Cell& c : res.cells) { rc.push_back(c.r_c); rc2.push_back(c.r_c * c.r_c); }
    EXPECT_NEAR(mean_of(rc), 1.0, 4 * std::sqrt(var_of(rc) / double(rc.size())));
    EXPECT_NEAR(mean_of(rc2), 1 + s2, 4 * std::sqrt(var_of(rc2) / double(rc2.size())));
}

TEST(NeighbourBias, LargerNeighboursGiveFewerOfThem) {
    // Bigger neighbours subtend more solid angle (Eq. 4), so fewer fill Omega*: <n_b> falls,
    // <Omega_tot> stays Omega* (step (v)'s Bernoulli(1/2)).
    const RunResult a = run(lognormal(0.4, 0), 100000, false), b = run(lognormal(0.4, 0.7), 100000, false);
    EXPECT_LT(b.stats.nb.mean(), a.stats.nb.mean() - 20 * std::hypot(a.stats.nb.sem(), b.stats.nb.sem()));
    EXPECT_NEAR(b.stats.omega_tot.mean(), lognormal(0.4, 0.7).omega_star, 0.003 * std::numbers::pi + 4 * b.stats.omega_tot.sem());
}

TEST(NeighbourBias, NoEffectForOneSizeAndZeroIsThePaper) {
    ModelParams mono;
    apply_preset("ad12", mono);
    ModelParams biased = mono;
    biased.neighbour_bias = 0.7;
    EXPECT_FALSE(Granocentric(biased).biased_neighbours());
    const RunResult a = run(mono, 20000, true), b = run(biased, 20000, true);
    ASSERT_EQ(a.cells.size(), b.cells.size());
    for (std::size_t i = 0; i < a.cells.size(); ++i)
        ASSERT_TRUE(a.cells[i].n_b == b.cells[i].n_b && a.cells[i].phi_local == b.cells[i].phi_local) << i;
    EXPECT_FALSE(Granocentric(lognormal(0.4, 0)).biased_neighbours());
}

TEST(NeighbourBias, NegativeOrNonFiniteIsAUsageError) {
    for (double k : {-0.1, double(NAN), double(INFINITY)}) {
        try {
            Granocentric model(lognormal(0.3, k));
            ADD_FAILURE() << "accepted " << k;
        } catch (const Error& e) {
            EXPECT_EQ(e.code(), ExitCode::usage) << k;
            EXPECT_NE(std::string(e.what()).find("--neighbour-bias"), std::string::npos);
        }
    }
}
