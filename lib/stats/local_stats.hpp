// The localstats analysis on a CellComplex: pair table, bulk selection, every available
// per-particle statistic, global bulk values, and the samples behind the PDFs.
#pragma once
#include <map>
#include <string>
#include <vector>
#include "stats/bulk.hpp"
#include "stats/cells.hpp"
#include "stats/pairs.hpp"
#include "stats/stat.hpp"

namespace sizetopo::stats {

struct LocalStatsOptions {
    PairOptions pairs;
    BulkOptions bulk;
};

struct LocalStats {
    PairTable pairs;
    BulkSelection bulk;
    std::vector<const ParticleStatistic*> statistics;  ///< the available ones, registry order
    std::map<std::string, std::vector<double>> values; ///< per particle, by statistic name
    double global_phi = 0;       ///< sum V_p / sum V_c over the bulk
    double mean_z = 0;           ///< <z_local> over the bulk
    double mean_z_geometric = 0;
    double mean_z_dem = 0;       ///< NaN without a DEM contact list
    double mean_nb = 0, mean_omega_tot = 0, mean_phi_local = 0;
    /// The values of `name` over the bulk particles.
    std::vector<double> bulk_values(const std::string& name) const;
    /// d_s / r_p0 of the bulk particles' non-contacting counted neighbours with d_s > 0, each pair
    /// once (the contact peak at 0 removed, as in Fig. 6).
    std::vector<double> bulk_gaps;
};

/// Runs the analysis. Throws a data error naming `where` when no bulk particle is left.
LocalStats compute_local_stats(const CellComplex& cells, const LocalStatsOptions& options, const std::string& where);

}  // namespace sizetopo::stats
