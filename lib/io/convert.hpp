// `convert`: packings between HDF5 (H5MD) and text formats of other codes.
#pragma once
#include <optional>
#include <string>
#include "io/packing_text.hpp"

namespace sizetopo::io {

struct ConvertOptions {
    std::string input = "-", output = "-";
    std::optional<PackingFormat> from, to;  ///< guessed from extensions when absent (h5 otherwise)
    TextImport import;                      ///< box, periodicity and unit for text input
    double export_units_per_metre = 1.0;    ///< length unit of text output
};

/// Reads `input`, checks it, writes `output` (atomically); text imports record the box and the
/// unit they used in /parameters, and the input's SHA-256 in the provenance.
void convert_packing(const ConvertOptions& opt);

}  // namespace sizetopo::io
