// Format conversion of packings.
#include "io/convert.hpp"
#include <filesystem>
#include "core/error.hpp"
#include <cctype>
#include <cmath>
#include "core/size_distribution.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"

namespace sizetopo::io {

std::pair<std::string, std::string> parse_param(const std::string& text) {
    const auto eq = text.find('=');
    const std::string key = text.substr(0, eq), value = eq == std::string::npos ? "" : text.substr(eq + 1);
    if (eq == std::string::npos || key.empty() || value.empty())
        usage_error("--param: expected KEY=VALUE (e.g. ad=0.6), got '" + text + "'");
    for (char c : key)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
            usage_error("--param " + text + ": KEY must be letters, digits and '_'");
    double v = 0;
    const bool number = parse_number(value, v);
    if ((key == "ad" || key == "sigma") && !(number && v >= 0 && std::isfinite(v)))
        usage_error("--param " + text + ": " + key + " must be a number >= 0");
    if (key == "r0" && !(number && v > 0 && std::isfinite(v))) usage_error("--param " + text + ": r0 must be a length > 0 in m");
    if (key == "distribution") parse_size_kind(value);  // a known name (usage error otherwise)
    return {key, value};
}

void convert_packing(const ConvertOptions& opt) {
    const PackingFormat from = opt.from ? *opt.from : guess_packing_format(opt.input).value_or(PackingFormat::h5);
    // "-" (a pipe) and devices (/dev/null, a FIFO) are HDF5 unless --to says otherwise; a file
    // name must tell its format.
    const auto guessed = guess_packing_format(opt.output);
    std::error_code ec;
    const bool device = std::filesystem::exists(opt.output, ec) && !std::filesystem::is_regular_file(opt.output, ec);
    if (!opt.to && !guessed && opt.output != "-" && !device)
        usage_error("-o " + opt.output + ": unknown extension (known: .h5 .hdf5 .h5md .xyzr .txt .csv .dump .lammpstrj .xyz .extxyz); give --to FORMAT");
    const PackingFormat to = opt.to ? *opt.to : guessed.value_or(PackingFormat::h5);
    check_writable(opt.output);
    Provenance prov;
    Packing p;
    if (from == PackingFormat::h5) {
        const H5In in = H5In::open(opt.input);
        p = read_packing(in);
        prov.input(in);
    } else {
        const std::string text = read_input(opt.input);
        const std::string name = opt.input == "-" ? "stdin" : opt.input;
        p = import_text(text, from, name, opt.import);
        prov.input(name, sha256_hex(text), p.provenance);  // a text file written by convert carries its chain
    }
    prov.param("export_units_per_metre", opt.export_units_per_metre);
    for (const auto& [key, value] : opt.params) {
        double v;
        if (parse_number(value, v)) p.parameters.set(key, v);
        else p.parameters.set(key, value);
        prov.param(key, value);
    }
    if (to == PackingFormat::h5) write_packing(p, opt.output, prov, opt.contact_precision);
    else write_output(opt.output, export_text(p, to, opt.export_units_per_metre, prov.csv_metadata()));
}

}  // namespace sizetopo::io
