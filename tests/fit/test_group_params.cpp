// Group parameters: both p_c readings on hand-computed data, standard errors across runs and
// particles, independence of input order, and clear rejection of one-run spreads and empty runs.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/samplers.hpp"
#include "fit/group_params.hpp"
#include "fit/params_output.hpp"
#include "model/gap_law.hpp"
#include <filesystem>
#include <numeric>
#include <unistd.h>

using namespace sizetopo;
using namespace sizetopo::fit;

namespace {
RunSample make_run(std::uint64_t seed, double ad, double sigma, std::size_t n) {
    RunSample r;
    r.source = "run" + std::to_string(seed) + ".h5";
    r.identity = r.source;
    r.ad = ad;
    r.sigma = sigma;
    r.distribution = "lognormal";
    r.seed = seed;
    Rng rng(seed, 3);
    for (std::size_t i = 0; i < n; ++i) {
        r.omega_tot.push_back(2.2 * 3.14159 + 0.3 * (rng.uniform() - 0.5));
        const int nb = 12 + int(rng.uniform() * 6);
        r.n_neighbours.push_back(nb);
        r.z_local.push_back(2 + int(rng.uniform() * 4));
        r.gaps_over_r0.push_back(sample_rayleigh(rng, 1.28));
        r.gaps_over_r0.push_back(sample_rayleigh(rng, 1.28));
    }
    return r;
}
}  // namespace

TEST(GroupParams, ContactProbabilityReadings) {
    RunSample r = make_run(1, 12, 0.4, 1);
    r.omega_tot = {7.0, 7.0, 7.0};
    r.z_local = {4, 6, 2};      // sum 12
    r.n_neighbours = {14, 16, 12};  // sum 42
    GroupFitOptions options;      // z_min auto: 2 for Ad > 0.48
    const auto g = fit_groups({r}, options).at(0);
    EXPECT_EQ(g.z_min, 2);
    EXPECT_DOUBLE_EQ(g.p_c_pooled, 12.0 / 42.0);
    EXPECT_DOUBLE_EQ(g.p_c_bernoulli, (12.0 - 6.0) / (42.0 - 6.0));
    EXPECT_DOUBLE_EQ(g.p_c, g.p_c_bernoulli);
    r.ad = 0.48;  // weakly adhesive and non-adhesive: no forced contacts, both readings agree
    const auto h = fit_groups({r}, options).at(0);
    EXPECT_EQ(h.z_min, 0);
    EXPECT_DOUBLE_EQ(h.p_c_bernoulli, h.p_c_pooled);
    EXPECT_EQ(h.key(), "ad=0.48,sigma=0.4,distribution=lognormal");
    r.ad = 12;
    r.z_local = {1, 2, 2};  // <Z> = 5/3 < z_min = 2: the model cannot produce it
    EXPECT_THROW(fit_groups({r}, options), Error);
    options.z_min = 0;
    EXPECT_DOUBLE_EQ(fit_groups({r}, options).at(0).p_c, 5.0 / 42.0);
}

TEST(GroupParams, GroupsAndSpreads) {
    std::vector<RunSample> runs{make_run(1, 12, 0.4, 500), make_run(2, 12, 0.4, 500), make_run(3, 12, 0.4, 500),
                                make_run(4, 2.4, 0.4, 500)};
    GroupFitOptions options;
    const auto groups = fit_groups(runs, options);
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0].ad, 2.4);  // sorted by key
    EXPECT_EQ(groups[1].n_runs, 3);
    EXPECT_EQ(groups[1].n_particles, 1500u);
    EXPECT_EQ(groups[1].sem_kind, "runs");
    EXPECT_EQ(groups[0].sem_kind, "particles");
    EXPECT_TRUE(std::isnan(groups[0].omega_tot_sem_runs));
    // Uniform(-0.15, 0.15) spread: sd 0.3/sqrt(12); sem over 1500 particles.
    EXPECT_NEAR(groups[1].omega_tot_sem_particles, 0.3 / std::sqrt(12.0) / std::sqrt(1500.0), 2e-4);
    EXPECT_EQ(groups[1].ds_model, "rayleigh");
    EXPECT_LT(groups[1].ds_fits[0].ci_low, 1.28);
    EXPECT_GT(groups[1].ds_fits[0].ci_high, 1.28);
}

