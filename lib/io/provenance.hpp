// Provenance records: who made an output, how, and from what. Each tool appends its record to
// the chain copied from its inputs, so the history from `deposit` survives to `compare`.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sizetopo::io {

class H5In;
class H5Out;
class ParameterSet;
struct CsvTable;

/// One step of the chain: ordered key/value strings (tool, version, command_line, utc_time, host,
/// input.K.path, input.K.sha256, param.NAME, ..., wall_seconds: the tool's run time when it wrote
/// the output).
struct ProvenanceRecord {
    std::vector<std::pair<std::string, std::string>> fields;
    /// Value of `key`, or "" when absent.
    std::string get(const std::string& key) const;
    bool operator==(const ProvenanceRecord& o) const { return fields == o.fields; }
    /// The same run of a tool: every field equal but wall_seconds, which differs between the
    /// outputs one run wrote at different times (fitparams' params.csv and its gap histograms).
    bool same_invocation(const ProvenanceRecord& o) const;
};

/// The record of the running tool plus everything inherited from its inputs.
class Provenance {
public:
    /// Starts the record of the running tool (name and command line from core/invocation).
    Provenance();
    /// Records an effective parameter (given or defaulted).
    void param(const std::string& name, const std::string& value);
    void param(const std::string& name, double value);
    /// Records an input by path and SHA-256 and inherits its chain (duplicates dropped).
    void input(const std::string& path, const std::string& sha256, const std::vector<ProvenanceRecord>& chain);
    void input(const H5In& file);
    void input(const CsvTable& table);
    /// Inherited records first (oldest first), this tool's record last (with its wall_seconds so far).
    std::vector<ProvenanceRecord> chain() const;
    const ProvenanceRecord& own() const { return own_; }
    /// Writes the chain as /parameters/provenance/NN_tool groups of string attributes.
    void write(H5Out& out) const;
    /// The chain as CSV metadata lines "provenance.NN.key=value" (without the leading "# ").
    std::vector<std::pair<std::string, std::string>> csv_metadata() const;
private:
    ProvenanceRecord own_;
    std::vector<ProvenanceRecord> inherited_;
    int n_inputs_ = 0;
};

/// Reads the chain stored in an HDF5 file (empty when it has none).
std::vector<ProvenanceRecord> read_provenance(const H5In& in);
/// Reads the chain stored in a CSV's metadata lines.
std::vector<ProvenanceRecord> read_provenance(const CsvTable& table);
/// A parameter as text: from `params` (the file's /parameters) if there, else from the newest record
/// of `chain` that has param.KEY; "" when neither has it.
std::string recorded_parameter(const ParameterSet& params, const std::vector<ProvenanceRecord>& chain, const std::string& key);
/// Formats a double so that it reads back to the same bits (shortest round-trip form).
std::string format_double(double v);

}  // namespace sizetopo::io
