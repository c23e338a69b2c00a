// Writers of mc.h5 and of the profiles and summary CSVs of granocentric-mc (docs/granocentric-mc.md).
#include "model/mc_output.hpp"
#include <cmath>
#include <numbers>
#include "io/h5.hpp"
#include "io/parameter_set.hpp"
#include "io/size_table.hpp"

namespace sizetopo::model {

namespace {
constexpr double pi = std::numbers::pi;
using io::format_double;

io::ParameterSet parameter_set(const ModelParams& p, const RunSettings& s) {
    io::ParameterSet ps;
    ps.set("distribution", to_string(p.sizes.kind));
    ps.set("sigma", p.sizes.sigma);
    ps.set("r_min", p.sizes.r_min);
    ps.set("r_max", p.sizes.r_max);
    io::record_size_extras(p.sizes, ps);
    ps.set("omega_star_sr", p.omega_star);
    ps.set("omega_star_over_pi", p.omega_star / pi);
    ps.set("p_c", p.p_c);
    ps.set("z_min", double(p.z_min));
    ps.set("gap", p.gap);
    ps.set("gap_scaling", to_string(p.gap_scaling));
    ps.set("max_neighbours", double(p.max_neighbours));
    ps.set("include_next", to_string(p.include_next));
    ps.set("redistribute", to_string(p.redistribution));
    ps.set("neighbour_bias", p.neighbour_bias);
    ps.set("flagged", to_string(s.flagged));
    ps.set("cells", double(s.cells));
    ps.set("seed", double(s.seed));
    ps.set("block_cells", double(s.block_cells));
    ps.set("bins", double(s.binning.bins));
    ps.set("r_range_lo", s.binning.lo);
    ps.set("r_range_hi", s.binning.hi);
    ps.set("length_unit", "r_p0");
    return ps;
}

std::vector<std::pair<std::string, std::string>> summary_fields(const McStatistics& s) {
    return {{"n_cells", std::to_string(s.cells)},
            {"nb_mean", format_double(s.nb.mean())},
            {"nb_sem", format_double(s.nb.sem())},
            {"z_mean", format_double(s.z.mean())},
            {"z_sem", format_double(s.z.sem())},
            {"phi_local_mean", format_double(s.phi.mean())},
            {"phi_local_sem", format_double(s.phi.sem())},
            {"phi_global", format_double(s.phi_global())},
            {"omega_tot_mean_over_pi", format_double(s.omega_tot.mean() / pi)},
            {"flagged_fraction", format_double(s.flagged_fraction())},
            {"saturated_fraction", format_double(s.cells ? double(s.saturated) / double(s.cells) : 0.0)},
            {"nb_slope", format_double(s.nb_vs_r.slope())},
            {"nb_intercept", format_double(s.nb_vs_r.intercept())},
            {"v_c_max_share", format_double(s.max_cell_share())}};
}

void write_binned(io::H5Out& out, const std::string& group, const BinnedHistogram& h, const std::string& unit,
                  const std::string& what) {
    std::vector<double> edges, density;
    std::vector<std::int64_t> counts;
    const double total = double(h.total());
    for (std::size_t i = 0; i <= h.counts.size(); ++i) edges.push_back(h.edge(i));
    for (std::size_t i = 0; i < h.counts.size(); ++i) {
        counts.push_back(std::int64_t(h.counts[i]));
        density.push_back(total > 0 ? double(h.counts[i]) / (total * (edges[i + 1] - edges[i])) : 0.0);
    }
    out.group(group);
    out.write(group + "/edges", edges, unit);
    out.write(group + "/count", counts);
    out.write(group + "/density", density, unit.empty() ? "" : "1/(" + unit + ")");
    out.attr(group, "quantity", what);
    out.attr(group, "underflow", std::int64_t(h.underflow));
    out.attr(group, "overflow", std::int64_t(h.overflow));
    out.attr(group, "binning", h.log10 ? "equal width in log10" : "equal width");
}

void write_counts(io::H5Out& out, const std::string& group, const CountHistogram& h, const std::string& what) {
    std::vector<std::int64_t> value, counts;
    std::vector<double> probability;
    const double total = double(h.total());
    for (std::size_t k = 0; k < h.counts.size(); ++k) {
        value.push_back(std::int64_t(k));
        counts.push_back(std::int64_t(h.counts[k]));
        probability.push_back(total > 0 ? double(h.counts[k]) / total : 0.0);
    }
    out.group(group);
    out.write(group + "/value", value);
    out.write(group + "/count", counts);
    out.write(group + "/probability", probability);
    out.attr(group, "quantity", what);
}
}  // namespace

void record_parameters(io::Provenance& prov, const ModelParams& p, const RunSettings& s) {
    const io::ParameterSet ps = parameter_set(p, s);
    for (const auto& [name, value] : ps.items()) {
        if (const double* d = std::get_if<double>(&value)) prov.param(name, *d);
        else prov.param(name, std::get<std::string>(value));
    }
}

io::CsvWriter profiles_csv(const McStatistics& s, const io::Provenance& prov) {
    io::CsvWriter csv({"r_over_r0", "count", "phi_mean", "phi_sem", "z_mean", "z_sem", "nb_mean", "nb_sem",
                       "omega_tot_mean", "omega_tot_sem", "flagged_fraction"});
    csv.meta(prov.csv_metadata());
    csv.meta("units", "r_over_r0=r/r_p0 omega_tot=sr");
    for (const auto& [k, v] : summary_fields(s)) csv.meta(k, v);
    for (int i = 0; i < s.binning.bins; ++i) {
        const ProfileBin& b = s.profile[std::size_t(i)];
        auto mean = [](const Moments& m) { return m.n > 0 ? m.mean() : NAN; };
        auto sem = [](const Moments& m) { return m.n > 1 ? m.sem() : NAN; };
        csv.row({format_double(s.binning.centre(i)), std::to_string(b.count), format_double(mean(b.phi)), format_double(sem(b.phi)),
                 format_double(mean(b.z)), format_double(sem(b.z)), format_double(mean(b.nb)), format_double(sem(b.nb)),
                 format_double(mean(b.omega_tot)), format_double(sem(b.omega_tot)),
                 format_double(b.count ? double(b.flagged) / double(b.count) : NAN)});
    }
    return csv;
}

io::CsvWriter summary_csv(const McStatistics& s, const io::Provenance& prov) {
    const auto fields = summary_fields(s);
    std::vector<std::string> columns, values;
    for (const auto& [k, v] : fields) { columns.push_back(k); values.push_back(v); }
    io::CsvWriter csv(columns);
    csv.meta(prov.csv_metadata());
    csv.row(values);
    return csv;
}

void write_mc_h5(const std::string& target, const ModelParams& p, const RunSettings& settings, const RunResult& r,
                 const io::Provenance& prov) {
    const McStatistics& s = r.stats;
    io::H5Out out;
    parameter_set(p, settings).write(out, "/parameters");
    prov.write(out);
    out.group("/summary");
    for (const auto& [k, v] : summary_fields(s)) {
        double x;
        if (io::parse_number(v, x)) out.attr("/summary", k, x);
    }
    out.attr("/summary", "flagged_cells", std::int64_t(s.flagged));
    out.attr("/summary", "saturated_cells", std::int64_t(s.saturated));
    out.attr("/summary", "phi_local_sd", s.phi.sd());
    out.attr("/summary", "nb_sd", s.nb.sd());
    out.attr("/summary", "z_sd", s.z.sd());
    out.attr("/summary", "v_c_mean", s.v_c.mean());
    out.attr("/summary", "r_c_mean", s.r_c.mean());
    out.attr("/summary", "seconds", r.seconds);
    write_counts(out, "/pdf/n_b", s.nb_pdf, "neighbour number");
    write_counts(out, "/pdf/z", s.z_pdf, "contact number");
    write_binned(out, "/pdf/phi_local", s.phi_pdf, "", "local packing fraction");
    BinnedHistogram omega = s.omega_pdf;  // stored in sr
    omega.lo *= pi;
    omega.hi *= pi;
    write_binned(out, "/pdf/omega_tot", omega, "sr", "total solid angle of the neighbours");
    write_binned(out, "/pdf/v_c", s.v_c_pdf, "r_p0^3", "cell volume");

    std::vector<double> centre, phi_mean, phi_sem, z_mean, z_sem, nb_mean, nb_sem, om_mean, om_sem;
    std::vector<std::int64_t> count, flagged;
    for (int i = 0; i < s.binning.bins; ++i) {
        const ProfileBin& b = s.profile[std::size_t(i)];
        centre.push_back(s.binning.centre(i));
        count.push_back(std::int64_t(b.count));
        flagged.push_back(std::int64_t(b.flagged));
        phi_mean.push_back(b.phi.n ? b.phi.mean() : NAN); phi_sem.push_back(b.phi.n > 1 ? b.phi.sem() : NAN);
        z_mean.push_back(b.z.n ? b.z.mean() : NAN); z_sem.push_back(b.z.n > 1 ? b.z.sem() : NAN);
        nb_mean.push_back(b.nb.n ? b.nb.mean() : NAN); nb_sem.push_back(b.nb.n > 1 ? b.nb.sem() : NAN);
        om_mean.push_back(b.omega_tot.n ? b.omega_tot.mean() : NAN); om_sem.push_back(b.omega_tot.n > 1 ? b.omega_tot.sem() : NAN);
    }
    out.group("/profiles");
    out.write("/profiles/r_over_r0", centre);
    out.write("/profiles/count", count);
    out.write("/profiles/flagged", flagged);
    out.write("/profiles/phi_mean", phi_mean); out.write("/profiles/phi_sem", phi_sem);
    out.write("/profiles/z_mean", z_mean); out.write("/profiles/z_sem", z_sem);
    out.write("/profiles/nb_mean", nb_mean); out.write("/profiles/nb_sem", nb_sem);
    out.write("/profiles/omega_tot_mean", om_mean, "sr"); out.write("/profiles/omega_tot_sem", om_sem, "sr");

    if (settings.keep_cells) {
        std::vector<double> r_c, phi, v_c, om;
        std::vector<std::int32_t> n_b, z, valid, saturated;
        for (const Cell& c : r.cells) {
            r_c.push_back(c.r_c); phi.push_back(c.phi_local); v_c.push_back(c.v_c); om.push_back(c.omega_tot);
            n_b.push_back(c.n_b); z.push_back(c.z); valid.push_back(c.valid); saturated.push_back(c.saturated);
        }
        out.group("/cells");
        out.write("/cells/r_over_r0", r_c);
        out.write("/cells/n_b", n_b);
        out.write("/cells/z", z);
        out.write("/cells/phi_local", phi);
        out.write("/cells/v_c", v_c, "r_p0^3");
        out.write("/cells/omega_tot", om, "sr");
        out.write("/cells/valid", valid);
        out.write("/cells/saturated", saturated);
    }
    out.commit(target);
}

}  // namespace sizetopo::model
