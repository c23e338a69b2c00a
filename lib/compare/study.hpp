// `compare`: agreement between the DEM cases and the model runs (KS and W1 distances of the
// phi_local, n_b and Z_local distributions, profile errors weighted by the DEM standard errors,
// global phi and mean Z), the paper's figures, and a Markdown report.
#pragma once
#include <string>
#include <vector>
#include "compare/inputs.hpp"

namespace sizetopo::compare {

struct CompareOptions {
    std::vector<std::string> dem;     ///< local.h5 files (any number of runs of any cases)
    std::vector<std::string> model;   ///< mc.h5 files
    std::string params, laws;         ///< fitparams outputs (optional: Fig. 5b, 5d, 6 fits, report)
    std::string packing;              ///< a packing.h5 for Fig. 1a (optional)
    std::string output = "-";         ///< agreement CSV
    std::string figures;              ///< directory for PNG/SVG (empty: no figures)
    std::string report;               ///< Markdown report (empty: none)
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
    double phi_global_dem = 0, phi_global_model = 0, z_mean_dem = 0, z_mean_model = 0, nb_mean_dem = 0, nb_mean_model = 0;
};

/// A DEM size profile: equal-width bins of r/r_p0 with mean and standard error.
struct Profile {
    std::vector<double> r, count, mean, sem;
};
Profile size_profile(const std::vector<double>& r, const std::vector<double>& q, double bin_width);
/// Linear interpolation of (x, y) at `at` (NaN outside the range).
std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& at);

/// Matches each DEM case with its model run: same distribution, sigma and Ad; else (with a
/// warning on stderr) the run with the same Ad, or the only one.
Agreement agree(const DemCase& dem, const ModelCase& model, double bin_width);
/// Runs the whole comparison.
void run_compare(const CompareOptions& options);

}  // namespace sizetopo::compare
