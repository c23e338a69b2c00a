// Streaming statistics: merging in block order equals one pass; moments, the n_b(r) fit,
// histograms, default binning and the flagged-cell policy.
#include <gtest/gtest.h>
#include <cmath>
#include "core/rng.hpp"
#include "model/cell_statistics.hpp"

using namespace sizetopo;
using namespace sizetopo::model;

TEST(Statistics, MomentsAndFitMergeLikeOnePass) {
    Rng rng(5, 5);
    Moments all, a, b;
    LinearFit fit_all, fa, fb;
    double s = 0, s2 = 0;
    const int n = 10000;
    for (int i = 0; i < n; ++i) {
        const double x = 1e3 + rng.uniform(), y = 2.5 * x - 7 + (rng.uniform() - 0.5) * 1e-3;
        all.add(x); (i < 3000 ? a : b).add(x);
        fit_all.add(x, y); (i < 3000 ? fa : fb).add(x, y);
        s += x; s2 += x * x;
    }
    a.merge(b);
    fa.merge(fb);
    EXPECT_NEAR(a.mean(), all.mean(), 1e-12 * all.mean());
    EXPECT_NEAR(a.variance(), all.variance(), 1e-9 * all.variance());
    EXPECT_NEAR(all.variance(), 1.0 / 12, 0.005);  // uniform's variance
    EXPECT_NEAR(a.sem(), std::sqrt(a.variance() / n), 1e-15);
    EXPECT_NEAR(fa.slope(), 2.5, 1e-4);
    EXPECT_NEAR(fa.intercept(), -7, 0.1);
    EXPECT_NEAR(fa.slope(), fit_all.slope(), 1e-9);
}

TEST(Statistics, HistogramsCountEverything) {
    BinnedHistogram h(0, 1, 10);
    for (double x : {-0.1, 0.0, 0.05, 0.5, 0.99, 1.0, double(NAN)}) h.add(x);
    EXPECT_EQ(h.counts[0], 2u);
    EXPECT_EQ(h.counts[5], 1u);
    EXPECT_EQ(h.counts[9], 1u);
    EXPECT_EQ(h.underflow, 2u);
    EXPECT_EQ(h.overflow, 1u);
    EXPECT_EQ(h.total(), 7u);
    BinnedHistogram lg(-1, 1, 2, true);
    lg.add(0.5); lg.add(5); lg.add(INFINITY);
    EXPECT_EQ(lg.counts[0], 1u);
    EXPECT_EQ(lg.counts[1], 1u);
    EXPECT_EQ(lg.overflow, 1u);
    EXPECT_NEAR(lg.edge(1), 1.0, 1e-15);
    CountHistogram c;
    c.add(3); c.add(0); c.add(3);
    EXPECT_EQ(c.counts.size(), 4u);
    EXPECT_EQ(c.counts[3], 2u);
}

TEST(Statistics, DefaultBinningCoversTheDistribution) {
    SizeDistribution ln;
    ln.kind = SizeKind::lognormal; ln.sigma = 0.4;
    const ProfileBinning b = default_binning(ln);
    EXPECT_NEAR(b.hi - b.lo, 0.1 * b.bins, 1e-12);
    EXPECT_LE(ln.cdf(b.lo), 1e-3);
    EXPECT_GE(ln.cdf(b.hi), 1 - 1e-3);
    EXPECT_EQ(b.index(b.lo), 0);
    EXPECT_EQ(b.index(b.hi), -1);
    EXPECT_EQ(default_binning(ln, 7).bins, 7);
    const ProfileBinning mono = default_binning(SizeDistribution{});
    EXPECT_EQ(mono.bins, 1);
    EXPECT_EQ(mono.index(1.0), 0);
}

TEST(Statistics, FlaggedCellsFollowThePolicy) {
    ProfileBinning bins;
    Cell good; good.r_c = 1; good.n_b = 12; good.z = 5; good.omega_tot = 7; good.v_c = 8; good.phi_local = 4.18879 / 8;
    Cell bad; bad.r_c = 1; bad.n_b = 1; bad.z = 1; bad.omega_tot = 3; bad.valid = false; bad.v_c = INFINITY;
    for (FlaggedPolicy policy : {FlaggedPolicy::exclude_volume, FlaggedPolicy::exclude_all}) {
        McStatistics s(bins, policy);
        s.add(good); s.add(bad);
        EXPECT_EQ(s.cells, 2u);
        EXPECT_EQ(s.flagged, 1u);
        EXPECT_DOUBLE_EQ(s.flagged_fraction(), 0.5);
        EXPECT_EQ(s.phi.n, 1);
        EXPECT_NEAR(s.phi_global(), 4.0 / 3 * M_PI / 8, 1e-12);
        EXPECT_EQ(s.profile[0].count, 2u);
        EXPECT_EQ(s.nb.n, policy == FlaggedPolicy::exclude_volume ? 2 : 1);
        EXPECT_DOUBLE_EQ(s.nb.mean(), policy == FlaggedPolicy::exclude_volume ? 6.5 : 12);
    }
}
