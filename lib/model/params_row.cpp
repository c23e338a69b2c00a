// Reads the model parameters from a params.csv row.
#include "model/params_row.hpp"
#include <algorithm>
#include <cmath>
#include <numbers>
#include "core/error.hpp"
#include "io/provenance.hpp"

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
        data_error(t.source, "column omega_tot_mean, row " + std::to_string(r + 1) + ": expected a solid angle in (0, 4 pi] sr, got " + t.text(r, "omega_tot_mean"));
    p.omega_star = omega;
    out.p_c_column = !pc_column.empty() ? pc_column : t.has("p_c_model") ? "p_c_model" : "p_c";
    p.p_c = t.number(r, out.p_c_column);
    if (!(p.p_c >= 0 && p.p_c <= 1))
        data_error(t.source, "column " + out.p_c_column + ", row " + std::to_string(r + 1) + ": a probability in [0, 1] expected, got " + t.text(r, out.p_c_column));
    const std::string model = lower(trim(t.text(r, "ds_model")));
    const double scale = t.number(r, "ds_scale");
    if (model != "rayleigh" && model != "uniform")
        data_error(t.source, "column ds_model, row " + std::to_string(r + 1) + ": expected rayleigh or uniform, got '" + t.text(r, "ds_model") + "'");
    if (!(scale > 0) || !std::isfinite(scale))
        data_error(t.source, "column ds_scale, row " + std::to_string(r + 1) + ": expected a number > 0, got " + t.text(r, "ds_scale"));
    p.gap = model + ":" + io::format_double(scale);
    out.ad_text = trim(t.text(r, "ad"));
    double ad;
    out.ad = io::parse_number(out.ad_text, ad) ? ad : NAN;
    if (t.has("z_min")) {  // the z_min fitparams used for this row's p_c
        const double z = t.number(r, "z_min");
        if (!(z >= 0 && z == std::floor(z) && z <= 1000))
            data_error(t.source, "column z_min, row " + std::to_string(r + 1) + ": expected a whole number >= 0, got " + t.text(r, "z_min"));
        out.z_min = int(z);
        out.z_min_from_column = true;
    } else {
        out.z_min = (std::isfinite(out.ad) && out.ad > 0.48) ? 2 : 0;
    }
    p.z_min = out.z_min;
    return out;
}

}  // namespace sizetopo::model
