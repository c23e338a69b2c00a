// Packings as text, for exchange with other codes: plain "x y z r", CSV, LAMMPS `dump custom`,
// and extended XYZ (OVITO).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "io/packing.hpp"

namespace sizetopo::io {

enum class PackingFormat { h5, xyzr, csv, lammps_dump, extxyz };
/// Parses a format name (h5, xyzr, csv, lammps-dump, extxyz); usage error otherwise.
PackingFormat parse_packing_format(const std::string& name);
/// Guesses from the file extension (.h5, .xyzr/.txt, .csv, .dump/.lammpstrj, .xyz/.extxyz).
std::optional<PackingFormat> guess_packing_format(const std::string& path);

/// Options for text import. Lengths in the file are divided by `units_per_metre` (exact powers of ten,
/// so micrometre values convert with one correctly rounded division).
struct TextImport {
    double units_per_metre = 1.0;
    /// --length-unit was given. A unit recorded in the file (xyzr "# length_unit=um", CSV
    /// "# length_unit=um", extended XYZ length_unit=um) is used when it was not, and must agree
    /// when it was; with neither, lengths are metres and implausible radii (a median outside
    /// 1 nm .. 1 mm) are warned about.
    bool unit_given = false;
    std::optional<std::array<double, 3>> box;        ///< from --box (in the file's unit)
    std::optional<std::array<bool, 3>> periodic;     ///< from --periodic
};

/// Imports a text packing (`source` names it in messages). The box comes from the file where the
/// format has one (LAMMPS bounds, a "# Lx=.. Ly=.. Lz=.." header), else from `opt.box`; positions
/// in periodic axes are wrapped into [0, L); a box offset (LAMMPS xlo) is subtracted.
Packing import_text(const std::string& text, PackingFormat format, const std::string& source, const TextImport& opt);
/// Exports to text; lengths are multiplied by `units_per_metre`. The unit is recorded (xyzr and
/// CSV as a `# length_unit=` line, extended XYZ as a length_unit= key; a LAMMPS dump has no place
/// for it) and so are the `metadata` lines (the provenance chain: xyzr and CSV only).
std::string export_text(const Packing& p, PackingFormat format, double units_per_metre,
                        const std::vector<std::pair<std::string, std::string>>& metadata = {});
/// Units per metre for "m", "mm", "um" (or "µm", "micron"), "nm"; usage error otherwise.
double parse_length_unit(const std::string& name);
/// The name ("m", "mm", "um", "nm") of a units-per-metre value from parse_length_unit.
std::string length_unit_name(double units_per_metre);

}  // namespace sizetopo::io
