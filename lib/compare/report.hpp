// compare's Markdown report: summary first, the paper's claims, cases, fitted parameters and
// laws, the DEM-model agreement read in words, the figures with captions, compact provenance.
#pragma once
#include <string>
#include <vector>
#include "compare/figures.hpp"
#include "compare/study.hpp"
#include "io/provenance.hpp"

namespace sizetopo::compare {

/// The report's text; image links are relative to the report's directory.
std::string report_markdown(const Study& s, const std::vector<DrawnFigure>& figures);

/// A command line made short for a reader: the executable's directory dropped and every path
/// argument written relative to `run_dir` (paths under it) or to the working directory.
std::string compact_command(const std::string& command_line, const std::string& run_dir);
/// One line per tool: "`tool` VERSION ×N: `first command`", oldest first.
std::string compact_provenance(const std::vector<io::ProvenanceRecord>& chain, const std::string& run_dir);
/// The wall time of each tool over a provenance chain, as a Markdown table: per tool the records
/// timed (deposit's param.wall_time, else wall_seconds), total, median and range, and those untimed.
std::string stage_costs(const std::vector<io::ProvenanceRecord>& chain);

}  // namespace sizetopo::compare
