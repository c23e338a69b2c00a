// `convert`: packings between HDF5 (H5MD) and text formats of other codes.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "io/packing.hpp"
#include "io/packing_text.hpp"

namespace sizetopo::io {

struct ConvertOptions {
    std::string input = "-", output = "-";
    std::optional<PackingFormat> from, to;  ///< guessed from extensions when absent (h5 otherwise)
    TextImport import;                      ///< box, periodicity and unit for text input
    double export_units_per_metre = 1.0;    ///< length unit of text output
    ContactPrecision contact_precision = ContactPrecision::double_precision;  ///< of HDF5 output
    /// --param KEY=VALUE: run parameters a packing made elsewhere lacks (ad, sigma, distribution,
    /// seed, r0, ...), set in /parameters (numbers as numbers) and recorded in the provenance, so
    /// the later stages group the run as if deposit had made it.
    std::vector<std::pair<std::string, std::string>> params;
};

/// Parses "KEY=VALUE" for --param: KEY of letters, digits and '_'; ad, sigma and r0 must be
/// numbers (ad, sigma >= 0, r0 > 0), distribution a known name. Usage errors otherwise.
std::pair<std::string, std::string> parse_param(const std::string& text);

/// Reads `input`, checks it, writes `output` (atomically); text imports record the box and the
/// unit they used in /parameters, and the input's SHA-256 in the provenance.
void convert_packing(const ConvertOptions& opt);

}  // namespace sizetopo::io
