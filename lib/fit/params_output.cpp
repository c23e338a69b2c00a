// params.csv and laws.csv writers, and the law fits over groups.
#include "fit/params_output.hpp"
#include "fit/pooled_scatter.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include "core/error.hpp"
#include "io/provenance.hpp"

namespace sizetopo::fit {

namespace {
constexpr double pi = 3.14159265358979323846;
std::string num(double v) { return io::format_double(v); }
}  // namespace

io::CsvWriter params_csv(const std::vector<GroupParams>& groups, const std::vector<std::string>& extra_columns,
                         const std::vector<std::vector<std::string>>& extra_values) {
    std::vector<std::string> cols = extra_columns;
    for (const char* c : {"ad", "sigma", "distribution", "n_runs", "n_particles", "omega_tot_mean", "omega_tot_sem", "p_c",
                          "ds_model", "ds_scale", "omega_tot_over_pi", "omega_tot_sem_particles", "omega_tot_sem_runs",
                          "sem_kind", "z_mean", "nb_mean", "z_min", "p_c_pooled", "p_c_bernoulli", "p_c_sem", "ds_n",
                          "ds_confidence", "neighbour_bias", "z_min_measured", "p_c_measured", "p_c_sem_runs",
                          "omega_tot_sem_pooled", "p_c_sem_pooled", "sem_pooled_dof"})
        cols.push_back(c);
    for (const auto& law : distribution_laws())
        for (const std::string& suffix : {law->parameter_name(), std::string("lo"), std::string("hi"), std::string("ks"), std::string("ks_p")})
            cols.push_back("ds_" + law->name() + "_" + suffix);
    io::CsvWriter csv(cols);
    for (std::size_t r = 0; r < groups.size(); ++r) {
        const GroupParams& g = groups[r];
        std::vector<std::string> row = r < extra_values.size() ? extra_values[r] : std::vector<std::string>{};
        for (const std::string& v :
             {format_number(g.ad), format_number(g.sigma), g.distribution, std::to_string(g.n_runs), std::to_string(g.n_particles),
              num(g.omega_tot_mean), num(g.omega_tot_sem), num(g.p_c), g.ds_model, num(g.ds_scale), num(g.omega_tot_mean / pi),
              num(g.omega_tot_sem_particles), num(g.omega_tot_sem_runs), g.sem_kind, num(g.z_mean), num(g.nb_mean),
              std::to_string(g.z_min), num(g.p_c_pooled), num(g.p_c_bernoulli), num(g.p_c_sem),
              std::to_string(g.ds_fits.empty() ? 0 : g.ds_fits.front().n), num(g.ds_fits.empty() ? 0 : g.ds_fits.front().confidence),
              num(g.neighbour_bias), std::to_string(g.z_min_measured), num(g.p_c_measured), num(g.p_c_sem_runs),
              num(g.omega_tot_sem_pooled), num(g.p_c_sem_pooled), num(g.sem_pooled_dof)})
            row.push_back(v);
        for (const auto& f : g.ds_fits)
            for (double v : {f.parameter, f.ci_low, f.ci_high, f.ks_distance, f.ks_pvalue}) row.push_back(num(v));
        csv.row(row);
    }
    return csv;
}

io::CsvWriter gap_histogram_csv(const GroupParams& g, double width) {
    if (!(width > 0)) internal_error("gap_histogram_csv: bin width must be positive");
    double top = 0;
    for (double v : g.gaps) top = std::max(top, v);
    const std::size_t bins = std::max<std::size_t>(1, std::size_t(std::ceil(top / width)));
    std::vector<double> count(bins, 0.0);
    for (double v : g.gaps) count[std::min(bins - 1, std::size_t(v / width))] += 1;
    io::CsvWriter csv({"lo", "hi", "count", "pdf"});
    csv.meta("quantity", "ds_over_r0");
    csv.meta("group", g.key());
    csv.meta("gaps", std::to_string(g.gaps.size()));
    for (std::size_t k = 0; k < bins; ++k)
        csv.row(std::vector<double>{double(k) * width, double(k + 1) * width, count[k], count[k] / (width * double(g.gaps.size()))});
    return csv;
}

std::pair<double, double> physical_bounds(const std::string& quantity) {
    // Omega_tot: the solid angle the neighbours subtend, at most the whole sphere 4 pi (paper Eq. 4);
    // p_c: a probability.
    if (quantity == "omega_tot") return {0.0, 4 * pi};
    if (quantity == "p_c") return {0.0, 1.0};
    internal_error("physical_bounds: unknown quantity " + quantity);
}

void check_group_bounds(const GroupParams& g, const std::string& where) {
    const auto [olo, ohi] = physical_bounds("omega_tot");
    if (!(g.omega_tot_mean > olo && g.omega_tot_mean <= ohi * (1 + 1e-12)))
        data_error(where, "omega_tot_mean = " + num(g.omega_tot_mean) + " sr is outside (0, 4 pi]");
    const auto [plo, phi] = physical_bounds("p_c");
    for (const auto& [name, v] : {std::pair{"p_c", g.p_c}, std::pair{"p_c_pooled", g.p_c_pooled}})
        if (!(v >= plo && v <= phi)) data_error(where, std::string(name) + " = " + num(v) + " is outside [0, 1]");
}

std::vector<LawRow> fit_laws(const std::vector<GroupParams>& groups, const LawOptions& options) {
    // Subsets: all groups, then each (sigma, distribution).
    std::map<std::string, std::vector<const GroupParams*>> subsets;
    for (const auto& g : groups) {
        if (g.ad == 0 && !options.include_nonadhesive) continue;
        subsets["all"].push_back(&g);
        subsets["sigma=" + format_number(g.sigma) + ",distribution=" + g.distribution].push_back(&g);
    }
    std::vector<LawRow> out;
    for (auto& [subset, members] : subsets) {
        std::set<double> distinct;
        for (const auto* g : members) distinct.insert(g->ad);
        if (subset != "all" && distinct.size() < 3) continue;
        for (const std::string quantity : {"omega_tot", "p_c"})
            for (const auto& form : law_forms()) {
                std::vector<double> x, y, s, ad;
                for (const auto* g : members) {
                    const double a = g->ad == 0 ? options.nonadhesive_ad : g->ad;
                    ad.push_back(a);
                    x.push_back(form->abscissa(a));
                    y.push_back(quantity == "omega_tot" ? g->omega_tot_mean : g->p_c);
                    const bool omega = quantity == "omega_tot";
                    s.push_back(!options.weighted ? 1.0
                                                  : weight_se(omega ? g->omega_tot_sem_pooled : g->p_c_sem_pooled,
                                                              omega ? g->omega_tot_sem : g->p_c_sem));
                }
                LawFitOptions fit_options;
                fit_options.absolute_sigma = options.absolute_sigma && options.weighted;
                LawRow row;
                row.quantity = quantity;
                row.subset = subset;
                row.form = form.get();
                row.fit = fit_exponential_law(x, y, s, fit_options, "laws: " + quantity + "(Ad) over " + subset + " groups");
                row.fit.form = form->name();
                row.ad = ad;
                // Bounds over the fitted range only (the law is not drawn or used outside it).
                const auto [lo, hi] = physical_bounds(quantity);
                const double x0 = *std::min_element(x.begin(), x.end()), x1 = *std::max_element(x.begin(), x.end());
                for (int k = 0; k <= 200; ++k) {
                    const double v = row.fit.evaluate(x0 + (x1 - x0) * k / 200.0);
                    const bool ok = quantity == "omega_tot" ? v > lo && v <= hi : v >= lo && v <= hi;
                    if (!ok) { row.in_bounds = false; break; }
                }
                out.push_back(std::move(row));
            }
    }
    if (out.empty()) data_error("laws", "no groups to fit");
    return out;
}

io::CsvWriter laws_csv(const std::vector<LawRow>& laws) {
    io::CsvWriter csv({"quantity", "subset", "form", "formula", "a", "a_err", "b", "b_err", "c", "c_err", "n_points", "dof",
                       "chi2", "chi2_red", "rms_residual", "uncertainty", "residuals", "ad_min", "ad_max", "in_bounds"});
    for (const auto& l : laws) {
        const auto& f = l.fit;
        std::string residuals;
        for (std::size_t i = 0; i < f.residuals.size(); ++i)
            residuals += (i ? ";" : "") + format_number(l.ad[i]) + ":" + num(f.residuals[i]);
        csv.row({l.quantity, l.subset, l.form->name(), l.form->formula(), num(f.coefficients[0]), num(f.uncertainties[0]),
                 num(f.coefficients[1]), num(f.uncertainties[1]), num(f.coefficients[2]), num(f.uncertainties[2]),
                 std::to_string(f.residuals.size()), std::to_string(f.dof), num(f.chi_square),
                 f.dof > 0 ? num(f.chi_square / f.dof) : "nan", num(f.rms_residual()),
                 f.dof == 0 ? "none_dof0_interpolation" : f.scaled_by_chi_square ? "scaled_by_chi2_red" : "absolute", residuals,
                 format_number(*std::min_element(l.ad.begin(), l.ad.end())), format_number(*std::max_element(l.ad.begin(), l.ad.end())),
                 l.in_bounds ? "yes" : "no"});
    }
    return csv;
}

}  // namespace sizetopo::fit
