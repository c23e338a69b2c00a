// The comparison of DEM and model, its figures and its report.
#include "compare/study.hpp"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>
#include "compare/figure.hpp"
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "render/packing_render.hpp"

namespace sizetopo::compare {

Profile size_profile(const std::vector<double>& r, const std::vector<double>& q, double width) {
    Profile p;
    if (r.empty()) return p;
    std::map<long, std::vector<double>> bins;
    for (size_t i = 0; i < r.size(); ++i)
        if (std::isfinite(q[i])) bins[long(std::floor(r[i] / width))].push_back(q[i]);
    for (auto& [b, v] : bins) {
        double s = 0, s2 = 0;
        for (double x : v) { s += x; s2 += x * x; }
        const double n = double(v.size()), mean = s / n;
        const double var = n > 1 ? std::max(0.0, (s2 - n * mean * mean) / (n - 1)) : NAN;
        p.r.push_back((b + 0.5) * width);
        p.count.push_back(n);
        p.mean.push_back(mean);
        p.sem.push_back(n > 1 ? std::sqrt(var / n) : NAN);
    }
    return p;
}

std::vector<double> interpolate(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& at) {
    std::vector<double> out(at.size(), NAN);
    for (size_t k = 0; k < at.size(); ++k) {
        const auto it = std::lower_bound(x.begin(), x.end(), at[k]);
        if (it == x.end()) continue;
        const size_t j = size_t(it - x.begin());
        if (x[j] == at[k]) { out[k] = y[j]; continue; }
        if (j == 0) continue;
        const double t = (at[k] - x[j - 1]) / (x[j] - x[j - 1]);
        out[k] = y[j - 1] + t * (y[j] - y[j - 1]);
    }
    return out;
}

namespace {
double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / double(v.size());
}
// Global packing fraction sum V_p / sum V_c of the pooled bulk (V_c = V_p / phi_local).
double phi_global(const DemCase& d) {
    double vp = 0, vc = 0;
    for (size_t i = 0; i < d.r.size(); ++i) {
        if (!(d.phi[i] > 0)) continue;
        const double v = d.r[i] * d.r[i] * d.r[i];
        vp += v;
        vc += v / d.phi[i];
    }
    return vp / vc;
}
}  // namespace

Agreement agree(const DemCase& dem, const ModelCase& model, double bin_width) {
    Agreement a;
    a.key = dem.key;
    a.model_source = model.source;
    a.distribution_matches = model.key.distribution == dem.key.distribution && model.key.sigma == dem.key.sigma;
    a.n_runs = int(dem.sources.size());
    a.n_particles = dem.r.size();
    const auto phi = PiecewiseCdf::from_samples(dem.phi), nb = PiecewiseCdf::from_samples(dem.nb), z = PiecewiseCdf::from_samples(dem.z);
    a.ks_phi = ks_distance(phi, model.phi);
    a.w1_phi = wasserstein1(phi, model.phi);
    a.ks_nb = ks_distance(nb, model.nb);
    a.w1_nb = wasserstein1(nb, model.nb);
    a.ks_z = ks_distance(z, model.z);
    a.w1_z = wasserstein1(z, model.z);
    const Profile pp = size_profile(dem.r, dem.phi, bin_width), pz = size_profile(dem.r, dem.z, bin_width), pn = size_profile(dem.r, dem.nb, bin_width);
    const ProfileError ep = profile_error(pp.mean, pp.sem, interpolate(model.profile_r, model.profile_phi, pp.r));
    a.profile_phi = ep.rms_z;
    a.profile_bins = ep.bins;
    a.profile_z = profile_error(pz.mean, pz.sem, interpolate(model.profile_r, model.profile_z, pz.r)).rms_z;
    a.profile_nb = profile_error(pn.mean, pn.sem, interpolate(model.profile_r, model.profile_nb, pn.r)).rms_z;
    a.phi_global_dem = phi_global(dem);
    a.phi_global_model = model.phi_global;
    a.z_mean_dem = mean_of(dem.z);
    a.z_mean_model = model.z_mean;
    a.nb_mean_dem = mean_of(dem.nb);
    a.nb_mean_model = model.nb_mean;
    return a;
}