TEST(GroupParams, SameResultWhateverTheInputOrder) {
    std::vector<RunSample> runs{make_run(5, 12, 0.4, 300), make_run(6, 12, 0.4, 300), make_run(7, 0.48, 0.2, 300),
                                make_run(8, 12, 0.4, 300)};
    const auto a = fit_groups(runs, {});
    std::reverse(runs.begin(), runs.end());
    std::swap(runs[1], runs[2]);
    const auto b = fit_groups(runs, {});
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].key(), b[i].key());
        EXPECT_EQ(a[i].omega_tot_mean, b[i].omega_tot_mean);  // bitwise
        EXPECT_EQ(a[i].omega_tot_sem, b[i].omega_tot_sem);
        EXPECT_EQ(a[i].p_c, b[i].p_c);
        EXPECT_EQ(a[i].ds_scale, b[i].ds_scale);
        EXPECT_EQ(a[i].ds_fits[0].ks_distance, b[i].ds_fits[0].ks_distance);
    }
}

TEST(GroupParams, RejectsOneRunSpreadAndEmptyRuns) {
    GroupFitOptions options;
    options.spread = SpreadKind::runs;
    try {
        fit_groups({make_run(1, 12, 0.4, 50)}, options);
        FAIL() << "one-run spread accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("ad=12,sigma=0.4,distribution=lognormal"), std::string::npos);
    }
    RunSample empty = make_run(2, 12, 0.4, 0);
    EXPECT_THROW(fit_groups({empty}, {}), Error);
    EXPECT_THROW(parse_spread_kind("bootstrap"), Error);
}

TEST(GroupParams, RunOrderAndPerRunFitsIgnoreTheInputOrder) {
    std::vector<RunSample> runs{make_run(3, 12, 0.4, 200), make_run(1, 12, 0.4, 200), make_run(2, 0, 0.4, 200)};
    const auto order = run_order(runs);
    ASSERT_EQ(order.size(), 3u);
    EXPECT_EQ(runs[order[0]].source, "run1.h5");
    EXPECT_EQ(runs[order[1]].source, "run2.h5");
    EXPECT_EQ(runs[order[2]].source, "run3.h5");
    GroupFitOptions options;
    options.spread = SpreadKind::runs;  // ignored per run: one run has no spread across runs
    const auto each = fit_each_run(runs, order, options);
    std::reverse(runs.begin(), runs.end());
    const auto again = fit_each_run(runs, run_order(runs), options);
    ASSERT_EQ(each.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(each[k].sem_kind, "particles");
        EXPECT_EQ(each[k].n_runs, 1);
        EXPECT_EQ(each[k].omega_tot_mean, again[k].omega_tot_mean);
        EXPECT_EQ(each[k].ds_scale, again[k].ds_scale);
    }
    EXPECT_EQ(each[1].ad, 0.0);  // run2 is the non-adhesive one
    EXPECT_EQ(each[1].z_min, 0);
}

TEST(GroupParams, MeasuredIngredientsOfTheVariant) {
    // n_b(r) = 6 + 8 r exactly: K = b / (a + b) = 8 / 14 (the neighbours' size bias); the fewest
    // contacts 1, and p_c read at z_min = 1 from the sums.
    RunSample r = make_run(1, 12, 0.4, 1);
    r.r_over_r0 = {0.5, 1.0, 1.5, 2.0};
    r.n_neighbours = {10, 14, 18, 22};
    r.z_local = {1, 3, 4, 6};
    r.omega_tot = {7.0, 7.0, 7.0, 7.0};
    const auto g = fit_groups({r}, GroupFitOptions{}).at(0);
    EXPECT_NEAR(g.neighbour_bias, 8.0 / 14.0, 1e-12);
    EXPECT_EQ(g.z_min_measured, 1);
    EXPECT_DOUBLE_EQ(g.p_c_measured, (14.0 - 4.0) / (64.0 - 4.0));
    EXPECT_EQ(g.z_min, 2) << "the paper's rule still sets the model's own z_min and p_c";
    r.r_over_r0.clear();   // a local.h5 without radii: no size bias, the rest unchanged
    const auto h = fit_groups({r}, GroupFitOptions{}).at(0);
    EXPECT_TRUE(std::isnan(h.neighbour_bias));
    EXPECT_EQ(h.z_min_measured, 1);
    r.r_over_r0 = {1, 1, 1, 1};   // one size: no line, no bias
    EXPECT_EQ(fit_groups({r}, GroupFitOptions{}).at(0).neighbour_bias, 0.0);
    EXPECT_EQ(case_id("gaussian", 0.4, 12), "gaussian_sigma0.4_ad12");
    EXPECT_EQ(case_id("mono", 0, 0), "mono_sigma0_adnonadh");
}

