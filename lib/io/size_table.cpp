// --distribution values, size tables, and their /parameters record.
#include "io/size_table.hpp"
#include <cmath>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/parameter_set.hpp"

namespace sizetopo::io {

void read_size_table(const std::string& path, SizeDistribution& d) {
    const CsvTable t = read_csv(path);
    const bool by_diameter = t.has("diameter_um");
    if (!by_diameter && !t.has("radius_um"))
        data_error(t.source, "missing column 'diameter_um' or 'radius_um' (the upper edge of each size class, in micrometres)");
    const bool by_volume = t.has("volume_percent");
    if (!by_volume && !t.has("number_percent"))
        data_error(t.source, "missing column 'volume_percent' or 'number_percent' (each class's share)");
    const std::string size_col = by_diameter ? "diameter_um" : "radius_um";
    const std::string pct_col = by_volume ? "volume_percent" : "number_percent";
    std::vector<double> edges = t.numbers(size_col), pct = t.numbers(pct_col);
    if (edges.size() < 2) data_error(t.source, "column '" + size_col + "': at least two rows (the lowest edge, then one row per class)");
    if (pct[0] != 0.0)
        data_error(t.source, "column '" + pct_col + "', row 1: the first row is the lower edge of the smallest class and must have 0 %, got " + t.text(0, pct_col));
    for (double& e : edges) e *= (by_diameter ? 0.5 : 1.0) * 1e-6;  // radius in m
    pct.erase(pct.begin());
    d.set_classes(edges, pct, by_volume, t.source + ": columns '" + size_col + "', '" + pct_col + "'");
    d.table_source = path;
    d.table_sha256 = t.sha256;
}

void set_size_distribution(SizeDistribution& d, const std::string& spec, bool sigma_given) {
    const auto colon = spec.find(':');
    const std::string name = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
    const SizeKind kind = parse_size_kind(name);
    if (kind == SizeKind::table) {
        if (arg.empty()) usage_error("--distribution table:FILE: the size table's file is missing");
        if (sigma_given) usage_error("--sigma: a table distribution has its own sigma (from its classes); leave --sigma out");
        read_size_table(arg, d);
        return;
    }
    d.kind = kind;
    if (kind == SizeKind::bimodal) {
        double ratio = 2.0, fraction = 0.5;
        if (!arg.empty()) {
            const auto comma = arg.find(',');
            if (comma == std::string::npos || !parse_number(arg.substr(0, comma), ratio) || !parse_number(arg.substr(comma + 1), fraction))
                usage_error("--distribution bimodal:RATIO,FRACTION: expected two numbers, e.g. bimodal:2,0.3, got '" + spec + "'");
        }
        d.set_bimodal(ratio, fraction);
    } else if (!arg.empty()) {
        usage_error("--distribution " + name + " takes no ':' parameters, got '" + spec + "'");
    }
}

void record_size_extras(const SizeDistribution& d, ParameterSet& out) {
    const std::string extra = d.extra();
    if (!extra.empty()) out.set("size_parameters", extra);
    if (d.kind == SizeKind::table) {
        out.set("size_table_r0", d.table_r0);
        out.set("size_table_sha256", d.table_sha256);
        out.set("size_table_source", d.table_source);
    }
}

void read_size_extras(const ParameterSet& in, SizeDistribution& d, const std::string& where) {
    if (d.kind != SizeKind::bimodal && d.kind != SizeKind::table) return;
    const auto extra = in.text("size_parameters");
    if (!extra) data_error(where + ": /parameters", "a " + to_string(d.kind) + " distribution without its 'size_parameters'");
    d.set_extra(*extra, where + ": /parameters size_parameters");
    if (d.kind == SizeKind::table) {
        d.table_r0 = in.number("size_table_r0").value_or(0.0);
        d.table_sha256 = in.text("size_table_sha256").value_or("");
        d.table_source = in.text("size_table_source").value_or("");
    }
}

}  // namespace sizetopo::io
