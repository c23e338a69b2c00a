// Model parameters of the modified granocentric model from many runs' local statistics:
// <Omega_tot>, the contact probability p_c (both readings) and the gap law, per run group.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>
#include "fit/distribution_fit.hpp"

namespace sizetopo::fit {

/// What fitparams needs from one run's local.h5: the bulk particles' values and the gaps of
/// their non-contacting neighbours.
struct RunSample {
    std::string source;        ///< file name, for messages
    std::string identity;      ///< stable run identity (packing SHA-256 or file name), for ordering
    double ad = 0;             ///< adhesion number; 0 = non-adhesive
    double sigma = 0;
    std::string distribution;
    std::uint64_t seed = 0;
    std::vector<double> omega_tot;     ///< per included particle, sr
    std::vector<int> z_local;          ///< per included particle
    std::vector<int> n_neighbours;     ///< per included particle
    std::vector<double> r_over_r0;     ///< per included particle (empty when the file has none: no neighbour_bias)
    std::vector<double> gaps_over_r0;  ///< d_s / r_p0 of non-contacting neighbour pairs with d_s > 0 (contact peak removed)
};

/// How the standard error of a group mean is taken.
enum class SpreadKind { automatic, particles, runs };
SpreadKind parse_spread_kind(const std::string& s);

/// Options of the group fit.
struct GroupFitOptions {
    int z_min = -1;            ///< forced contacts of the model; -1: 2 if Ad > 0.48 (ALP, paper step ii), else 0
                               ///< (docs/model.md, open choice 4; the rule granocentric-mc applies)
    SpreadKind spread = SpreadKind::automatic;  ///< automatic: across runs when >= 2 runs, else across particles
    double confidence = 0.95;  ///< of the gap-law intervals
    std::string ds_law;        ///< empty: choose by smallest KS distance; else force this law
};

/// One group's parameters; every field is written to params.csv (docs/fitparams.md).
struct GroupParams {
    double ad = 0, sigma = 0;
    std::string distribution;
    int n_runs = 0;
    std::size_t n_particles = 0;
    double omega_tot_mean = 0;      ///< pooled over the group's particles
    double omega_tot_sem = 0;       ///< the one chosen by `spread`
    double omega_tot_sem_particles = 0;
    double omega_tot_sem_runs = 0;  ///< NaN with one run
    std::string sem_kind;           ///< "runs" or "particles"
    double z_mean = 0, nb_mean = 0;
    int z_min = 0;
    double p_c_pooled = 0;          ///< sum Z / sum n_b
    double p_c_bernoulli = 0;       ///< (<Z> - z_min) / (<n_b> - z_min)
    double p_c = 0;                 ///< = p_c_bernoulli: the probability the model's step (ii) draws with
    double p_c_sem = 0;
    double p_c_sem_runs = NAN;      ///< sd of the runs' Bernoulli readings / √n_runs (NaN with one run)
    // The runs' scatter pooled over the groups at this Ad (fit::pool_scatter; a group's own two or
    // three runs give a poor SD), SE = s_p / √n_runs, also for a group of one run; NaN where no group
    // at this Ad has two runs. The laws in Ad weigh by these where they exist.
    double omega_tot_sem_pooled = NAN, p_c_sem_pooled = NAN;
    double sem_pooled_dof = NAN;    ///< their degrees of freedom, Σ(n_runs − 1) over the groups at this Ad
    std::vector<DistributionFitResult> ds_fits;  ///< registry order
    std::string ds_model;
    double ds_scale = 0;            ///< the chosen law's parameter, units of r_p0
    // The measured ingredients of the model's variant (docs/model.md, "The measured-ingredient variant"):
    double neighbour_bias = NAN;    ///< K of the neighbours' size law (1 + K(r - 1)) P(r): n_b(r) = a + b r fitted, K = b / (a + b); 0 for one size
    int z_min_measured = 0;         ///< the fewest contacts any bulk particle of the group has
    double p_c_measured = NAN;      ///< the Bernoulli reading at z_min_measured
    std::vector<double> gaps;       ///< the pooled gap sample (d_s / r_p0 > 0), for gap_histogram_csv
    std::string key() const;        ///< "ad=12,sigma=0.4,distribution=lognormal", for granocentric-mc --row
};

/// Groups runs by (Ad, sigma, distribution), sorted by key; runs inside a group are ordered by
/// (seed, identity), so the result does not depend on the order of the inputs. Throws a data error
/// for a group without particles or gaps, and for spread=runs on a group with one run.
std::vector<GroupParams> fit_groups(std::vector<RunSample> runs, const GroupFitOptions& options);
/// Sets the pooled SEs of every group (GroupParams::omega_tot_sem_pooled, p_c_sem_pooled) from the
/// groups at its Ad; fit_groups calls it on its result.
void pool_run_scatter(std::vector<GroupParams>& groups);

/// The order in which runs enter outputs (provenance, the --runs table): by (identity, source),
/// so nothing written depends on the order of the inputs on the command line.
std::vector<std::size_t> run_order(const std::vector<RunSample>& runs);

/// Each run fitted on its own, in `order` (fitparams --runs): fit_groups of that run alone, with
/// the standard errors across its particles whatever options.spread says.
std::vector<GroupParams> fit_each_run(const std::vector<RunSample>& runs, const std::vector<std::size_t>& order,
                                      GroupFitOptions options);

/// "gaussian_sigma0.4_ad12", "mono_sigma0_adnonadh": a case's name in file names, as the study
/// pipeline names its directories and model runs (pipelines/study.mk).
std::string case_id(const std::string& distribution, double sigma, double ad);

/// Formats a number the way the keys and CSVs do (shortest round-trip form, e.g. 12, 0.4, 1e-05).
std::string format_number(double v);

}  // namespace sizetopo::fit
