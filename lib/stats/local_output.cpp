// Writers of local.h5, profiles, particles and distribution CSVs.
#include "stats/local_output.hpp"
#include <algorithm>
#include <cmath>
#include <variant>
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/xdmf.hpp"

namespace sizetopo::stats {

namespace {
std::vector<std::int32_t> as_int32(const std::vector<std::uint8_t>& v) { return std::vector<std::int32_t>(v.begin(), v.end()); }
std::vector<std::string> profile_columns(const LocalStats& stats) {
    std::vector<std::string> cols{"r_over_r0", "r_lo", "r_hi", "count"};
    for (const auto* s : stats.statistics)
        if (!s->profile_key().empty()) { cols.push_back(s->profile_key() + "_mean"); cols.push_back(s->profile_key() + "_sem"); }
    return cols;
}
std::vector<std::string> particle_columns(const LocalStats& stats) {
    std::vector<std::string> cols;
    for (const auto* s : stats.statistics) cols.push_back(s->name());
    cols.push_back("included");
    return cols;
}
std::vector<std::string> filtered(const std::vector<std::string>& all, const ColumnFilter& f) {
    std::vector<std::string> out;
    for (const auto& c : all) if (f.keep(c)) out.push_back(c);
    return out;
}
}  // namespace

bool ColumnFilter::keep(const std::string& column) const {
    return names.empty() || std::find(names.begin(), names.end(), column) != names.end();
}

void check_columns(const ColumnFilter& columns, const LocalStats& stats) {
    const auto p = profile_columns(stats), q = particle_columns(stats);
    for (const auto& name : columns.names)
        if (std::find(p.begin(), p.end(), name) == p.end() && std::find(q.begin(), q.end(), name) == q.end()) {
            std::string known;
            for (const auto& c : q) known += (known.empty() ? "" : ",") + c;
            for (const auto& c : p) if (std::find(q.begin(), q.end(), c) == q.end()) known += "," + c;
            usage_error("--columns: unknown column '" + name + "' (known: " + known + ")");
        }
}

void write_local_h5(const CellComplex& cells, const LocalStats& stats, const io::ParameterSet& parameters,
                    const io::Provenance& provenance, const std::string& target) {
    io::H5Out out;
    out.group("/particles");
    out.write("/particles/position", cells.position, "m");
    out.write("/particles/radius", cells.radius, "m");
    out.write("/particles/cell_volume", cells.cell_volume, "m^3");
    std::vector<io::XdmfAttribute> xdmf{{"radius", "/particles/radius", 1, false}};
    for (const auto* s : stats.statistics) {
        const auto& v = stats.values.at(s->name());
        const std::string path = "/particles/" + s->name();
        if (s->name() == "id") {
            out.write(path, std::vector<std::int64_t>(v.begin(), v.end()));
        } else if (s->integer()) {
            out.write(path, std::vector<std::int32_t>(v.begin(), v.end()));
        } else {
            out.write(path, v, s->unit());
        }
        out.attr(path, "description", s->description());
        xdmf.push_back({s->name(), path, 1, s->integer()});
    }
    out.write("/particles/included", as_int32(stats.bulk.included));
    out.attr("/particles/included", "description", "1 if the particle is in the bulk selection (see /bulk)");
    xdmf.push_back({"included", "/particles/included", 1, true});

    out.group("/pairs");
    out.write("/pairs/offsets", cells.offsets);
    out.write("/pairs/neighbours", cells.neighbours);
    out.write("/pairs/ds_over_r0", stats.pairs.ds_over_r0);
    out.write("/pairs/omega", stats.pairs.omega, "sr");
    out.write("/pairs/in_contact", as_int32(stats.pairs.in_contact));
    out.write("/pairs/contact_geometric", as_int32(stats.pairs.contact_geometric));
    if (cells.has_dem_contacts) out.write("/pairs/contact_dem", as_int32(stats.pairs.contact_dem));
    out.write("/pairs/counted", as_int32(stats.pairs.counted));

    const BulkSelection& b = stats.bulk;
    out.group("/bulk");
    out.write_table("/bulk/raw_height", b.raw_height, std::size_t(b.nx), "m");
    out.write_table("/bulk/surface_height", b.surface_height, std::size_t(b.nx), "m");
    out.attr("/bulk", "rule", "included = status 0 (interior) and z - floor_z >= margin and surface_height(column) - z >= margin; "
                              "surface_height = median over (2w+1)^2 columns of the highest sphere top per column");
    out.attr("/bulk", "floor_z", b.floor_z);
    out.attr("/bulk", "margin", b.margin);
    out.attr("/bulk", "nx", std::int64_t(b.nx));
    out.attr("/bulk", "ny", std::int64_t(b.ny));
    out.attr("/bulk", "cell_x", b.cell_x);
    out.attr("/bulk", "cell_y", b.cell_y);
    out.attr("/bulk", "origin_x", b.origin_x);
    out.attr("/bulk", "origin_y", b.origin_y);
    out.attr("/bulk", "n_included", std::int64_t(b.n_included));
    out.attr("/bulk", "excluded_status", std::int64_t(b.excluded_status));
    out.attr("/bulk", "excluded_floor", std::int64_t(b.excluded_floor));
    out.attr("/bulk", "excluded_top", std::int64_t(b.excluded_top));

    out.group("/summary");
    for (const auto& [key, value] : summary_metadata(stats)) {
        double v;
        if (io::parse_number(value, v)) out.attr("/summary", key, v); else out.attr("/summary", key, value);
    }
    parameters.write(out, "/parameters");
    provenance.write(out);
    out.commit(target);
    if (target != "-") io::write_xdmf_sidecar(target, cells.size(), "/particles/position", xdmf);
}

std::vector<std::pair<std::string, std::string>> summary_metadata(const LocalStats& s) {
    return {{"n_particles", std::to_string(s.bulk.included.size())},
            {"n_bulk", std::to_string(s.bulk.n_included)},
            {"global_phi", io::format_double(s.global_phi)},
            {"mean_phi_local", io::format_double(s.mean_phi_local)},
            {"mean_z", io::format_double(s.mean_z)},
            {"mean_z_geometric", io::format_double(s.mean_z_geometric)},
            {"mean_z_dem", io::format_double(s.mean_z_dem)},
            {"mean_nb", io::format_double(s.mean_nb)},
            {"mean_omega_tot", io::format_double(s.mean_omega_tot)}};
}

io::CsvWriter profiles_csv(const LocalStats& stats, int bins, BinMode mode, const ColumnFilter& columns) {
    std::vector<const ParticleStatistic*> profiled;
    std::vector<std::vector<double>> quantities;
    for (const auto* s : stats.statistics)
        if (!s->profile_key().empty()) { profiled.push_back(s); quantities.push_back(stats.bulk_values(s->name())); }
    const auto r = stats.bulk_values("r_over_r0");
    const auto table = bin_profiles(r, quantities, bins, mode);
    const auto all = profile_columns(stats);
    io::CsvWriter csv(filtered(all, columns));
    for (const auto& bin : table) {
        std::vector<double> row{bin.r_centre, bin.r_lo, bin.r_hi, double(bin.count)};
        for (std::size_t q = 0; q < profiled.size(); ++q) { row.push_back(bin.mean[q]); row.push_back(bin.sem[q]); }
        std::vector<double> kept;
        for (std::size_t c = 0; c < all.size(); ++c) if (columns.keep(all[c])) kept.push_back(row[c]);
        csv.row(kept);
    }
    return csv;
}

io::CsvWriter particles_csv(const LocalStats& stats, const ColumnFilter& columns) {
    const auto all = particle_columns(stats);
    io::CsvWriter csv(filtered(all, columns));
    std::vector<const std::vector<double>*> source;
    for (const auto* s : stats.statistics) source.push_back(&stats.values.at(s->name()));
    for (std::size_t i = 0; i < stats.bulk.included.size(); ++i) {
        std::vector<double> row;
        for (std::size_t c = 0; c < source.size(); ++c) if (columns.keep(all[c])) row.push_back((*source[c])[i]);
        if (columns.keep("included")) row.push_back(stats.bulk.included[i]);
        csv.row(row);
    }
    return csv;
}

std::vector<std::pair<std::string, io::CsvWriter>> distribution_csvs(const LocalStats& stats, int bins) {
    std::vector<std::pair<std::string, io::CsvWriter>> out;
    const auto add = [&](const std::string& stem, const std::vector<double>& values, bool integer) {
        io::CsvWriter csv({"lo", "hi", "value", "count", "pdf", "cdf"});
        csv.meta("quantity", stem);
        csv.meta("n_values", std::to_string(values.size()));
        if (!values.empty())
            for (const auto& b : histogram(values, bins, integer)) csv.row({b.lo, b.hi, b.centre, double(b.count), b.pdf, b.cdf});
        out.emplace_back(stem, std::move(csv));
    };
    for (const char* name : {"phi_local", "n_neighbours", "z_local", "omega_tot"}) {
        const ParticleStatistic* s = find_statistic(name);
        add(name, stats.bulk_values(name), s && s->integer());
    }
    add("ds_over_r0", stats.bulk_gaps, false);
    if (!out.empty()) out.back().second.meta("note", "non-contacting neighbours of bulk particles with d_s > 0: the contact peak at 0 removed");
    return out;
}

LocalRecord local_record(const io::Packing& packing, const io::Tessellation& tess, const CellComplex& cells,
                         const CellInputInfo& input, const LocalStatsOptions& opt, const LocalStats& result,
                         const ProfileBinning& binning) {
    io::ParameterSet own;  // this tool's effective settings
    own.set("r0", cells.r0);
    own.set("r0_source", input.r0_source);
    own.set("contact", opt.pairs.contact);
    own.set("contact_tolerance", opt.pairs.contact_tolerance);
    own.set("area_threshold", opt.pairs.area_threshold);
    own.set("tess_area_threshold", input.tess_area_threshold);
    own.set("tess_method", input.tess_method);
    own.set("margin_over_r0", opt.bulk.margin_over_r0);
    own.set("surface_cell_over_r0", opt.bulk.surface_cell_over_r0);
    own.set("surface_median", double(opt.bulk.median_radius));
    own.set("floor_z", result.bulk.floor_z);
    own.set("bins", double(binning.bins));
    own.set("bin_mode", binning.mode);
    LocalRecord r;
    r.parameters = packing.parameters;  // the packing's (ad, sigma, distribution, seed, ...), then ours
    for (const auto& [name, value] : own.items()) {
        if (std::holds_alternative<double>(value)) {
            r.parameters.set(name, std::get<double>(value));
            r.provenance.param(name, io::format_double(std::get<double>(value)));
        } else {
            r.parameters.set(name, std::get<std::string>(value));
            r.provenance.param(name, std::get<std::string>(value));
        }
    }
    r.provenance.input(packing.source, packing.sha256, packing.provenance);
    r.provenance.input(tess.source, tess.sha256, tess.provenance);
    r.csv_header = r.provenance.csv_metadata();
    // at_rest: deposit's flag, carried forward (local.h5 has it in /parameters with the packing's).
    if (const std::string rest = io::recorded_parameter(packing.parameters, packing.provenance, "at_rest"); !rest.empty())
        r.parameters.set("at_rest", rest);
    for (const char* key : {"ad", "sigma", "distribution", "seed", "r0", "contact", "margin_over_r0", "area_threshold", "at_rest"})
        if (!r.parameters.as_text(key).empty()) r.csv_header.emplace_back(key, r.parameters.as_text(key));
    for (const auto& kv : summary_metadata(result)) r.csv_header.push_back(kv);
    return r;
}

}  // namespace sizetopo::stats
