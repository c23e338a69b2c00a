// Text import/export of packings.
#include "io/packing_text.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include "core/error.hpp"
#include "core/invocation.hpp"
#include "io/csv.hpp"
#include "io/provenance.hpp"

namespace sizetopo::io {

PackingFormat parse_packing_format(const std::string& n) {
    if (n == "h5" || n == "hdf5" || n == "h5md") return PackingFormat::h5;
    if (n == "xyzr" || n == "txt") return PackingFormat::xyzr;
    if (n == "csv") return PackingFormat::csv;
    if (n == "lammps-dump" || n == "lammps" || n == "dump") return PackingFormat::lammps_dump;
    if (n == "extxyz" || n == "xyz") return PackingFormat::extxyz;
    usage_error("unknown packing format '" + n + "' (expected h5, xyzr, csv, lammps-dump or extxyz)");
}

std::optional<PackingFormat> guess_packing_format(const std::string& path) {
    auto ends = [&](const std::string& s) { return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0; };
    if (ends(".h5") || ends(".hdf5") || ends(".h5md")) return PackingFormat::h5;
    if (ends(".xyzr") || ends(".txt")) return PackingFormat::xyzr;
    if (ends(".csv")) return PackingFormat::csv;
    if (ends(".dump") || ends(".lammpstrj")) return PackingFormat::lammps_dump;
    if (ends(".xyz") || ends(".extxyz")) return PackingFormat::extxyz;
    return std::nullopt;
}

double parse_length_unit(const std::string& n) {
    if (n == "m") return 1.0;
    if (n == "mm") return 1e3;
    if (n == "um" || n == "µm" || n == "micron") return 1e6;
    if (n == "nm") return 1e9;
    usage_error("--length-unit: unknown unit '" + n + "' (expected m, mm, um or nm)");
}

std::string length_unit_name(double u) {
    if (u == 1.0) return "m";
    if (u == 1e3) return "mm";
    if (u == 1e6) return "um";
    if (u == 1e9) return "nm";
    internal_error("length_unit_name: not a unit: " + format_double(u));
}

namespace {
double to_number(const std::string& s, const std::string& where) {
    double v;
    if (!parse_number(s, v)) data_error(where, "'" + s + "' is not a number");
    return v;
}

// A whole number >= 0 that fits an int64 (ids, counts): nan, inf, 1.5 or 1e30 are bad data, not a cast
// (found by make fuzz: 'nan' as the extended-XYZ particle count).
std::int64_t to_whole(double v, const std::string& text, const std::string& where) {
    if (!(v >= 0 && v < 9.2e18 && v == std::floor(v))) data_error(where, "'" + text + "' is not a whole number >= 0");
    return std::int64_t(v);
}
std::int64_t to_whole(const std::string& s, const std::string& where) { return to_whole(to_number(s, where), s, where); }

// Reads "Lx=.. Ly=.. Lz=.." (and "periodic=x,y") from comment lines.
void header_box(const std::string& line, std::optional<std::array<double, 3>>& box, const std::string& where) {
    std::istringstream s(line);
    std::string tok;
    std::array<double, 3> b{NAN, NAN, NAN};
    bool any = false;
    while (s >> tok) {
        for (int k = 0; k < 3; ++k) {
            const std::string key = std::string("L") + "xyz"[k] + "=";
            if (tok.rfind(key, 0) == 0) { b[k] = to_number(tok.substr(3), where + ": header " + key); any = true; }
        }
    }
    if (any) {
        if (std::isnan(b[0]) || std::isnan(b[1]) || std::isnan(b[2])) data_error(where, "header gives only part of the box (need Lx=, Ly= and Lz=)");
        box = b;
    }
}

// The file's unit: the one it records, else --length-unit, else metres (TextImport::unit_given).
double import_unit(const std::string& recorded, const std::string& source, const TextImport& opt, Packing& p) {
    if (recorded.empty()) {
        p.parameters.set("import_length_unit_source", opt.unit_given ? "option" : "default");
        return opt.units_per_metre;
    }
    double u = 0;
    try {
        u = parse_length_unit(recorded);
    } catch (const Error&) {
        data_error(source, "length_unit=" + recorded + " is not a unit (expected m, mm, um or nm)");
    }
    if (opt.unit_given && u != opt.units_per_metre)
        data_error(source, "the file records length_unit=" + recorded + " but --length-unit " + length_unit_name(opt.units_per_metre) +
                               " was given");
    p.parameters.set("import_length_unit_source", "file");
    return u;
}

void finish_import(Packing& p, const std::array<double, 3>& lo, const std::string& source, const TextImport& opt,
                   const std::string& recorded_unit = "") {
    if (p.size() == 0) data_error(source, "no particles found");
    const double u = import_unit(recorded_unit, source, opt, p);
    p.parameters.set("import_units_per_metre", u);
    for (int k = 0; k < 3; ++k) {
        p.edges[k] /= u;
        for (auto& x : p.position) {
            x[k] = (x[k] - lo[k]) / u;
            if (p.periodic[k] && std::isfinite(x[k])) { x[k] = std::fmod(x[k], p.edges[k]); if (x[k] < 0) x[k] += p.edges[k]; }
        }
    }
    for (auto& r : p.radius) r /= u;
    if (lo[0] != 0 || lo[1] != 0 || lo[2] != 0) {
        p.parameters.set("import_offset_x", lo[0] / u);
        p.parameters.set("import_offset_y", lo[1] / u);
        p.parameters.set("import_offset_z", lo[2] / u);
    }
    p.validate(source);
    p.complete();
    if (recorded_unit.empty() && !opt.unit_given) {
        // Microspheres are micrometres across: metre-sized (or sub-nanometre) radii mean a unit was lost.
        std::vector<double> r = p.radius;
        std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
        const double median = r[r.size() / 2];
        if (!(median >= 1e-9 && median <= 1e-3))
            std::cerr << invocation_tool() << ": warning: " << source << ": median radius " << format_double(median)
                      << " m, read in metres (the file records no unit and no --length-unit was given): give --length-unit\n";
    }
}

// "# length_unit=um" and "# provenance.NN.key=value" comment lines of xyzr files.
bool comment_metadata(const std::string& body, std::string& unit, std::vector<std::pair<std::string, std::string>>& meta) {
    std::size_t a = body.find_first_not_of(" \t");
    if (a == std::string::npos) return false;
    const std::string t = body.substr(a);
    const std::size_t eq = t.find('=');
    if (t.rfind("length_unit=", 0) == 0) { unit = t.substr(12); while (!unit.empty() && (unit.back() == '\r' || unit.back() == ' ')) unit.pop_back(); return true; }
    if (t.rfind("provenance.", 0) == 0 && eq != std::string::npos) {
        std::string v = t.substr(eq + 1);
        if (!v.empty() && v.back() == '\r') v.pop_back();
        meta.emplace_back(t.substr(0, eq), v);
        return true;
    }
    return false;
}

Packing import_xyzr(const std::string& text, const std::string& source, const TextImport& opt) {
    Packing p;
    std::optional<std::array<double, 3>> box = opt.box;
    std::istringstream in(text);
    std::string line, unit;
    std::vector<std::pair<std::string, std::string>> meta;
    size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        const size_t a = line.find_first_not_of(" \t\r");
        if (a == std::string::npos) continue;
        if (line[a] == '#') {
            if (comment_metadata(line.substr(a + 1), unit, meta)) continue;
            if (!opt.box) header_box(line.substr(a + 1), box, source);
            continue;
        }
        std::istringstream s(line);
        std::string f[5];
        int n = 0;
        while (n < 5 && s >> f[n]) ++n;
        if (n != 4) data_error(source, "line " + std::to_string(lineno) + ": expected 4 fields 'x y z r', found " + (n == 5 ? std::string("more") : std::to_string(n)));
        const std::string w = source + ": line " + std::to_string(lineno);
        p.position.emplace_back(to_number(f[0], w), to_number(f[1], w), to_number(f[2], w));
        p.radius.push_back(to_number(f[3], w));
    }
    if (!box) data_error(source, "no box: give --box LX,LY,LZ or a '# Lx=.. Ly=.. Lz=..' header line");
    p.edges = *box;
    if (opt.periodic) p.periodic = *opt.periodic;
    finish_import(p, {0, 0, 0}, source, opt, unit);
    CsvTable chain;
    chain.metadata = meta;
    p.provenance = read_provenance(chain);
    return p;
}

Packing import_csv(const std::string& text, const std::string& source, const TextImport& opt) {
    CsvTable t = parse_csv(text, source);
    Packing p;
    const auto x = t.numbers("x"), y = t.numbers("y"), z = t.numbers("z");
    const auto r = t.numbers(t.has("radius") ? "radius" : "r");
    for (size_t i = 0; i < x.size(); ++i) p.position.emplace_back(x[i], y[i], z[i]);
    p.radius = r;
    if (t.has("id"))
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            p.id.push_back(to_whole(t.text(r, "id"), source + ": line " + std::to_string(t.line_of(r)) + ", column 'id'"));
    std::optional<std::array<double, 3>> box = opt.box;
    if (!box && !t.meta("Lx").empty()) {
        box = std::array<double, 3>{to_number(t.meta("Lx"), source + ": Lx"), to_number(t.meta("Ly"), source + ": Ly"), to_number(t.meta("Lz"), source + ": Lz")};
    }
    if (!box) data_error(source, "no box: give --box LX,LY,LZ or '# Lx=..', '# Ly=..', '# Lz=..' lines");
    p.edges = *box;
    if (opt.periodic) p.periodic = *opt.periodic;
    finish_import(p, {0, 0, 0}, source, opt, t.meta("length_unit"));
    p.provenance = read_provenance(t);
    return p;
}

// LAMMPS `dump custom` (last frame): ITEM: BOX BOUNDS with pp/ff flags, ITEM: ATOMS with column names.
Packing import_lammps(const std::string& text, const std::string& source, const TextImport& opt) {
    std::istringstream in(text);
    std::string line;
    Packing p;
    std::array<double, 3> lo{0, 0, 0};
    bool have_frame = false;
    size_t lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.rfind("ITEM: TIMESTEP", 0) == 0) { p = Packing(); have_frame = true; continue; }
        if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) continue;
        if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
            std::istringstream h(line.substr(16));
            std::string flag;
            for (int k = 0; k < 3; ++k) {
                if (!(h >> flag)) flag = "pp";
                if (flag == "xy" || flag == "xz" || flag == "yz") { data_error(source, "line " + std::to_string(lineno) + ": triclinic boxes are not supported"); }
                p.periodic[k] = flag == "pp";
                std::string b;
                if (!std::getline(in, b)) data_error(source, "truncated BOX BOUNDS");
                ++lineno;
                std::istringstream bs(b);
                std::string a, c;
                bs >> a >> c;
                lo[k] = to_number(a, source + ": line " + std::to_string(lineno));
                p.edges[k] = to_number(c, source + ": line " + std::to_string(lineno)) - lo[k];
            }
            continue;
        }
        if (line.rfind("ITEM: ATOMS", 0) == 0) {
            std::istringstream h(line.substr(11));
            std::vector<std::string> cols;
            for (std::string c; h >> c;) cols.push_back(c);
            auto col = [&](const std::string& name) -> int {
                for (size_t i = 0; i < cols.size(); ++i) if (cols[i] == name) return int(i);
                return -1;
            };
            const int cx = col("x"), cy = col("y"), cz = col("z"), cr = col("radius"), cid = col("id");
            const int cvx = col("vx"), cvy = col("vy"), cvz = col("vz"), cox = col("omegax"), coy = col("omegay"), coz = col("omegaz");
            for (auto [c, n] : {std::pair{cx, "x"}, {cy, "y"}, {cz, "z"}, {cr, "radius"}})
                if (c < 0) data_error(source, "line " + std::to_string(lineno) + ": ITEM: ATOMS lacks column '" + n + "'");
            while (in.peek() != EOF && in.peek() != 'I') {
                if (!std::getline(in, line)) break;
                ++lineno;
                if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
                std::istringstream s(line);
                std::vector<std::string> f;
                for (std::string v; s >> v;) f.push_back(v);
                if (f.size() != cols.size()) data_error(source, "line " + std::to_string(lineno) + ": " + std::to_string(f.size()) + " fields for " + std::to_string(cols.size()) + " columns");
                const std::string w = source + ": line " + std::to_string(lineno);
                p.position.emplace_back(to_number(f[cx], w), to_number(f[cy], w), to_number(f[cz], w));
                p.radius.push_back(to_number(f[cr], w));
                if (cid >= 0) p.id.push_back(to_whole(f[cid], w));
                if (cvx >= 0 && cvy >= 0 && cvz >= 0) p.velocity.emplace_back(to_number(f[cvx], w), to_number(f[cvy], w), to_number(f[cvz], w));
                if (cox >= 0 && coy >= 0 && coz >= 0) p.angular_velocity.emplace_back(to_number(f[cox], w), to_number(f[coy], w), to_number(f[coz], w));
            }
        }
    }
    if (!have_frame) data_error(source, "not a LAMMPS dump (no 'ITEM: TIMESTEP')");
    for (auto& v : p.velocity) v /= opt.units_per_metre;
    if (opt.periodic) p.periodic = *opt.periodic;
    finish_import(p, lo, source, opt);
    return p;
}

