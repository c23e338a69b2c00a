// libFuzzer harness (make fuzz): the CSV parser (every column as numbers, the provenance lines)
// and the text packing readers (xyzr, CSV, LAMMPS dump, extended XYZ; the first byte picks one).
#include <cstdint>
#include <string>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/packing_text.hpp"
#include "io/provenance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sizetopo::io;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const CsvTable t = parse_csv(text, "fuzz.csv");
        for (const auto& h : t.header) try { (void)t.numbers(h); } catch (const sizetopo::Error&) {}
        (void)read_provenance(t);
    } catch (const sizetopo::Error&) {
    }
    if (size == 0) return 0;
    const PackingFormat formats[] = {PackingFormat::xyzr, PackingFormat::csv, PackingFormat::lammps_dump, PackingFormat::extxyz};
    TextImport opt;
    if (data[0] & 4) opt.box = std::array<double, 3>{1e-4, 1e-4, 1e-4};
    try {
        (void)import_text(text.substr(1), formats[data[0] & 3], "fuzz.txt", opt);
    } catch (const sizetopo::Error&) {
    }
    return 0;
}
