// localstats outputs: local.h5 (+ XDMF sidecar), the size-profile CSV, the particles CSV and the
// PDF/CDF CSVs; layouts in docs/localstats.md.
#pragma once
#include <string>
#include <vector>
#include "io/csv.hpp"
#include "io/packing.hpp"
#include "io/tess_format.hpp"
#include "io/parameter_set.hpp"
#include "io/provenance.hpp"
#include "stats/local_stats.hpp"
#include "stats/binning.hpp"
#include "stats/tess_input.hpp"

namespace sizetopo::stats {

/// Column selection (--columns): empty keeps everything.
struct ColumnFilter {
    std::vector<std::string> names;
    bool keep(const std::string& column) const;
};

/// Writes local.h5 to `target` ("-": stdout) with `parameters` as /parameters attributes and the
/// provenance chain; for a file target also NAME.xmf so ParaView colours the spheres by every
/// per-particle array.
void write_local_h5(const CellComplex& cells, const LocalStats& stats, const io::ParameterSet& parameters,
                    const io::Provenance& provenance, const std::string& target);

/// What localstats records about one run (docs/localstats.md, "Provenance"): /parameters of
/// local.h5 (the packing's parameters, then this tool's effective settings), the provenance
/// (those settings, then the packing's and the tessellation's chains) and the CSV header (the
/// provenance, the run's keys ad, sigma, distribution, seed, r0, contact, margin_over_r0,
/// area_threshold, and summary_metadata()).
struct LocalRecord {
    io::ParameterSet parameters;
    io::Provenance provenance;
    std::vector<std::pair<std::string, std::string>> csv_header;
};
/// The profiles' binning as given (recorded, not used here).
struct ProfileBinning {
    int bins = 10;
    std::string mode = "width";
};
LocalRecord local_record(const io::Packing& packing, const io::Tessellation& tess, const CellComplex& cells,
                         const CellInputInfo& input, const LocalStatsOptions& options, const LocalStats& stats,
                         const ProfileBinning& binning);

/// Summary lines of the CSV headers: global bulk phi, mean Z (both readings), counts.
std::vector<std::pair<std::string, std::string>> summary_metadata(const LocalStats& stats);

/// The size profile: r_over_r0, r_lo, r_hi, count, then KEY_mean, KEY_sem of every profiled statistic
/// (phi, z, nb, omega_tot), over the bulk particles.
io::CsvWriter profiles_csv(const LocalStats& stats, int bins, BinMode mode, const ColumnFilter& columns);

/// One row per particle: every statistic and `included`.
io::CsvWriter particles_csv(const LocalStats& stats, const ColumnFilter& columns);

/// Histograms as CSVs (lo, hi, value, count, pdf, cdf): phi_local, n_neighbours, z_local, omega_tot
/// (its cdf column is Fig. 5a) and ds_over_r0 with the contact peak removed (Fig. 6).
/// Returns (file stem, table) pairs.
std::vector<std::pair<std::string, io::CsvWriter>> distribution_csvs(const LocalStats& stats, int bins);

/// Usage error if a --columns name is in none of the tables.
void check_columns(const ColumnFilter& columns, const LocalStats& stats);

}  // namespace sizetopo::stats
