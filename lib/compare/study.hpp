// `compare`: agreement between the DEM cases and the model runs (KS and W1 distances of the
// phi_local, n_b and Z_local distributions, profile errors weighted by the DEM standard errors,
// global phi and mean Z), the paper's figures, and a Markdown report.
//
// The work is split along its seams: inputs (study.cpp), case matching and agreement
// (agreement.cpp), per-run statistics and the paper's claims (claims.cpp), the figures
// (figures.cpp, in the style of style.hpp) and the report (report.cpp).
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <vector>
#include "compare/inputs.hpp"
#include "io/csv.hpp"
#include "io/provenance.hpp"

namespace sizetopo::compare {

struct CompareOptions {
    std::vector<std::string> dem;     ///< local.h5 files (any number of runs of any cases)
    std::vector<std::string> model;   ///< mc.h5 files
    std::vector<std::string> variant; ///< mc.h5 files of a model variant shown beside the paper's (granocentric-mc --measured); optional
    std::vector<std::string> paper_values; ///< mc.h5 files of the paper's model at the paper's own values (granocentric-mc --paper-values); optional
    std::string params, laws;         ///< fitparams outputs (optional: Fig. 5b, 5d, 6 fits, report)
    std::string packing;              ///< a packing.h5 for Fig. 1a (optional)
    std::string output = "-";         ///< agreement CSV
    std::string figures;              ///< directory for PNG/SVG (empty: no figures)
    std::string report;               ///< Markdown report (empty: none)
    std::string claims;               ///< the paper's claims as CSV (empty: none)
    double bin_width = 0.1;           ///< of the DEM size profiles, in r/r_p0
    bool allow_unfinished = false;    ///< use DEM runs whose packing is not at rest (io::check_runs)
    bool allow_duplicates = false;    ///< pool runs measured on the same packing
};

/// One row of the agreement table.
struct Agreement {
    CaseKey key;
    std::string model_source;
    bool distribution_matches = true;   ///< false: the model was run for another distribution/sigma (labelled, warned)
    int n_runs = 0;
    std::size_t n_particles = 0;
    double ks_phi = 0, w1_phi = 0, ks_nb = 0, w1_nb = 0, ks_z = 0, w1_z = 0;
    double profile_phi = 0, profile_z = 0, profile_nb = 0;  ///< rms of (model - DEM)/sem over size bins
    int profile_bins = 0;
    double model_v_c_max_share = NAN;   ///< the model run's largest cell's share of its sum V_c; phi_global_model is NaN from max_cell_share (inputs.hpp)
    double phi_global_dem = 0, phi_global_model = 0, z_mean_dem = 0, z_mean_model = 0, nb_mean_dem = 0, nb_mean_model = 0;
};

/// A DEM size profile: equal-width bins of r/r_p0 with mean and standard error.
struct Profile {
    std::vector<double> r, count, mean, sem;
};
Profile size_profile(const std::vector<double>& r, const std::vector<double>& q, double bin_width);
/// Linear interpolation of (x, y) at `at` (NaN outside the range).
std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& at);

/// The agreement of one DEM case with one model run.
Agreement agree(const DemCase& dem, const ModelCase& model, double bin_width);
/// The model run for a DEM case: same distribution, sigma and Ad; else (with a warning on stderr)
/// the run with the same Ad, or the only one; nullptr when none fits.
const ModelCase* match_model(const DemCase& dem, const std::vector<ModelCase>& models);
/// The variant run of exactly this case (distribution, sigma and Ad), or nullptr.
const ModelCase* match_variant(const DemCase& dem, const std::vector<ModelCase>& variants);
/// The row of a case without a model run (distances NaN).
Agreement unmatched(const DemCase& dem);
/// Global packing fraction sum V_p / sum V_c of the pooled bulk (V_c = V_p / phi_local).
double phi_global(const DemCase& dem);
double mean_of(const std::vector<double>& v);

/// One DEM run's own statistics (before pooling), the unit of the across-seed standard errors.
/// Omega_tot, p_c and the gap law come from fitparams' own code: its reader of local.h5
/// (fit::read_run_sample, each bulk pair's gap once) and fit::fit_groups on this run alone.
struct RunStats {
    CaseKey key;
    std::string source;
    std::size_t n_particles = 0;
    double omega_mean = NAN;                ///< sr
    double p_c_pooled = NAN, p_c_bernoulli = NAN;  ///< sum Z / sum n_b; (<Z> - z_min)/(<n_b> - z_min)
    int z_min = 0;
    double rayleigh_scale = NAN;            ///< maximum-likelihood Rayleigh scale of d_s, r_p0
    double phi_global = NAN, z_mean = NAN, nb_mean = NAN;
    std::vector<double> gaps;               ///< d_s / r_p0 > 0 of non-contacting neighbour pairs, each pair once (fitparams' reader; Fig. 6)
    /// Mean over the bulk cells of the model's cones on the cell's own neighbours over its
    /// tessellated phi_local (localstats' phi_cone, phi_cone_faces, phi_cone_occlusion; NaN when
    /// the local.h5 has no such column): the model's geometry alone (docs/model.md).
    double cone_paper = NAN, cone_faces = NAN, cone_occlusion = NAN;
};
/// `in` is the run's local.h5, `run` what compare read from it.
RunStats run_stats(const io::H5In& in, const DemCase& run);

/// Everything one comparison reads and computes, handed to the figures and the report.
struct Study {
    CompareOptions options;
    std::vector<RunStats> runs;             ///< one per DEM input, input order
    std::vector<DemCase> cases;             ///< pooled over seeds, sorted
    std::vector<ModelCase> models;
    std::vector<const ModelCase*> matched;  ///< per case (nullptr: none)
    std::vector<Agreement> rows;            ///< per case
    std::vector<ModelCase> variants;        ///< --variant runs
    std::vector<const ModelCase*> matched_variant;  ///< per case: the variant run of exactly its case (nullptr: none)
    std::vector<Agreement> variant_rows;    ///< per case with a variant run
    std::vector<ModelCase> paper_models;    ///< --paper-values runs: the paper's construction and values (at Ad = 12 and non-adhesive)
    std::vector<const ModelCase*> matched_paper;  ///< per case: the --paper-values run of exactly its case (nullptr: none)
    std::vector<Agreement> paper_rows;      ///< per case with a --paper-values run
    std::optional<io::CsvTable> params, laws;
    io::Provenance provenance;
    int unfinished = 0;                     ///< DEM runs whose packing is not at rest (--allow-unfinished)
};
/// What the --variant runs are, for keys and sentences: "measured ingredients", and "occlusion
/// shares" (or another step (vi)) when their redistribution is not the paper's.
std::string variant_name(const Study& study);
/// "K of N DEM runs not at rest".
std::string unfinished_note(const Study& study);

/// Reads the inputs, pools the runs into cases and matches the model runs (errors as documented).
Study load_study(const CompareOptions& options);
/// Computes the agreement rows of a loaded study.
void compute_agreement(Study& study);
/// The agreement table (agreement.csv), with provenance.
io::CsvWriter agreement_table(const Study& study);
/// Runs the whole comparison: agreement table, figures, report.
void run_compare(const CompareOptions& options);

}  // namespace sizetopo::compare