namespace {
// The model run for a DEM case, or nullptr; warns when the match is not exact.
const ModelCase* match(const DemCase& d, const std::vector<ModelCase>& models) {
    for (auto& m : models) if (m.ad_known && m.key == d.key) return &m;
    std::vector<const ModelCase*> same_sizes, same_ad;
    for (auto& m : models) {
        if (!m.ad_known && m.key.distribution == d.key.distribution && m.key.sigma == d.key.sigma) same_sizes.push_back(&m);
        if (m.ad_known && m.key.ad == d.key.ad) same_ad.push_back(&m);
    }
    if (same_sizes.size() == 1) return same_sizes[0];
    const ModelCase* m = same_ad.size() == 1 ? same_ad[0] : models.size() == 1 ? &models[0] : nullptr;
    if (m) std::cerr << "compare: warning: DEM case " << d.key.legend() << " compared with model " << m->source << " run for "
                     << m->key.legend() << " (labelled in the table)\n";
    return m;
}

std::string fmt(double v) { return io::format_double(v); }
std::string short_fmt(double v) {
    if (!std::isfinite(v)) return "–";
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

double plot_ad(double ad) { return ad > 0 ? ad : 1e-5; }  // the paper's placement of the non-adhesive case

// --- figures ------------------------------------------------------------------------------------
void profile_figure(const std::vector<DemCase>& dem, const std::vector<const ModelCase*>& models, double width,
                    const std::string& base, const std::string& ylabel, std::vector<double> DemCase::*field,
                    std::vector<double> ModelCase::*model_field, std::vector<std::string>& made) {
    Figure f;
    f.xlabel = "r = r_p / r_{p0}";
    f.ylabel = ylabel;
    for (size_t i = 0; i < dem.size(); ++i) {
        const Profile p = size_profile(dem[i].r, dem[i].*field, width);
        f.series.push_back(Series::of(dem[i].key.legend() + " DEM", SeriesStyle::errorbars, p.r, p.mean, p.sem));
        if (models[i]) {
            Series s = Series::of(dem[i].key.legend() + " model", SeriesStyle::lines, models[i]->profile_r, models[i]->*model_field);
            f.series.push_back(s);
        }
    }
    if (render(f, base)) made.push_back(base);
}
}  // namespace

void run_compare(const CompareOptions& opt) {
    if (opt.dem.empty()) usage_error("--dem: give at least one local.h5");
    if (opt.model.empty()) usage_error("--model: give at least one mc.h5");
    io::check_writable(opt.output);
    if (!opt.report.empty()) io::check_writable(opt.report);
    io::Provenance prov;
    std::vector<DemCase> runs;
    for (auto& p : opt.dem) {
        const io::H5In in = io::H5In::open(p);
        runs.push_back(read_dem_run(in));
        prov.input(in);
    }
    std::vector<ModelCase> models;
    for (auto& p : opt.model) {
        const io::H5In in = io::H5In::open(p);
        models.push_back(read_model(in));
        prov.input(in);
    }
    prov.param("bin_width", opt.bin_width);
    const auto cases = pool_by_case(std::move(runs));

    std::vector<Agreement> rows;
    std::vector<const ModelCase*> matched;
    for (auto& c : cases) {
        const ModelCase* m = match(c, models);
        matched.push_back(m);
        if (!m) {
            std::cerr << "compare: warning: no model run for DEM case " << c.key.legend() << " (row left empty)\n";
            Agreement a;
            a.key = c.key;
            a.model_source = "none";
            a.n_runs = int(c.sources.size());
            a.n_particles = c.r.size();
            for (double* v : {&a.ks_phi, &a.w1_phi, &a.ks_nb, &a.w1_nb, &a.ks_z, &a.w1_z, &a.profile_phi, &a.profile_z, &a.profile_nb,
                              &a.phi_global_model, &a.z_mean_model, &a.nb_mean_model}) *v = NAN;
            a.phi_global_dem = NAN;
            rows.push_back(a);
            continue;
        }
        rows.push_back(agree(c, *m, opt.bin_width));
    }
    if (std::none_of(matched.begin(), matched.end(), [](auto* m) { return m != nullptr; }))
        data_error(opt.model.front(), "no model run matches any DEM case");

    io::CsvWriter table({"case", "distribution", "sigma", "ad", "n_runs", "n_particles", "model", "model_case", "distribution_matches",
                         "ks_phi", "w1_phi", "ks_nb", "w1_nb", "ks_z", "w1_z", "profile_rms_z_phi", "profile_rms_z_z",
                         "profile_rms_z_nb", "profile_bins", "phi_global_dem", "phi_global_model", "z_mean_dem", "z_mean_model",
                         "nb_mean_dem", "nb_mean_model"});
    table.meta(prov.csv_metadata());
    for (size_t i = 0; i < rows.size(); ++i) {
        const Agreement& a = rows[i];
        table.row({a.key.id(), a.key.distribution, fmt(a.key.sigma), fmt(a.key.ad), std::to_string(a.n_runs), std::to_string(a.n_particles),
                   a.model_source, matched[i] ? matched[i]->key.id() : "none", a.distribution_matches ? "yes" : "no", fmt(a.ks_phi),
                   fmt(a.w1_phi), fmt(a.ks_nb), fmt(a.w1_nb), fmt(a.ks_z), fmt(a.w1_z), fmt(a.profile_phi), fmt(a.profile_z),
                   fmt(a.profile_nb), std::to_string(a.profile_bins), fmt(a.phi_global_dem), fmt(a.phi_global_model),
                   fmt(a.z_mean_dem), fmt(a.z_mean_model), fmt(a.nb_mean_dem), fmt(a.nb_mean_model)});
    }

    std::vector<std::string> figures;
    if (!opt.figures.empty()) {
        std::filesystem::create_directories(opt.figures);
        const std::string dir = opt.figures + "/";
        profile_figure(cases, matched, opt.bin_width, dir + "fig2_phi_local", "<{/Symbol f}_{local}>", &DemCase::phi, &ModelCase::profile_phi, figures);
        profile_figure(cases, matched, opt.bin_width, dir + "fig2_z_local", "<Z_{local}>", &DemCase::z, &ModelCase::profile_z, figures);
        profile_figure(cases, matched, opt.bin_width, dir + "fig3_n_b", "<n_b>", &DemCase::nb, &ModelCase::profile_nb, figures);
        {   // Fig. 5a: CDF of Omega_tot, DEM (steps) and model (lines).
            Figure f;
            f.xlabel = "{/Symbol W}_{tot} / {/Symbol p}";
            f.ylabel = "CDF";
            f.key = "bottom right";
            for (size_t i = 0; i < cases.size(); ++i) {
                std::vector<double> x = cases[i].omega, y(x.size());
                std::sort(x.begin(), x.end());
                for (size_t k = 0; k < x.size(); ++k) { y[k] = (k + 1.0) / double(x.size()); x[k] /= M_PI; }
                f.series.push_back(Series::of(cases[i].key.legend() + " DEM", SeriesStyle::lines, x, y));
                if (matched[i]) {
                    std::vector<double> mx, my;
                    for (double t = 0; t <= 4.0001; t += 0.02) { mx.push_back(t); my.push_back(matched[i]->omega(t * M_PI)); }
                    Series s = Series::of(cases[i].key.legend() + " model", SeriesStyle::lines, mx, my);
                    s.dash = 2;
                    f.series.push_back(s);
                }
            }
            if (render(f, dir + "fig5a_omega_tot_cdf")) figures.push_back(dir + "fig5a_omega_tot_cdf");
        }
        {   // Fig. 7: PDF of phi_local, DEM points and model lines.
            Figure f;
            f.xlabel = "{/Symbol f}_{local}";
            f.ylabel = "PDF";
            f.key = "top right";
            for (size_t i = 0; i < cases.size(); ++i) {
                const double w = 0.02;
                std::map<long, double> h;
                for (double v : cases[i].phi) if (std::isfinite(v)) h[long(std::floor(v / w))] += 1;
                std::vector<double> x, y;
                for (auto& [b, n] : h) { x.push_back((b + 0.5) * w); y.push_back(n / (w * double(cases[i].phi.size()))); }
                f.series.push_back(Series::of(cases[i].key.legend() + " DEM", SeriesStyle::points, x, y));
                if (matched[i]) {
                    std::vector<double> mx;
                    for (size_t k = 0; k + 1 < matched[i]->phi_edges.size(); ++k) mx.push_back(0.5 * (matched[i]->phi_edges[k] + matched[i]->phi_edges[k + 1]));
                    f.series.push_back(Series::of(cases[i].key.legend() + " model", SeriesStyle::lines, mx, matched[i]->phi_density));
                }
            }
            if (render(f, dir + "fig7_phi_local_pdf")) figures.push_back(dir + "fig7_phi_local_pdf");
        }
        {   // Fig. 6: PDF of d_s (contact peak removed) with the fitted laws from params.csv.
            Figure f;
            f.xlabel = "d_s / r_{p0}";
            f.ylabel = "PDF";
            f.key = "top right";
            f.x_range = std::make_pair(0.0, 5.0);
            std::map<double, std::vector<double>> by_ad;
            for (auto& c : cases) by_ad[c.key.ad].insert(by_ad[c.key.ad].end(), c.gaps.begin(), c.gaps.end());
            for (auto& [ad, gaps] : by_ad) {
                if (gaps.empty()) continue;
                const double w = 0.1;
                std::map<long, double> h;
                for (double v : gaps) h[long(std::floor(v / w))] += 1;
                std::vector<double> x, y;
                for (auto& [b, n] : h) { x.push_back((b + 0.5) * w); y.push_back(n / (w * double(gaps.size()))); }
                f.series.push_back(Series::of(ad > 0 ? "Ad=" + fmt(ad) + " DEM" : "non-adh. DEM", SeriesStyle::points, x, y));
            }
            if (!opt.params.empty()) {
                const io::CsvTable t = io::read_csv(opt.params);
                std::set<double> seen;
                for (size_t r = 0; r < t.rows.size(); ++r) {
                    const double ad = t.number(r, "ad");
                    if (!seen.insert(ad).second) continue;
                    const std::string law = t.text(r, "ds_model");
                    const double s = t.number(r, "ds_scale");
                    std::vector<double> x, y;
                    for (double v = 0.0; v <= 5.0; v += 0.02) {
                        x.push_back(v);
                        y.push_back(law == "rayleigh" ? v / (s * s) * std::exp(-v * v / (2 * s * s)) : (v <= s ? 1.0 / s : 0.0));
                    }
                    Series fit = Series::of((ad > 0 ? "Ad=" + fmt(ad) : std::string("non-adh.")) + " " + law + " fit", SeriesStyle::lines, x, y);
                    fit.dash = 2;
                    f.series.push_back(fit);
                }
            }
            if (render(f, dir + "fig6_ds_pdf")) figures.push_back(dir + "fig6_ds_pdf");
        }
        if (!opt.params.empty()) {   // Fig. 5b and 5d: <Omega_tot> and p_c against Ad (semi-log).
            const io::CsvTable t = io::read_csv(opt.params);
            std::map<double, std::vector<size_t>> rows_by_ad;
            for (size_t r = 0; r < t.rows.size(); ++r) rows_by_ad[t.number(r, "ad")].push_back(r);
            struct Panel { const char* name; const char* column; const char* sem; double scale; const char* ylabel; const char* law; };
            const Panel panels[] = {{"fig5b_omega_tot_vs_ad", "omega_tot_mean", "omega_tot_sem", 1 / M_PI, "<{/Symbol W}_{tot}> / {/Symbol p}", "omega"},
                                    {"fig5d_p_c_vs_ad", "p_c", "p_c_sem", 1.0, "p_c", "p_c"}};
            for (const Panel& p : panels) {
                Figure f;
                f.xlabel = "Ad";
                f.ylabel = p.ylabel;
                f.log_x = true;
                f.x_range = std::make_pair(3e-6, 100.0);
                std::vector<double> x, y, e;
                for (size_t r = 0; r < t.rows.size(); ++r) {
                    x.push_back(plot_ad(t.number(r, "ad")));
                    y.push_back(t.number(r, p.column) * p.scale);
                    e.push_back(t.has(p.sem) ? t.number(r, p.sem) * p.scale : 0.0);
                }
                f.series.push_back(Series::of("DEM (one point per case)", SeriesStyle::errorbars, x, y, e));
                if (!opt.laws.empty()) {
                    const io::CsvTable l = io::read_csv(opt.laws);
                    if (l.has("form") && l.has("a") && l.has("b") && l.has("c")) {
                        const std::string qcol = l.has("quantity") ? "quantity" : l.has("parameter") ? "parameter" : "";
                        for (size_t r = 0; r < l.rows.size(); ++r) {
                            if (!qcol.empty() && l.text(r, qcol).find(p.law) == std::string::npos) continue;
                            const std::string form = l.text(r, "form");
                            const double a = l.number(r, "a"), b = l.number(r, "b"), c = l.number(r, "c");
                            std::vector<double> lx, ly;
                            for (double lg = -5; lg <= 2.0001; lg += 0.05) {
                                const double ad = std::pow(10.0, lg);
                                const double xx = form.find("log10") != std::string::npos ? lg : ad;
                                lx.push_back(ad);
                                ly.push_back((a + b * std::exp(c * xx)) * p.scale);
                            }
                            const std::string subset = l.has("subset") ? " (" + l.text(r, "subset") + ")" : "";
                            f.series.push_back(Series::of(form + subset + " fit", SeriesStyle::lines, lx, ly));
                        }
                    }
                }
                if (render(f, dir + p.name)) figures.push_back(dir + p.name);
            }
        }
        if (!opt.packing.empty()) {   // Fig. 1a: the packing ray-traced, coloured by r / r_p0 (lib/render).
            const io::Packing pk = io::read_packing(opt.packing);
            io::Provenance fig_prov = prov;
            fig_prov.input(pk.source, pk.sha256, pk.provenance);
            render::RenderOptions ro;
            ro.threads = int(std::max(1u, std::thread::hardware_concurrency()));
            render::render_packing(pk, ro, dir + "fig1a_packing.png", fig_prov.chain());
            figures.push_back(dir + "fig1a_packing");
        }
    }
    table.commit(opt.output);

    if (!opt.report.empty()) {
        std::string md = "# sizetopo study report\n\n";
        md += "Made by `compare` (sizetopo " + prov.own().get("version") + ") on " + prov.own().get("utc_time") + ".\n\n";
        md += "## Cases\n\n| case | runs | bulk particles | model run |\n|---|---|---|---|\n";
        for (size_t i = 0; i < rows.size(); ++i)
            md += "| " + rows[i].key.legend() + " | " + std::to_string(rows[i].n_runs) + " | " + std::to_string(rows[i].n_particles) + " | " +
                  (matched[i] ? std::filesystem::path(matched[i]->source).filename().string() + (rows[i].distribution_matches ? "" : " (other distribution!)") : "none") + " |\n";
        if (!opt.params.empty()) {
            const io::CsvTable t = io::read_csv(opt.params);
            md += "\n## Fitted model parameters (fitparams)\n\n| Ad | σ | distribution | runs | particles | ⟨Ω_tot⟩/π | p_c | d_s law | scale/r_p0 |\n|---|---|---|---|---|---|---|---|---|\n";
            for (size_t r = 0; r < t.rows.size(); ++r)
                md += "| " + t.text(r, "ad") + " | " + t.text(r, "sigma") + " | " + t.text(r, "distribution") + " | " + t.text(r, "n_runs") + " | " +
                      t.text(r, "n_particles") + " | " + short_fmt(t.number(r, "omega_tot_mean") / M_PI) + " | " + short_fmt(t.number(r, "p_c")) +
                      " | " + t.text(r, "ds_model") + " | " + short_fmt(t.number(r, "ds_scale")) + " |\n";
        }
        if (!opt.laws.empty()) {
            const io::CsvTable l = io::read_csv(opt.laws);
            md += "\n## Laws in Ad (fitparams)\n\n|";
            for (auto& h : l.header) md += " " + h + " |";
            md += "\n|";
            for (size_t k = 0; k < l.header.size(); ++k) md += "---|";
            md += "\n";
            for (auto& row : l.rows) {
                md += "|";
                for (auto& v : row) { double x; md += " " + (io::parse_number(v, x) ? short_fmt(x) : v) + " |"; }
                md += "\n";
            }
        }
        md += "\n## Agreement of DEM and model\n\nKS and W1: distances between the DEM and model distributions; profile: root-mean-square of "
              "(model − DEM)/SEM over the size bins (≈1 means agreement within the DEM's statistical error).\n\n"
              "| case | KS φ | W1 φ | KS n_b | W1 n_b | KS Z | W1 Z | profile φ | profile Z | profile n_b | φ_global DEM | φ_global model | ⟨Z⟩ DEM | ⟨Z⟩ model |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (auto& a : rows)
            md += "| " + a.key.legend() + " | " + short_fmt(a.ks_phi) + " | " + short_fmt(a.w1_phi) + " | " + short_fmt(a.ks_nb) + " | " +
                  short_fmt(a.w1_nb) + " | " + short_fmt(a.ks_z) + " | " + short_fmt(a.w1_z) + " | " + short_fmt(a.profile_phi) + " | " +
                  short_fmt(a.profile_z) + " | " + short_fmt(a.profile_nb) + " | " + short_fmt(a.phi_global_dem) + " | " +
                  short_fmt(a.phi_global_model) + " | " + short_fmt(a.z_mean_dem) + " | " + short_fmt(a.z_mean_model) + " |\n";
        if (!figures.empty()) {
            md += "\n## Figures\n\n";
            const auto report_dir = std::filesystem::absolute(opt.report).parent_path();
            for (auto& f : figures)
                md += "![" + std::filesystem::path(f).filename().string() + "](" +
                      std::filesystem::relative(std::filesystem::absolute(f + ".png"), report_dir).string() + ")\n\n";
        }
        md += "\n## Provenance\n\n";
        for (auto& rec : prov.chain()) md += "- `" + rec.get("tool") + "` " + rec.get("version") + " at " + rec.get("utc_time") + ": `" + rec.get("command_line") + "`\n";
        io::write_output(opt.report, md);
    }
}

}  // namespace sizetopo::compare
