// Per-group model parameters: pooled means, standard errors across particles or runs, both p_c
// readings, and the gap-law fits.
#include "fit/group_params.hpp"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include "core/error.hpp"
#include "core/linear_fit.hpp"
#include "fit/pooled_scatter.hpp"

namespace sizetopo::fit {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Sample standard deviation / sqrt(n) of `v` (n >= 2), NaN otherwise.
double standard_error(const std::vector<double>& v) {
    if (v.size() < 2) return nan;
    double mean = 0;
    for (double x : v) mean += x;
    mean /= v.size();
    double ss = 0;
    for (double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / (v.size() - 1) / v.size());
}

// p_c readings from sums: pooled = sum Z / sum n_b; Bernoulli = (sum Z - z_min N)/(sum n_b - z_min N),
// i.e. E[Z | n_b] = z_min + p_c (n_b - z_min) of the model's step (ii) solved with the means.
double bernoulli_reading(double sum_z, double sum_nb, double n, int z_min) {
    const double trials = sum_nb - z_min * n;
    return trials > 0 ? (sum_z - z_min * n) / trials : nan;
}
}  // namespace

std::string format_number(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

SpreadKind parse_spread_kind(const std::string& s) {
    if (s == "auto") return SpreadKind::automatic;
    if (s == "particles") return SpreadKind::particles;
    if (s == "runs" || s == "seeds") return SpreadKind::runs;
    usage_error("--sem must be auto, particles or runs, not '" + s + "'");
}

std::string case_id(const std::string& distribution, double sigma, double ad) {
    return distribution + "_sigma" + format_number(sigma) + "_ad" + (ad > 0 ? format_number(ad) : std::string("nonadh"));
}

std::string GroupParams::key() const {
    return "ad=" + format_number(ad) + ",sigma=" + format_number(sigma) + ",distribution=" + distribution;
}

std::vector<GroupParams> fit_groups(std::vector<RunSample> runs, const GroupFitOptions& options) {
    using Key = std::tuple<double, double, std::string>;
    std::map<Key, std::vector<RunSample*>> groups;
    for (auto& run : runs) groups[Key(run.ad, run.sigma, run.distribution)].push_back(&run);

    std::vector<GroupParams> out;
    for (auto& [key, members] : groups) {
        std::sort(members.begin(), members.end(), [](const RunSample* a, const RunSample* b) {
            return std::tie(a->seed, a->identity, a->source) < std::tie(b->seed, b->identity, b->source);
        });
        GroupParams g;
        std::tie(g.ad, g.sigma, g.distribution) = key;
        g.n_runs = int(members.size());
        g.z_min = options.z_min >= 0 ? options.z_min : (g.ad > 0.48 ? 2 : 0);
        const std::string where = "group " + g.key();

        std::vector<double> omega_all, run_omega_means, run_p_c, gaps;
        double sum_z = 0, sum_nb = 0;
        LinearFit nb_of_r;   // n_b(r) = a + b r over the bulk particles
        int z_fewest = std::numeric_limits<int>::max();
        for (const RunSample* run : members) {
            if (run->omega_tot.empty()) data_error(run->source, "no bulk particles (included = 0 everywhere)");
            double run_omega = 0, run_z = 0, run_nb = 0;
            for (std::size_t i = 0; i < run->omega_tot.size(); ++i) {
                omega_all.push_back(run->omega_tot[i]);
                run_omega += run->omega_tot[i];
                run_z += run->z_local[i];
                run_nb += run->n_neighbours[i];
                z_fewest = std::min(z_fewest, run->z_local[i]);
                if (i < run->r_over_r0.size()) nb_of_r.add(run->r_over_r0[i], run->n_neighbours[i]);
            }
            const double n = double(run->omega_tot.size());
            run_omega_means.push_back(run_omega / n);
            run_p_c.push_back(bernoulli_reading(run_z, run_nb, n, g.z_min));
            sum_z += run_z;
            sum_nb += run_nb;
            gaps.insert(gaps.end(), run->gaps_over_r0.begin(), run->gaps_over_r0.end());
        }
        g.n_particles = omega_all.size();
        const double n = double(g.n_particles);
        double sum_omega = 0;
        for (double w : omega_all) sum_omega += w;
        g.omega_tot_mean = sum_omega / n;
        g.omega_tot_sem_particles = standard_error(omega_all);
        g.omega_tot_sem_runs = standard_error(run_omega_means);
        g.z_mean = sum_z / n;
        g.nb_mean = sum_nb / n;
        g.p_c_pooled = sum_z / sum_nb;
        g.p_c_bernoulli = bernoulli_reading(sum_z, sum_nb, n, g.z_min);
        if (!std::isfinite(g.p_c_bernoulli))
            data_error(where, "mean neighbour number " + format_number(g.nb_mean) + " does not exceed z_min = " +
                                  std::to_string(g.z_min) + ": p_c undefined");
        if (g.p_c_bernoulli < 0)
            data_error(where, "mean coordination number " + format_number(g.z_mean) + " is below z_min = " + std::to_string(g.z_min) +
                                  ": the model's forced contacts alone exceed it (use --z-min 0)");
        g.p_c = g.p_c_bernoulli;
        // A neighbour is a particle counted once per cell it neighbours, so its radius follows
        // n_b(r) P(r) / <n_b>: with n_b(r) = a + b r that is (1 + K(r - 1)) P(r), K = b / (a + b)
        // (the size bias of granocentric-mc --neighbour-bias; docs/model.md). One size: no
        // line to fit and nothing to bias, K = 0 (LinearFit's slope of a single x).
        if (nb_of_r.n == double(g.n_particles)) {
            const double b = nb_of_r.slope(), a = nb_of_r.intercept();
            g.neighbour_bias = a + b > 0 ? b / (a + b) : NAN;
        }
        g.z_min_measured = z_fewest;
        g.p_c_measured = bernoulli_reading(sum_z, sum_nb, n, g.z_min_measured);

        bool by_runs = options.spread == SpreadKind::runs || (options.spread == SpreadKind::automatic && g.n_runs >= 2);
        if (options.spread == SpreadKind::runs && g.n_runs < 2)
            data_error(where, "has 1 run (" + members.front()->source + "); a spread across runs (--sem runs) needs at least 2");
        g.sem_kind = by_runs ? "runs" : "particles";
        g.omega_tot_sem = by_runs ? g.omega_tot_sem_runs : g.omega_tot_sem_particles;
        // Across particles p_c's error is binomial over the n_b - z_min Bernoulli trials (ignores correlations).
        g.p_c_sem_runs = standard_error(run_p_c);
        g.p_c_sem = by_runs ? g.p_c_sem_runs : std::sqrt(g.p_c * (1 - g.p_c) / std::max(1.0, sum_nb - g.z_min * n));

        std::size_t best = 0;
        g.ds_fits = fit_all_laws(gaps, options.confidence, where + " gaps", best);
        if (!options.ds_law.empty()) {
            const std::string& forced = distribution_law(options.ds_law).name();
            for (std::size_t i = 0; i < g.ds_fits.size(); ++i)
                if (g.ds_fits[i].law == forced) best = i;
        }
        g.ds_model = g.ds_fits[best].law;
        g.ds_scale = g.ds_fits[best].parameter;
        g.gaps = std::move(gaps);
        out.push_back(std::move(g));
    }
    pool_run_scatter(out);
    return out;
}

void pool_run_scatter(std::vector<GroupParams>& groups) {
    std::map<double, std::vector<GroupParams*>> at_ad;
    for (auto& g : groups) at_ad[g.ad].push_back(&g);
    for (auto& [ad, members] : at_ad) {
        std::vector<GroupSpread> omega, p_c;
        for (const GroupParams* g : members) {
            const double root_n = std::sqrt(double(g->n_runs));
            omega.push_back({g->n_runs, g->omega_tot_sem_runs * root_n});
            p_c.push_back({g->n_runs, g->p_c_sem_runs * root_n});
        }
        const PooledScatter po = pool_scatter(omega), pp = pool_scatter(p_c);
        for (GroupParams* g : members) g->omega_tot_sem_pooled = g->p_c_sem_pooled = g->sem_pooled_dof = NAN;
        if (po.dof == 0) continue;
        for (GroupParams* g : members) {
            const double root_n = std::sqrt(double(g->n_runs));
            g->omega_tot_sem_pooled = po.sd / root_n;
            g->p_c_sem_pooled = pp.sd / root_n;
            g->sem_pooled_dof = po.dof;
        }
    }
}

std::vector<std::size_t> run_order(const std::vector<RunSample>& runs) {
    std::vector<std::size_t> order(runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) {
        return std::tie(runs[a].identity, runs[a].source) < std::tie(runs[b].identity, runs[b].source);
    });
    return order;
}

std::vector<GroupParams> fit_each_run(const std::vector<RunSample>& runs, const std::vector<std::size_t>& order,
                                      GroupFitOptions options) {
    options.spread = SpreadKind::particles;
    std::vector<GroupParams> out;
    for (const auto i : order) out.push_back(fit_groups({runs.at(i)}, options).front());
    return out;
}

}  // namespace sizetopo::fit
