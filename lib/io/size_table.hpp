// --distribution for every tool that draws radii: the name of a size distribution with its own
// parameters (bimodal:RATIO,FRACTION) or a measured size table (table:FILE, a laser-diffraction
// style CSV of class edges and volume or number percentages), and its record in /parameters.
// Formats and formulas: docs/size-distributions.md.
#pragma once
#include <string>
#include "core/size_distribution.hpp"

namespace sizetopo::io {

class ParameterSet;

/// Sets `d` from a --distribution value: mono | gaussian | lognormal | uniform | bimodal
/// [:RATIO,FRACTION] | table:FILE. `sigma_given`: --sigma was on the command line, an error with
/// a table (whose sigma is its own). Usage errors for a bad value, bad-data errors naming the file
/// and column for a bad table.
void set_size_distribution(SizeDistribution& d, const std::string& spec, bool sigma_given);

/// Reads a size table (CSV): a size column `diameter_um` or `radius_um` (the upper edge of each
/// class; the first row is the lower edge of the smallest class, with 0 %) and a column
/// `volume_percent` or `number_percent` (the class's share). Fills kind, classes, sigma,
/// table_r0, table_source and table_sha256 of `d`.
void read_size_table(const std::string& path, SizeDistribution& d);

/// Adds the parameters beyond distribution, sigma and window to `out`: size_parameters (extra()),
/// and for a table size_table_r0 (m), size_table_sha256 and size_table_source.
void record_size_extras(const SizeDistribution& d, ParameterSet& out);
/// Reads them back into `d` (whose kind is set); `where` names the file for errors.
void read_size_extras(const ParameterSet& in, SizeDistribution& d, const std::string& where);

}  // namespace sizetopo::io