Packing import_extxyz(const std::string& text, const std::string& source, const TextImport& opt) {
    std::istringstream in(text);
    std::string line;
    if (!std::getline(in, line)) data_error(source, "empty file");
    const long n = long(to_whole(line, source + ": line 1 (particle count)"));
    std::string comment;
    std::getline(in, comment);
    Packing p;
    const size_t lat = comment.find("Lattice=\"");
    if (lat == std::string::npos) data_error(source, "line 2: no Lattice=\"...\" box");
    std::istringstream ls(comment.substr(lat + 9, comment.find('"', lat + 9) - lat - 9));
    double m[9];
    for (double& v : m) if (!(ls >> v)) data_error(source, "line 2: Lattice needs 9 numbers");
    p.edges = {m[0], m[4], m[8]};
    const size_t pbc = comment.find("pbc=\"");
    if (pbc != std::string::npos) {
        std::istringstream ps(comment.substr(pbc + 5));
        for (int k = 0; k < 3; ++k) { std::string t; ps >> t; p.periodic[k] = t[0] == 'T'; }
    }
    for (long i = 0; i < n; ++i) {
        if (!std::getline(in, line)) data_error(source, "expected " + std::to_string(n) + " particles, file ends after " + std::to_string(i));
        std::istringstream s(line);
        std::string species, f[4];
        s >> species >> f[0] >> f[1] >> f[2] >> f[3];
        const std::string w = source + ": line " + std::to_string(i + 3);
        p.position.emplace_back(to_number(f[0], w), to_number(f[1], w), to_number(f[2], w));
        p.radius.push_back(to_number(f[3], w));
    }
    if (opt.periodic) p.periodic = *opt.periodic;
    std::string unit;
    if (const size_t k = comment.find("length_unit="); k != std::string::npos) {
        std::istringstream us(comment.substr(k + 12));
        us >> unit;
    }
    finish_import(p, {0, 0, 0}, source, opt, unit);
    return p;
}
}  // namespace

