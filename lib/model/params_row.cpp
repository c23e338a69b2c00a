// Reads the model parameters from a params.csv row.
#include "model/params_row.hpp"
#include "io/size_table.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include "core/error.hpp"
#include "io/provenance.hpp"
#include "model/presets.hpp"

namespace sizetopo::model {

namespace {
std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}
std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
bool same_value(const std::string& cell, const std::string& wanted) {
    double a, b;
    if (io::parse_number(cell, a) && io::parse_number(wanted, b))
        return a == b || std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
    return lower(trim(cell)) == lower(trim(wanted));
}
std::size_t select_row(const io::CsvTable& t, const std::string& key) {
    double number;
    if (io::parse_number(key, number)) {
        if (number < 0 || number != std::floor(number) || number >= double(t.rows.size()))
            data_error(t.source, "--row " + key + ": no such row (the file has " + std::to_string(t.rows.size()) + " data rows, 0-based)");
        return std::size_t(number);
    }
    std::vector<std::pair<std::string, std::string>> wanted;
    std::size_t start = 0;
    while (start <= key.size()) {
        const std::size_t end = std::min(key.find(',', start), key.size());
        const std::string pair = key.substr(start, end - start);
        const auto eq = pair.find('=');
        if (eq == std::string::npos || eq == 0) usage_error("--row: expected a row number or COLUMN=VALUE[,COLUMN=VALUE...], got '" + key + "'");
        wanted.emplace_back(trim(pair.substr(0, eq)), pair.substr(eq + 1));
        t.index(wanted.back().first);  // names a missing column
        start = end + 1;
    }
    std::vector<std::size_t> hits;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        bool all = true;
        for (const auto& [column, value] : wanted) all = all && same_value(t.text(r, column), value);
        if (all) hits.push_back(r);
    }
    if (hits.size() != 1)
        data_error(t.source, "--row " + key + ": " + std::to_string(hits.size()) + " rows match (need exactly one)");
    return hits.front();
}
}  // namespace

ParamsRow apply_params_row(const io::CsvTable& t, const std::string& key, const std::string& pc_column, ModelParams& p) {
    ParamsRow out;
    out.row = select_row(t, key);
    const std::size_t r = out.row;
    p.sizes.kind = parse_size_kind(trim(t.text(r, "distribution")));
    p.sizes.sigma = t.number(r, "sigma");
    if (p.sizes.single_size()) p.sizes.kind = SizeKind::mono;
    const double omega = t.number(r, "omega_tot_mean");
    if (!(omega > 0 && omega <= 4 * std::numbers::pi))
        data_error(t.source, "line " + std::to_string(t.line_of(r)) + ", column omega_tot_mean: expected a solid angle in (0, 4 pi] sr, got " + t.text(r, "omega_tot_mean"));
    p.omega_star = omega;
    out.p_c_column = !pc_column.empty() ? pc_column : t.has("p_c_model") ? "p_c_model" : "p_c";
    p.p_c = t.number(r, out.p_c_column);
    if (!(p.p_c >= 0 && p.p_c <= 1))
        data_error(t.source, "line " + std::to_string(t.line_of(r)) + ", column " + out.p_c_column + ": a probability in [0, 1] expected, got " + t.text(r, out.p_c_column));
    const std::string model = lower(trim(t.text(r, "ds_model")));
    const double scale = t.number(r, "ds_scale");
    if (model != "rayleigh" && model != "uniform")
        data_error(t.source, "line " + std::to_string(t.line_of(r)) + ", column ds_model: expected rayleigh or uniform, got '" + t.text(r, "ds_model") + "'");
    if (!(scale > 0) || !std::isfinite(scale))
        data_error(t.source, "line " + std::to_string(t.line_of(r)) + ", column ds_scale: expected a number > 0, got " + t.text(r, "ds_scale"));
    p.gap = model + ":" + io::format_double(scale);
    out.ad_text = trim(t.text(r, "ad"));
    double ad;
    // fitparams writes a non-adhesive case as Ad = 0; a table written by hand may say so in words.
    out.ad = io::parse_number(out.ad_text, ad) ? ad : lower(out.ad_text).rfind("non", 0) == 0 ? 0.0 : NAN;
    if (t.has("z_min")) {  // the z_min fitparams used for this row's p_c
        const double z = t.number(r, "z_min");
        if (!(z >= 0 && z == std::floor(z) && z <= 1000))
            data_error(t.source, "line " + std::to_string(t.line_of(r)) + ", column z_min: expected a whole number >= 0, got " + t.text(r, "z_min"));
        out.z_min = int(z);
        out.z_min_from_column = true;
    } else {
        out.z_min = (std::isfinite(out.ad) && out.ad > 0.48) ? 2 : 0;
    }
    p.z_min = out.z_min;
    return out;
}

