// Rest state and duplicate packings of input runs.
#include "io/run_checks.hpp"
#include <iostream>
#include <map>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/parameter_set.hpp"

namespace sizetopo::io {

RestState rest_state(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain) {
    const std::string v = recorded_parameter(params, chain, "at_rest");
    if (v == "true") return RestState::at_rest;
    if (v == "false") {
        // deposit --from runs a fixed number of steps and never tests for rest: it continues the
        // state it was given, so it counts as at rest when that state was.
        if (recorded_parameter(params, chain, "mode") == "continue") {
            for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                if (it->get("param.mode") == "deposit") return it->get("param.at_rest") == "true" ? RestState::at_rest : RestState::not_at_rest;
            return RestState::unknown;
        }
        return RestState::not_at_rest;
    }
    return RestState::unknown;
}

std::string rest_description(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain) {
    std::string s = "at_rest = " + recorded_parameter(params, chain, "at_rest");
    const std::string reason = recorded_parameter(params, chain, "stop_reason");
    if (!reason.empty()) s += ", stopped by " + reason;
    const std::string steps = recorded_parameter(params, chain, "steps");
    if (!steps.empty()) s += " after " + steps + " steps";
    return s;
}

bool warn_if_not_at_rest(const std::string& tool, const std::string& source, const ParameterSet& params,
                         const std::vector<ProvenanceRecord>& chain) {
    if (rest_state(params, chain) != RestState::not_at_rest) return false;
    std::cerr << tool << ": warning: " << source << ": the packing is not at rest (" << rest_description(params, chain)
              << "): its statistics describe a bed still settling; the flag is carried into the outputs\n";
    return true;
}

RunRecord run_record(const H5In& in) {
    RunRecord r;
    r.path = in.name();
    const ParameterSet params = ParameterSet::read(in, "/parameters");
    const auto chain = read_provenance(in);
    // localstats records the packing as its first input; a copy of the file, or a second
    // localstats run on the same packing, has the same packing SHA-256.
    for (auto it = chain.rbegin(); it != chain.rend() && r.packing_sha256.empty(); ++it)
        if (it->get("tool") == "localstats") r.packing_sha256 = it->get("input.0.sha256");
    if (r.packing_sha256.empty()) r.packing_sha256 = in.sha256();
    r.rest = rest_state(params, chain);
    r.rest_text = rest_description(params, chain);
    return r;
}

int check_runs(const std::string& tool, const std::vector<RunRecord>& runs, const RunChecks& checks) {
    std::map<std::string, const RunRecord*> seen;
    for (const auto& r : runs) {
        const auto [it, fresh] = seen.emplace(r.packing_sha256, &r);
        if (fresh) continue;
        const std::string what = "measured on the same packing (SHA-256 " + r.packing_sha256.substr(0, 12) + "...) as " + it->second->path;
        if (!checks.allow_duplicates)
            data_error(r.path, what + ": a run given twice would be pooled as two (give --allow-duplicates to pool it anyway)");
        std::cerr << tool << ": warning: " << r.path << ": " << what << "; pooled twice (--allow-duplicates)\n";
    }
    int unfinished = 0;
    for (const auto& r : runs) {
        if (r.rest != RestState::not_at_rest) continue;
        ++unfinished;
        if (!checks.allow_unfinished)
            data_error(r.path, "the packing is not at rest (" + r.rest_text +
                                   "); rerun deposit until rest, or give --allow-unfinished to use it anyway (the outputs are then marked)");
        std::cerr << tool << ": warning: " << r.path << ": the packing is not at rest (" << r.rest_text << "); used (--allow-unfinished)\n";
    }
    return unfinished;
}

}  // namespace sizetopo::io