TEST(GroupParams, GapHistogramIsWhatTheModelReads) {
    // The pooled gaps as a histogram of 0.02 r_p0 bins, read back by granocentric-mc's hist:FILE
    // law: every gap counted once, the law's mean the sample's within half a bin, its CDF the
    // sample's at a bin edge exactly.
    std::vector<RunSample> runs{make_run(1, 12, 0.4, 3000), make_run(2, 12, 0.4, 3000)};
    const auto g = fit_groups(runs, GroupFitOptions{}).at(0);
    ASSERT_EQ(g.gaps.size(), 12000u);
    const std::string path = (std::filesystem::temp_directory_path() / ("sizetopo_gaps_" + std::to_string(::getpid()) + ".csv")).string();
    gap_histogram_csv(g).commit(path);
    const auto law = model::make_histogram_gap(path);
    const double mean = std::accumulate(g.gaps.begin(), g.gaps.end(), 0.0) / double(g.gaps.size());
    EXPECT_NEAR(law->mean(), mean, 0.01);
    const double below = double(std::count_if(g.gaps.begin(), g.gaps.end(), [](double v) { return v < 1.0; })) / double(g.gaps.size());
    EXPECT_NEAR(law->cdf(1.0), below, 1e-9);
    std::filesystem::remove(path);
}

TEST(GroupParams, RunScatterIsPooledOverTheGroupsAtOneAdAndWeighsTheLaws) {
    // Two groups at each of four Ad, two runs each. At Ad = 12 their own run SDs of ⟨Ω_tot⟩ are
    // 0.2 and 1e-6 (seeds that happened to agree): pooled s_p = √((0.04 + 1e-12) / 2) at 2 dof,
    // SE s_p/√2 for both. A third group of one run at Ad = 12 gets s_p itself.
    std::vector<GroupParams> groups;
    const double ads[] = {0.015, 0.48, 2.4, 12}, omega[] = {10.0, 9.2, 8.0, 6.9};
    for (int a = 0; a < 4; ++a)
        for (int k = 0; k < 2; ++k) {
            GroupParams g;
            g.ad = ads[a], g.sigma = 0.1 * (k + 1), g.distribution = "gaussian", g.n_runs = 2;
            g.omega_tot_mean = omega[a] + 0.05 * k;
            g.p_c = 0.3 - 0.02 * a + 0.01 * k;
            const double sd = k == 0 ? 0.2 : 1e-6;
            g.omega_tot_sem = g.omega_tot_sem_runs = sd / std::sqrt(2.0);
            g.p_c_sem = g.p_c_sem_runs = 0.1 * sd / std::sqrt(2.0);
            groups.push_back(g);
        }
    GroupParams single = groups.back();
    single.sigma = 0.4, single.n_runs = 1, single.omega_tot_sem_runs = single.p_c_sem_runs = NAN;
    groups.push_back(single);
    pool_run_scatter(groups);
    const double sp = std::sqrt((0.04 + 1e-12) / 2);
    for (const auto& g : groups) {
        EXPECT_NEAR(g.omega_tot_sem_pooled, sp / std::sqrt(double(g.n_runs)), 1e-12) << g.key();
        EXPECT_NEAR(g.p_c_sem_pooled, 0.1 * sp / std::sqrt(double(g.n_runs)), 1e-12) << g.key();
        EXPECT_EQ(g.sem_pooled_dof, 2) << g.key();
    }
    // The laws weigh by the pooled SEs: the fit's χ² is its residuals over them (not over the
    // groups' own SEs, by which the lucky group would weigh 4·10¹⁰ times the other).
    groups.pop_back();
    const auto laws = fit_laws(groups, {});
    const auto all = std::find_if(laws.begin(), laws.end(), [](const LawRow& l) { return l.quantity == "omega_tot" && l.subset == "all"; });
    ASSERT_NE(all, laws.end());
    double chi2 = 0;
    for (std::size_t i = 0; i < groups.size(); ++i) chi2 += std::pow(all->fit.residuals[i] / groups[i].omega_tot_sem_pooled, 2);
    EXPECT_NEAR(all->fit.chi_square, chi2, 1e-9 * chi2);
    // An Ad without two runs in any group keeps no pooled SE (the laws fall back to the group's own).
    std::vector<GroupParams> lone(1, groups.front());
    lone[0].n_runs = 1, lone[0].omega_tot_sem_runs = NAN;
    pool_run_scatter(lone);
    EXPECT_TRUE(std::isnan(lone[0].omega_tot_sem_pooled));
}