void apply_measured_ingredients(const io::CsvTable& t, std::size_t r, ModelParams& p) {
    const std::string line = "line " + std::to_string(t.line_of(r)) + ", column ";
    for (const char* c : {"neighbour_bias", "z_min_measured", "p_c_measured"})
        if (!t.has(c)) data_error(t.source, std::string("no column ") + c + " (--measured needs the params.csv of this version's fitparams)");
    const double k = t.number(r, "neighbour_bias"), z = t.number(r, "z_min_measured"), pc = t.number(r, "p_c_measured");
    if (!(k >= 0) || !std::isfinite(k)) data_error(t.source, line + "neighbour_bias: expected a number >= 0, got " + t.text(r, "neighbour_bias"));
    if (!(z >= 0 && z == std::floor(z) && z <= 1000)) data_error(t.source, line + "z_min_measured: expected a whole number >= 0, got " + t.text(r, "z_min_measured"));
    if (!(pc >= 0 && pc <= 1)) data_error(t.source, line + "p_c_measured: a probability in [0, 1] expected, got " + t.text(r, "p_c_measured"));
    p.neighbour_bias = k;
    p.z_min = int(z);
    p.p_c = pc;
}

double parse_omega_star(const std::string& text) {
    const bool sr = text.size() > 2 && text.substr(text.size() - 2) == "sr";
    double v;
    if (!io::parse_number(sr ? text.substr(0, text.size() - 2) : text, v))
        usage_error("--omega-star: expected a number in units of pi (or with suffix sr), got '" + text + "'");
    return sr ? v : v * std::numbers::pi;
}

ModelParams resolve_model_params(const ModelChoices& c, io::Provenance& prov) {
    ModelParams p;
    if (!c.preset.empty()) apply_preset(c.preset, p);
    if (!c.params_file.empty() || !c.row_key.empty()) {
        if (c.params_file.empty() || c.row_key.empty()) usage_error("--params and --row go together");
        const io::CsvTable table = io::read_csv(c.params_file);
        prov.input(table);
        // p_c_measured is p_c read at z_min_measured: another column or z_min would unpair them.
        if (c.measured && !c.pc_column.empty()) usage_error("--measured takes p_c from the row's p_c_measured: drop --pc-column");
        if (c.measured && c.z_min && !c.p_c) usage_error("--measured with --z-min needs --pc too (p_c_measured belongs to z_min_measured)");
        if (c.measured && c.paper_values) usage_error("--measured and --paper-values are two different sets of ingredients: give one");
        if (c.paper_values && !c.preset.empty()) usage_error("--paper-values takes the preset of the row's Ad: drop --preset");
        if (c.paper_values && !c.pc_column.empty()) usage_error("--paper-values takes p_c from the preset: drop --pc-column");
        const ParamsRow row = apply_params_row(table, c.row_key, c.pc_column, p);
        prov.param("params_row", double(row.row));
        std::string ingredients = "fitted", z_min_source = row.z_min_from_column ? "column z_min" : "ad";
        if (c.measured) {
            apply_measured_ingredients(table, row.row, p);
            ingredients = "measured (neighbour_bias, z_min_measured, p_c_measured)";
            z_min_source = "column z_min_measured";
        }
        if (c.paper_values) {
            const Preset* preset = preset_for_ad(row.ad);
            if (!preset)
                data_error(table.source, "line " + std::to_string(table.line_of(row.row)) + ", column ad: the paper gives its model's values "
                           "at Ad = 12 and non-adhesive (0) only, not at '" + row.ad_text + "' (--paper-values)");
            apply_preset(*preset, p);
            const bool overridden = c.omega_star || c.p_c || c.z_min || c.gap;
            ingredients = std::string("the paper's values (preset ") + preset->name + ")" +
                          (overridden ? ", explicit options over them" : "");
            z_min_source = c.z_min ? "the option" : "the preset";
        }
        // The case this row is: compare matches a model run to its DEM case by it.
        if (std::isfinite(row.ad)) prov.param("case_ad", row.ad);
        prov.param("p_c_column", c.measured ? std::string("p_c_measured") : c.paper_values ? std::string("the preset") : row.p_c_column);
        prov.param("z_min_source", z_min_source);
        prov.param("ingredients", ingredients);
    } else if (c.measured || c.paper_values) {
        usage_error(std::string(c.measured ? "--measured takes its ingredients" : "--paper-values takes its case (sizes and Ad)") +
                    " from a --params row");
    }
    if (c.sigma) p.sizes.sigma = *c.sigma;
    // Every size distribution (uniform, bimodal, table:FILE too) through the one parser.
    if (c.distribution) io::set_size_distribution(p.sizes, *c.distribution, c.sigma.has_value());
    if (p.sizes.kind == SizeKind::table) prov.input(p.sizes.table_source, p.sizes.table_sha256, {});
    if (c.r_min) p.sizes.r_min = *c.r_min;
    if (c.r_max) p.sizes.r_max = *c.r_max;
    if (c.omega_star) p.omega_star = parse_omega_star(*c.omega_star);
    if (c.p_c) p.p_c = *c.p_c;
    if (c.z_min) p.z_min = *c.z_min;
    if (c.max_neighbours) p.max_neighbours = *c.max_neighbours;
    if (c.gap) p.gap = *c.gap;
    if (c.include_next) p.include_next = parse_include_next(*c.include_next);
    if (c.redistribute) p.redistribution = parse_redistribution(*c.redistribute);
    if (c.gap_scaling) p.gap_scaling = parse_gap_scaling(*c.gap_scaling);
    if (c.neighbour_bias) p.neighbour_bias = *c.neighbour_bias;
    return p;
}

}  // namespace sizetopo::model