Packing import_text(const std::string& text, PackingFormat format, const std::string& source, const TextImport& opt) {
    switch (format) {
        case PackingFormat::xyzr: return import_xyzr(text, source, opt);
        case PackingFormat::csv: return import_csv(text, source, opt);
        case PackingFormat::lammps_dump: return import_lammps(text, source, opt);
        case PackingFormat::extxyz: return import_extxyz(text, source, opt);
        case PackingFormat::h5: break;
    }
    internal_error("import_text called for HDF5");
}

std::string export_text(const Packing& p, PackingFormat format, double units_per_metre,
                        const std::vector<std::pair<std::string, std::string>>& metadata) {
    std::string s;
    auto f = [&](double v) { return format_double(v * units_per_metre); };
    const size_t n = p.size();
    const std::string unit = length_unit_name(units_per_metre);
    switch (format) {
        case PackingFormat::xyzr:
            for (const auto& [k, v] : metadata) s += "# " + k + "=" + v + "\n";
            s += "# length_unit=" + unit + "\n";
            s += "# Lx=" + f(p.edges[0]) + " Ly=" + f(p.edges[1]) + " Lz=" + f(p.edges[2]) + "\n";
            for (size_t i = 0; i < n; ++i) s += f(p.position[i][0]) + " " + f(p.position[i][1]) + " " + f(p.position[i][2]) + " " + f(p.radius[i]) + "\n";
            return s;
        case PackingFormat::csv: {
            CsvWriter w({"id", "x", "y", "z", "radius"});
            w.meta(metadata);
            w.meta("length_unit", unit);
            w.meta("Lx", f(p.edges[0])); w.meta("Ly", f(p.edges[1])); w.meta("Lz", f(p.edges[2]));
            for (size_t i = 0; i < n; ++i) w.row({std::to_string(p.id[i]), f(p.position[i][0]), f(p.position[i][1]), f(p.position[i][2]), f(p.radius[i])});
            return w.str();
        }
        case PackingFormat::lammps_dump: {
            s += "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" + std::to_string(n) + "\nITEM: BOX BOUNDS";
            for (int k = 0; k < 3; ++k) s += p.periodic[k] ? " pp" : " ff";
            s += "\n";
            for (int k = 0; k < 3; ++k) s += "0 " + f(p.edges[k]) + "\n";
            s += "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz\n";
            for (size_t i = 0; i < n; ++i) {
                s += std::to_string(p.id[i]) + " 1 " + f(p.position[i][0]) + " " + f(p.position[i][1]) + " " + f(p.position[i][2]) + " " + f(p.radius[i]);
                for (int k = 0; k < 3; ++k) s += " " + f(p.velocity[i][k]);
                for (int k = 0; k < 3; ++k) s += " " + format_double(p.angular_velocity[i][k]);
                s += "\n";
            }
            return s;
        }
        case PackingFormat::extxyz: {
            s += std::to_string(n) + "\n";
            s += "Lattice=\"" + f(p.edges[0]) + " 0 0 0 " + f(p.edges[1]) + " 0 0 0 " + f(p.edges[2]) +
                 "\" Properties=species:S:1:pos:R:3:radius:R:1:id:I:1 pbc=\"" + (p.periodic[0] ? "T" : "F") + " " +
                 (p.periodic[1] ? "T" : "F") + " " + (p.periodic[2] ? "T" : "F") + "\" length_unit=" + unit + "\n";
            for (size_t i = 0; i < n; ++i)
                s += "S " + f(p.position[i][0]) + " " + f(p.position[i][1]) + " " + f(p.position[i][2]) + " " + f(p.radius[i]) + " " + std::to_string(p.id[i]) + "\n";
            return s;
        }
        case PackingFormat::h5: break;
    }
    internal_error("export_text called for HDF5");
}

}  // namespace sizetopo::io
