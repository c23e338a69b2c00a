// What `compare` reads: the DEM runs' local statistics (local.h5, pooled per case) and the model
// runs (mc.h5), each labelled by its case (size distribution, sigma, Ad).
#pragma once
#include <cmath>
#include <string>
#include <vector>
#include "compare/distance.hpp"

namespace sizetopo::io { class H5In; }

namespace sizetopo::compare {

/// A case of the study. Ad = 0 is the non-adhesive case.
struct CaseKey {
    std::string distribution;  ///< mono, gaussian, lognormal
    double sigma = 0, ad = 0;
    /// "gaussian_sigma0.4_ad12" (files) and "N σ=0.4 Ad=12" (legends, the paper's N/LN prefixes).
    std::string id() const;
    std::string legend() const;
    bool operator<(const CaseKey& o) const;
    bool operator==(const CaseKey& o) const;
};

/// One case's DEM statistics, pooled over its runs (seeds): bulk particles only.
struct DemCase {
    CaseKey key;
    std::vector<std::string> sources;
    std::vector<double> r, phi, z, nb, omega;  ///< per bulk particle; r = r_p / r_p0, omega in sr
    /// Per bulk particle, localstats' phi_cone, phi_cone_faces, phi_cone_occlusion over its
    /// phi_local (the model's cones on the cell's own neighbours; NaN where undefined); empty
    /// when the local.h5 has no such column.
    std::vector<double> cone_paper, cone_faces, cone_occlusion;
};

/// One model run (mc.h5).
struct ModelCase {
    CaseKey key;
    bool ad_known = false;     ///< Ad found in the run's --row (else matched by distribution and sigma)
    std::string source;
    PiecewiseCdf phi, nb, z, omega;  ///< from the stored PDFs
    std::vector<double> phi_edges, phi_density;
    std::vector<double> profile_r, profile_phi, profile_z, profile_nb;
    double phi_global = 0, z_mean = 0, nb_mean = 0;
    double v_c_max_share = NAN;      ///< the largest cell's share of the run's sum V_c (NaN: not recorded)
    std::string redistribution = "proportional";  ///< step (vi) of the run (/parameters redistribute)
    bool phi_global_converged() const;
};

/// 0.1 %: 100 times the largest share of the paper's model at Ad = 12 (1.3e-5 at 10^7 cells),
/// and below the 0.2 % at which the variant's phi_global moved 1.7 % between 10^6 and 10^7
/// cells (docs/model.md, "phi_global").
inline constexpr double max_cell_share = 0.001;
/// A model run's phi_global has converged: no one cell holds max_cell_share or more of the
/// cells' volume (a run that does not record the share, NaN, counts as converged).
inline bool phi_global_converged(double v_c_max_share) { return !(v_c_max_share >= max_cell_share); }
inline bool ModelCase::phi_global_converged() const { return compare::phi_global_converged(v_c_max_share); }

/// Reads one local.h5 (bulk particles and gaps) and the case it belongs to (from its parameters
/// or provenance). Bad-data errors name the file and dataset.
DemCase read_dem_run(const io::H5In& in);
/// Pools runs of the same case (input order does not matter: cases and sources are sorted).
std::vector<DemCase> pool_by_case(std::vector<DemCase> runs);
/// Reads mc.h5.
ModelCase read_model(const io::H5In& in);

}  // namespace sizetopo::compare
