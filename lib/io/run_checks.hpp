// Guards on the runs a tool pools or compares: packings that never came to rest, and the same
// packing given twice (docs/formats.md, "Run checks").
#pragma once
#include <string>
#include <vector>
#include "io/provenance.hpp"

namespace sizetopo::io {

class H5In;
class ParameterSet;

/// Whether the deposit that made a packing met its rest criterion (the `at_rest` parameter that
/// deposit records, carried by every later tool in /parameters or the provenance chain).
enum class RestState { at_rest, not_at_rest, unknown };  ///< unknown: not made by deposit (e.g. imported)
RestState rest_state(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain);
/// "at_rest = false, stopped by steps after 150000 steps" (for messages).
std::string rest_description(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain);
/// Prints "TOOL: warning: SOURCE: the packing is not at rest (...)..." when `state` says so;
/// returns whether it did.
bool warn_if_not_at_rest(const std::string& tool, const std::string& source, const ParameterSet& params,
                         const std::vector<ProvenanceRecord>& chain);

/// One input run of fitparams or compare (a local.h5).
struct RunRecord {
    std::string path;
    std::string packing_sha256;  ///< SHA-256 of the packing it was measured on (provenance), else the file's
    RestState rest = RestState::unknown;
    std::string rest_text;       ///< rest_description()
};
/// Reads the record of a local.h5 (its /parameters and provenance chain).
RunRecord run_record(const H5In& in);

struct RunChecks {
    bool allow_unfinished = false;  ///< --allow-unfinished: pool packings not at rest (warned about)
    bool allow_duplicates = false;  ///< --allow-duplicates: pool the same packing more than once
};
/// Refuses (bad data, exit 3) two inputs measured on the same packing, naming both paths, and any
/// input whose packing is not at rest; with the options, warns instead. Returns the number of
/// inputs not at rest (0 when all are at rest or unknown).
int check_runs(const std::string& tool, const std::vector<RunRecord>& runs, const RunChecks& checks);

}  // namespace sizetopo::io
