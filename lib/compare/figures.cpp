// The paper's figures (figures.hpp), all in the style of style.hpp.
#include "compare/figures.hpp"
#include <algorithm>
#include <thread>
#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include "compare/claims.hpp"
#include "compare/style.hpp"
#include "core/error.hpp"
#include "fit/distribution_fit.hpp"
#include "fit/pooled_scatter.hpp"
#include "fit/exp_law.hpp"
#include "io/packing.hpp"
#include "render/packing_render.hpp"

namespace sizetopo::compare {

namespace {
std::string num(double v, int digits = 3) { return style::shown(v, digits); }

style::Palette palette(const Study& s) {
    std::vector<CaseKey> keys;
    for (const auto& c : s.cases) keys.push_back(c.key);
    return style::Palette(keys);
}

Series styled(Series s, const style::CaseLook& look, bool model_line) {
    s.rgb = look.rgb;
    s.point_type = look.point_type;
    if (model_line) s.dash = look.dash;
    return s;
}

Series key_entry(std::string title, SeriesStyle style, int dash = 1, int point_type = 7, const std::string& rgb = style::reference_colour) {
    Series s;
    s.title = std::move(title);
    s.style = style;
    s.key_only = true;
    s.dash = dash;
    s.point_type = point_type;
    s.rgb = rgb;
    return s;
}

// "4 cases, 1–3 runs each, 1632–1734 bulk particles per case": the N and seeds of a caption.
// The indices of the cases a figure draws; `drawn` empty: every case.
std::vector<size_t> drawn_or_all(const Study& s, const std::vector<size_t>& drawn) {
    if (!drawn.empty()) return drawn;
    std::vector<size_t> all(s.cases.size());
    std::iota(all.begin(), all.end(), size_t(0));
    return all;
}

std::string cases_sentence(const Study& s, const std::vector<size_t>& drawn = {}) {
    int rmin = 1 << 30, rmax = 0;
    size_t pmin = size_t(-1), pmax = 0;
    const auto indices = drawn_or_all(s, drawn);
    for (size_t i : indices) {
        const DemCase& c = s.cases[i];
        rmin = std::min(rmin, int(c.sources.size()));
        rmax = std::max(rmax, int(c.sources.size()));
        pmin = std::min(pmin, c.r.size());
        pmax = std::max(pmax, c.r.size());
    }
    auto span = [](auto a, auto b) { return a == b ? std::to_string(a) : std::to_string(a) + "–" + std::to_string(b); };
    return std::to_string(indices.size()) + (indices.size() == 1 ? " case" : " cases") + ", " + span(rmin, rmax) +
           (rmax == 1 ? " run (seed)" : " runs (seeds)") + " each, " + span(pmin, pmax) + " bulk particles per case, seeds pooled";
}

std::string bin_text(double w) { return num(w) + " r_p0"; }

// A horizontal reference line of the literature or the paper, black, from x0 to x1.
Series reference_line(double x0, double x1, double y, std::string title, int dash) {
    Series r = Series::of(std::move(title), SeriesStyle::lines, {x0, x1}, {y, y});
    r.rgb = style::reference_colour;
    r.dash = dash;
    r.line_width = 1.5;
    return r;
}

// The variant run of case i (compute_agreement's match), or nullptr.
const ModelCase* variant_of(const Study& s, size_t i) { return i < s.matched_variant.size() ? s.matched_variant[i] : nullptr; }
bool any_variant(const Study& s) { return std::any_of(s.matched_variant.begin(), s.matched_variant.end(), [](auto* v) { return v != nullptr; }); }
// The variant's line: thin and solid, in the case's colour (the paper's model keeps the broken lines).
Series variant_line(std::vector<double> x, std::vector<double> y, const style::CaseLook& look) {
    Series v = Series::of("", SeriesStyle::lines, std::move(x), std::move(y));
    v.rgb = look.rgb;
    v.dash = 1;
    v.line_width = 1.2;
    return v;
}
std::string variant_words(const Study& s) {
    const std::string name = variant_name(s);
    return "the model variant with " + name + " (granocentric-mc --measured: size-biased neighbours, the measured gap histogram, "
           "z_min and p_c" + (name == "measured ingredients" ? "" : "; docs/model.md") + "; thin solid line)";
}

// Key entries explaining the DEM marker, per size distribution the dash of its model lines, and
// the variant's line where the figure draws it.
void explain_points_and_lines(Figure& f, const Study& s, SeriesStyle dem_style, const std::string& dem_text, bool variant_drawn = true,
                              const std::vector<size_t>& drawn = {}) {
    if (!dem_text.empty()) f.series.push_back(key_entry(dem_text, dem_style, 1, 6));
    const style::Palette pal = palette(s);
    std::set<std::pair<std::string, double>> sizes;
    for (size_t i : drawn_or_all(s, drawn))
        if (s.matched[i]) sizes.insert({s.cases[i].key.distribution, s.cases[i].key.sigma});
    for (const auto& [d, sigma] : sizes)
        f.series.push_back(key_entry("model, " + style::size_label(d, sigma), SeriesStyle::lines, pal.of({d, sigma, 0}).dash));
    if (variant_drawn && any_variant(s)) {
        Series v = key_entry("model variant, " + variant_name(s), SeriesStyle::lines, 1);
        v.line_width = 1.2;
        f.series.push_back(v);
    }
}
}  // namespace

Figure profile_figure(const Study& s, ProfileQuantity q) {
    const style::Palette pal = palette(s);
    Figure f;
    f.xlabel = "r_p / r_{p0}  (particle radius / mean radius)";
    std::vector<double> DemCase::*field = &DemCase::phi;
    std::vector<double> ModelCase::*model_field = &ModelCase::profile_phi;
    std::string what = "⟨φ_local⟩";
    switch (q) {
        case ProfileQuantity::phi: f.ylabel = "⟨φ_{local}⟩  (local packing fraction)"; break;
        case ProfileQuantity::z:
            f.ylabel = "⟨Z_{local}⟩  (contacts per particle)";
            field = &DemCase::z; model_field = &ModelCase::profile_z; what = "⟨Z_local⟩"; break;
        case ProfileQuantity::nb:
            f.ylabel = "⟨n_b⟩  (neighbours per particle)";
            field = &DemCase::nb; model_field = &ModelCase::profile_nb; what = "⟨n_b⟩"; break;
    }
    for (size_t i = 0; i < s.cases.size(); ++i) {
        const auto look = pal.of(s.cases[i].key);
        // Bins of fewer than 5 particles are left out of the figure (their means are noise; the table keeps them).
        const Profile all = size_profile(s.cases[i].r, s.cases[i].*field, s.options.bin_width);
        Profile p;
        for (size_t k = 0; k < all.r.size(); ++k)
            if (all.count[k] >= 5) { p.r.push_back(all.r[k]); p.count.push_back(all.count[k]); p.mean.push_back(all.mean[k]); p.sem.push_back(all.sem[k]); }
        f.series.push_back(styled(Series::of(style::case_label(s.cases[i].key), SeriesStyle::errorbars, p.r, p.mean, p.sem), look, false));
        // A model's line over the DEM's size range only (the model's own tails have few cells).
        auto clipped = [&](const ModelCase& m) {
            Series line = Series::of("", SeriesStyle::lines, {}, {});
            for (size_t k = 0; k < m.profile_r.size(); ++k)
                if (!p.r.empty() && m.profile_r[k] >= p.r.front() - s.options.bin_width && m.profile_r[k] <= p.r.back() + s.options.bin_width) {
                    line.x.push_back(m.profile_r[k]);
                    line.y.push_back((m.*model_field)[k]);
                }
            return line;
        };
        if (s.matched[i] && !(s.matched[i]->*model_field).empty()) f.series.push_back(styled(clipped(*s.matched[i]), look, true));
        if (const ModelCase* v = variant_of(s, i); v && !(v->*model_field).empty()) {
            const Series line = clipped(*v);
            f.series.push_back(variant_line(line.x, line.y, look));
        }
    }
    explain_points_and_lines(f, s, SeriesStyle::errorbars, "DEM mean ± SE (bins of " + bin_text(s.options.bin_width) + ")");
    f.caption = what + " against the radius r_p / r_p0: DEM (points, mean ± standard error over the bulk particles in bins of " +
                bin_text(s.options.bin_width) + "; bins of fewer than 5 particles not drawn) and the model run for each case (broken line of the same colour, its dash by size distribution)" +
                (any_variant(s) ? " and " + variant_words(s) : std::string()) + ". Colour: Ad; marker: size "
                "distribution and σ. " + cases_sentence(s) + ".";
    return f;
}

Figure omega_cdf_figure(const Study& s) {
    const style::Palette pal = palette(s);
    Figure f;
    f.xlabel = "Ω_{tot} / π  (total solid angle of the neighbours, Ω in sr)";
    f.ylabel = "CDF";
    f.y_range = std::make_pair(0.0, 1.0);
    for (size_t i = 0; i < s.cases.size(); ++i) {
        const auto look = pal.of(s.cases[i].key);
        std::vector<double> x = s.cases[i].omega, y(x.size());
        std::sort(x.begin(), x.end());
        for (size_t k = 0; k < x.size(); ++k) { y[k] = (k + 1.0) / double(x.size()); x[k] /= M_PI; }
        f.series.push_back(styled(Series::of(style::case_label(s.cases[i].key), SeriesStyle::steps, x, y), look, false));
        if (s.matched[i] && !x.empty()) {
            std::vector<double> mx, my;
            for (double t = x.front() - 0.2; t <= x.back() + 0.2; t += 0.01) { mx.push_back(t); my.push_back(s.matched[i]->omega(t * M_PI)); }
            f.series.push_back(styled(Series::of("", SeriesStyle::lines, mx, my), look, true));
        }
    }
    // The paper's means as vertical reference lines.
    for (auto [v, text] : {std::pair{paper::omega_ad12_over_pi, "paper 2.2π, Ad = 12"}, std::pair{paper::omega_nonadhesive_over_pi, "paper 3.2π, non-adhesive"}}) {
        Series ref = Series::of("", SeriesStyle::lines, {v, v}, {0.0, 1.0});
        ref.rgb = style::reference_colour;
        ref.dash = 3;
        ref.line_width = 1.5;
        f.series.push_back(ref);
        Series label = Series::of("", SeriesStyle::labels, {v}, {0.5});
        label.text = {text};
        label.rgb = style::reference_colour;
        label.options = "rotate by 90 center offset char -0.7,0";
        f.series.push_back(label);
    }
    f.series.push_back(key_entry("DEM (solid steps)", SeriesStyle::lines, 1));
    explain_points_and_lines(f, s, SeriesStyle::lines, "", false);   // its DEM is solid: no variant line here
    f.series.push_back(key_entry("paper's ⟨Ω_tot⟩ (dotted)", SeriesStyle::lines, 3));
    f.caption = "Cumulative distribution of the total solid angle Ω_tot occupied by each bulk particle's neighbours, in units of π: DEM "
                "(solid steps) and the model (broken line of the same colour, its dash by size distribution). Dotted black lines: the paper's ⟨Ω_tot⟩, 2.2π at Ad = 12 and 3.2π for "
                "non-adhesive packings. " + cases_sentence(s) + ".";
    return f;
}

namespace {
std::vector<size_t> fig7_cases(const Study& s) {
    // The paper's Fig. 7 follows one σ (0.4) through the Ad: the σ whose cases span the most Ad (the largest σ on a tie),
    // both distributions; every case where none spans two.
    std::map<double, std::set<double>> ads_of_sigma;
    for (const auto& c : s.cases) ads_of_sigma[c.key.sigma].insert(c.key.ad);
    double sigma = NAN;
    size_t most = 1;
    for (const auto& [sg, ads] : ads_of_sigma)
        if (ads.size() >= most && ads.size() > 1) { most = ads.size(); sigma = sg; }
    std::vector<size_t> drawn;
    for (size_t i = 0; i < s.cases.size(); ++i)
        if (std::isnan(sigma) || s.cases[i].key.sigma == sigma) drawn.push_back(i);
    return drawn;
}
}  // namespace

Figure phi_pdf_figure(const Study& s) {
    const style::Palette pal = palette(s);
    Figure f;
    f.xlabel = "φ_{local}  (local packing fraction)";
    f.ylabel = "PDF  (per unit φ_{local})";
    f.y_range = std::make_pair(0.0, NAN);
    const std::vector<size_t> drawn = fig7_cases(s);
    double phi_max = 0;
    for (size_t i : drawn) for (double v : s.cases[i].phi) if (std::isfinite(v)) phi_max = std::max(phi_max, v);
    f.x_range = std::make_pair(0.0, std::min(1.0, std::ceil(10 * phi_max + 1) / 10));
    const double w = 0.02;
    bool variant_drawn = false;
    for (size_t i : drawn) {
        const auto look = pal.of(s.cases[i].key);
        std::map<long, double> h;
        for (double v : s.cases[i].phi) if (std::isfinite(v)) h[long(std::floor(v / w))] += 1;
        std::vector<double> x, y;
        for (auto& [b, n] : h) { x.push_back((b + 0.5) * w); y.push_back(n / (w * double(s.cases[i].phi.size()))); }
        f.series.push_back(styled(Series::of(style::case_label(s.cases[i].key), SeriesStyle::points, x, y), look, false));
        if (s.matched[i]) {
            std::vector<double> mx;
            const auto& e = s.matched[i]->phi_edges;
            for (size_t k = 0; k + 1 < e.size(); ++k) mx.push_back(0.5 * (e[k] + e[k + 1]));
            f.series.push_back(styled(Series::of("", SeriesStyle::lines, mx, s.matched[i]->phi_density), look, true));
        }
        if (const ModelCase* v = variant_of(s, i)) {
            std::vector<double> vx;
            for (size_t k = 0; k + 1 < v->phi_edges.size(); ++k) vx.push_back(0.5 * (v->phi_edges[k] + v->phi_edges[k + 1]));
            f.series.push_back(variant_line(vx, v->phi_density, look));
            variant_drawn = true;
        }
    }
    explain_points_and_lines(f, s, SeriesStyle::points, "DEM (histogram, bins of 0.02)", variant_drawn, drawn);
    const bool every = drawn.size() == s.cases.size();
    std::set<double> ads_drawn, ads_all;
    for (size_t i : drawn) ads_drawn.insert(s.cases[i].key.ad);
    for (const auto& c : s.cases) ads_all.insert(c.key.ad);
    f.caption = "Probability density of the local packing fraction φ_local" +
                (every ? std::string()
                       : " at σ = " + num(s.cases[drawn.front()].key.sigma) +
                             (ads_drawn.size() == ads_all.size() ? std::string(" for every Ad")
                                                                 : " at the " + std::to_string(ads_drawn.size()) + " Ad it was run at") +
                             ", as the paper's Fig. 7") +
                ": DEM (points, histogram of the bulk particles in bins of 0.02) and the model (broken line of the same colour, its dash "
                "by size distribution)" + (variant_drawn ? " and " + variant_words(s) : std::string()) + ". " + cases_sentence(s, drawn) +
                (every ? std::string() : "; the other σ in agreement.csv (KS, W1)") + ".";
    return f;
}

Figure ds_pdf_figure(const Study& s) {
    const style::Palette pal = palette(s);
    Figure f;
    f.xlabel = "d_s / r_{p0}  (surface gap of non-contacting neighbours / mean radius)";
    f.ylabel = "PDF  (per unit d_s / r_{p0})";
    f.x_range = std::make_pair(0.0, 5.0);
    f.y_range = std::make_pair(0.0, NAN);
    std::map<double, std::vector<double>> gaps;
    std::map<double, std::set<std::string>> pooled;
    // The gaps as fitparams reads them (each pair of bulk particles once), pooled over the runs at one Ad.
    for (const auto& r : s.runs) {
        gaps[r.key.ad].insert(gaps[r.key.ad].end(), r.gaps.begin(), r.gaps.end());
        pooled[r.key.ad].insert(style::size_label(r.key.distribution, r.key.sigma));
    }
    std::string pooling;
    for (auto& [ad, g] : gaps) {
        if (g.size() < 2) continue;
        const std::string colour = pal.of_ad(ad);
        const double w = 0.1;
        std::map<long, double> h;
        for (double v : g) h[long(std::floor(v / w))] += 1;
        std::vector<double> x, y;
        for (auto& [b, n] : h) { x.push_back((b + 0.5) * w); y.push_back(n / (w * double(g.size()))); }
        Series pts = Series::of(style::ad_label(ad) + " (" + std::to_string(pooled[ad].size()) + (pooled[ad].size() == 1 ? " size distribution)" : " size distributions pooled)"),
                                SeriesStyle::points, x, y);
        pts.rgb = colour;
        f.series.push_back(pts);
        std::string sizes;
        for (auto& l : pooled[ad]) sizes += (sizes.empty() ? "" : ", ") + l;
        pooling += (pooling.empty() ? "" : "; ") + style::ad_label(ad) + ": " + sizes + " (" + std::to_string(g.size()) + " gaps)";
        // The law fitted to the pooled sample by fitparams' own code (smallest KS distance).
        std::size_t best = 0;
        try {
            const auto fits = fit::fit_all_laws(g, 0.95, "gaps at " + style::ad_label(ad), best);
            const auto& law = fit::distribution_law(fits[best].law);
            std::vector<double> lx, ly;
            const double p = fits[best].parameter, hstep = 1e-4;
            for (double v = 0.01; v <= 5.0; v += 0.02) {
                lx.push_back(v);
                ly.push_back((law.cdf(v + hstep, p) - law.cdf(std::max(0.0, v - hstep), p)) / (v + hstep - std::max(0.0, v - hstep)));
            }
            std::string law_name = fits[best].law;
            law_name[0] = char(std::toupper(law_name[0]));
            Series line = Series::of(law_name + " fit, " + (fits[best].law == "rayleigh" ? "scale " : "parameter ") + num(p) + " r_p0",
                                     SeriesStyle::lines, lx, ly);
            line.rgb = colour;
            line.dash = 1;
            f.series.push_back(line);
        } catch (const Error& e) {
            std::cerr << "compare: warning: Fig. 6: " << e.what() << "\n";
        }
    }
    {   // The paper's Rayleigh law at Ad = 12.
        const double sc = paper::rayleigh_ad12;
        std::vector<double> x, y;
        for (double v = 0.0; v <= 5.0; v += 0.02) { x.push_back(v); y.push_back(v / (sc * sc) * std::exp(-v * v / (2 * sc * sc))); }
        Series ref = Series::of("paper, Ad = 12: Rayleigh scale 1.28 r_p0", SeriesStyle::lines, x, y);
        ref.rgb = style::reference_colour;
        ref.dash = 3;
        f.series.push_back(ref);
    }
    f.key = "outside below center vertical maxcols 1 box";
    f.caption = "Probability density of the surface gap d_s between a bulk particle and its non-contacting neighbours (d_s > 0; the "
                "contact peak at d_s = 0 removed), one colour per Ad with the runs of every σ and size distribution at that Ad pooled "
                "(" + pooling + "), the law fitted to each pooled sample (solid) and the paper's Rayleigh law of scale 1.28 r_p0 at "
                "Ad = 12 (dotted black). Histogram bins of 0.1 r_p0.";
    if (gaps.empty()) f.series.clear();
    return f;
}

double law_value(const std::string& form, double a, double b, double c, double ad) {
    for (const auto& f : fit::law_forms())
        if (f->name() == form) return a + b * std::exp(c * f->abscissa(ad));
    return NAN;
}

Figure vs_ad_figure(const Study& s, AdPanel panel) {
    Figure f;
    if (!s.params || s.params->rows.empty()) return f;
    const io::CsvTable& t = *s.params;
    const bool omega = panel == AdPanel::omega;
    const double scale = omega ? 1 / M_PI : 1.0;
    const char* column = omega ? "omega_tot_mean" : "p_c";
    // The error bar is the SE the laws weigh by (fitparams, "Laws in Ad"): the runs' scatter pooled over the groups at
    // the point's Ad where it exists, else the group's own SE.
    const char* sem = omega ? "omega_tot_sem" : "p_c_sem";
    const char* sem_pooled = omega ? "omega_tot_sem_pooled" : "p_c_sem_pooled";
    auto error_of = [&](size_t r) {
        const double e = fit::weight_se(t.has(sem_pooled) ? t.number(r, sem_pooled) : NAN, t.has(sem) ? t.number(r, sem) : NAN);
        return std::isfinite(e) ? e * scale : 0.0;
    };
    f.xlabel = "Ad  (adhesion number; non-adhesive placed at 10^{-5})";
    f.ylabel = omega ? "⟨Ω_{tot}⟩ / π  (Ω in sr)" : "p_c  (contact probability)";
    f.log_x = true;
    std::vector<CaseKey> keys;
    for (size_t r = 0; r < t.rows.size(); ++r) keys.push_back({t.text(r, "distribution"), t.number(r, "sigma"), t.number(r, "ad")});
    const style::Palette pal(keys);
    double lo = INFINITY, hi = 0;
    std::map<std::string, int> shown;   // size label -> point type, for the key
    std::map<double, std::vector<double>> values_at_ad;   // sorted y of the points at one Ad
    for (size_t r = 0; r < t.rows.size(); ++r) values_at_ad[keys[r].ad].push_back(t.number(r, column) * scale);
    for (auto& [ad, v] : values_at_ad) std::sort(v.begin(), v.end());
    // Points are labelled by their size distribution; with a single one (the key names it) by Ad. A stack of more than
    // max_labels labels at one Ad runs off the plot (nine cases at Ad = 12): there the key's point types tell them apart.
    constexpr size_t max_labels = 3;
    bool unlabelled = false;
    std::set<std::string> sizes;
    for (size_t r = 0; r < t.rows.size(); ++r) sizes.insert(style::size_label(keys[r].distribution, keys[r].sigma));
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const auto look = pal.of(keys[r]);
        const double x = style::plot_ad(keys[r].ad), y = t.number(r, column) * scale, e = error_of(r);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
        Series p = Series::of("", SeriesStyle::errorbars, {x}, {y}, {e});
        p.rgb = look.rgb;
        p.point_type = look.point_type;
        f.series.push_back(p);
        const std::string size = style::size_label(keys[r].distribution, keys[r].sigma);
        shown[size] = look.point_type;
        const auto& ys = values_at_ad[keys[r].ad];
        if (ys.size() > max_labels && sizes.size() > 1) { unlabelled = true; continue; }
        Series label = Series::of("", SeriesStyle::labels, {x}, {y});
        label.text = {sizes.size() == 1 ? style::ad_label(keys[r].ad) : size};
        label.rgb = look.rgb;
        // Left of the point, stacked by value among the points at the same Ad so that no two overlap.
        const double rank = double(std::lower_bound(ys.begin(), ys.end(), y) - ys.begin()) - 0.5 * double(ys.size() - 1);
        label.options = "right offset char -1.2," + num(1.1 * rank);
        f.series.push_back(label);
    }
    for (auto& [size, pt] : shown) f.series.push_back(key_entry(size + " (fitparams, ± SE)", SeriesStyle::points, 1, pt, "#555555"));
    std::string law_text;
    if (s.laws && s.laws->has("form") && s.laws->has("a") && s.laws->has("b") && s.laws->has("c")) {
        const io::CsvTable& l = *s.laws;
        const std::string qcol = l.has("quantity") ? "quantity" : l.has("parameter") ? "parameter" : "";
        const std::string want = omega ? "omega_tot" : "p_c";
        int dash = 1;
        for (size_t r = 0; r < l.rows.size(); ++r) {
            if (!qcol.empty() && l.text(r, qcol) != want) continue;
            if (l.has("subset") && l.text(r, "subset") != "all") continue;
            const std::string form = l.text(r, "form");
            const double a = l.number(r, "a"), b = l.number(r, "b"), c = l.number(r, "c");
            if (!std::isfinite(law_value(form, a, b, c, 1.0))) {
                std::cerr << "compare: warning: " << l.source << ": law form '" << form << "' unknown to this version (not drawn)\n";
                continue;
            }
            auto err = [&](const char* col) { return l.has(col) ? " ± " + num(l.number(r, col) * (col[0] == 'c' ? 1 : scale), 2) : std::string(); };
            std::string formula = form == "exp_ad" ? "a + b·exp(c·Ad)" : form == "exp_log10_ad" ? "a + b·exp(c·log10 Ad)" : form;
            // Solid over the data's range, dotted beyond it (an extrapolation).
            std::vector<double> ix, iy, ex, ey;
            for (double lg = std::log10(lo) - 0.5; lg <= std::log10(hi) + 0.5001; lg += 0.02) {
                const double ad = std::pow(10.0, lg), y = law_value(form, a, b, c, ad) * scale;
                (ad >= lo * 0.999 && ad <= hi * 1.001 ? ix : ex).push_back(ad);
                (ad >= lo * 0.999 && ad <= hi * 1.001 ? iy : ey).push_back(y);
            }
            Series in = Series::of("fit " + formula, SeriesStyle::lines, ix, iy);
            in.rgb = "#555555";
            in.dash = dash;
            f.series.push_back(in);
            // The coefficients (± one standard error) on a key line of their own.
            Series coefficients = key_entry("a = " + num(a * scale) + err("a_err") + ", b = " + num(b * scale) + err("b_err") + ", c = " + num(c) +
                                            err("c_err"), SeriesStyle::points, 1, 7, "#FFFFFF");
            coefficients.point_size = 0;
            f.series.push_back(coefficients);
            // Extrapolation below and above the data, separated by a gap (NaN) so no line joins them.
            std::vector<double> bx, by;
            for (size_t k = 0; k < ex.size(); ++k) {
                if (k && ex[k - 1] < lo && ex[k] > hi) { bx.push_back(NAN); by.push_back(NAN); }
                bx.push_back(ex[k]);
                by.push_back(ey[k]);
            }
            Series out = Series::of("", SeriesStyle::lines, bx, by);
            out.rgb = "#555555";
            out.dash = 3;
            out.line_width = 1.5;
            f.series.push_back(out);
            law_text += (law_text.empty() ? "" : "; ") + formula;
            dash = 2;
        }
        if (!law_text.empty()) f.series.push_back(key_entry("law beyond the data: extrapolation (dotted)", SeriesStyle::lines, 3, 7, "#555555"));
    }
    // The paper's values.
    const double ref_nonadh = omega ? paper::omega_nonadhesive_over_pi : paper::p_c_nonadhesive;
    const double ref_ad12 = omega ? paper::omega_ad12_over_pi : paper::p_c_ad12;
    Series ref = Series::of("paper: " + num(ref_nonadh) + (omega ? "π" : "") + " non-adhesive, " + num(ref_ad12) + (omega ? "π" : "") + " at Ad = 12",
                            SeriesStyle::points, {style::plot_ad(0), 12.0}, {ref_nonadh, ref_ad12});
    ref.rgb = style::reference_colour;
    ref.point_type = 3;   // asterisk
    ref.point_size = 2.5;
    f.series.push_back(ref);
    // y range: every point, error bar and reference mark inside the axes with a margin.
    double ylo = INFINITY, yhi = -INFINITY;
    for (const auto& se : f.series)
        for (size_t k = 0; k < se.y.size(); ++k) {
            const double e = k < se.yerr.size() ? se.yerr[k] : 0.0;
            if (std::isfinite(se.y[k]) && se.style != SeriesStyle::lines) { ylo = std::min(ylo, se.y[k] - e); yhi = std::max(yhi, se.y[k] + e); }
        }
    const double pad = 0.08 * std::max(yhi - ylo, 0.05 * std::abs(yhi));
    f.y_range = std::make_pair(ylo - pad, yhi + pad);
    lo = std::min(lo, style::plot_ad(0));
    hi = std::max(hi, 12.0);
    f.x_range = std::make_pair(lo / 3, hi * 3);
    f.key = "outside below center vertical maxcols 1 box";
    f.caption = std::string(omega ? "The mean total solid angle ⟨Ω_tot⟩ (units of π)" : "The contact probability p_c (the Bernoulli reading the "
                            "model draws with, fitparams' p_c)") + " against Ad, one point per case of params.csv (mean ± SE, the runs' scatter pooled over the cases at its Ad where it "
                "exists, as the laws weigh it; labelled by size distribution and σ" +
                (unlabelled ? " where an Ad has at most " + std::to_string(max_labels) + " cases, elsewhere told apart by the key's point types"
                            : std::string()) +
                ", coloured by Ad; the non-adhesive case at Ad = 10⁻⁵ as in the paper)" +
                (law_text.empty() ? std::string(", no law (laws.csv needs three or more Ad values)") : ", the exponential laws of laws.csv fitted "
                 "to all cases (" + law_text + "; coefficients ± one standard error in the key) drawn solid over the data's Ad range and dotted "
                 "beyond it") + ". Asterisks: the paper's values (" + num(ref_nonadh) + (omega ? "π" : "") + " non-adhesive, " + num(ref_ad12) +
                (omega ? "π" : "") + " at Ad = 12).";
    return f;
}

Figure vs_sigma_figure(const Study& s, SigmaPanel panel) {
    Figure f;
    const std::vector<CaseOverSeeds> cases = cases_over_seeds(s);
    if (cases.empty()) return f;
    const style::Palette pal = palette(s);
    const bool p_c = panel == SigmaPanel::p_c, omega = panel == SigmaPanel::omega;
    f.xlabel = "σ = σ_r / r_{p0}  (size variance)";
    f.ylabel = p_c ? "p_c  (contact probability)" : omega ? "⟨Ω_{tot}⟩ / π  (Ω in sr)" : "Rayleigh scale of d_s  (r_{p0})";
    // The quantity drawn; p_c has a second reading, the Bernoulli one the model draws with.
    auto value = [&](const CaseOverSeeds& c, bool bernoulli) -> const Estimate& {
        return p_c ? (bernoulli ? c.p_c_bernoulli : c.p_c_pooled) : omega ? c.omega_over_pi : c.rayleigh_scale;
    };
    // One line per (Ad, size distribution) through sigma; the monodisperse case is the sigma = 0
    // end of every distribution's line at its Ad.
    std::set<std::string> distributions;
    for (const auto& c : cases) if (c.key.distribution != "mono") distributions.insert(c.key.distribution);
    if (distributions.empty()) distributions.insert("mono");
    std::map<std::pair<double, std::string>, std::vector<const CaseOverSeeds*>> lines;
    for (const auto& c : cases)
        for (const auto& d : distributions)
            if (c.key.distribution == d || c.key.distribution == "mono") lines[{c.key.ad, d}].push_back(&c);
    // Marker by size distribution, filled for the pooled reading and open for the Bernoulli one;
    // the two distributions set a little apart in sigma so that their error bars do not overlap.
    auto marker = [](const std::string& d, bool bernoulli) {
        const int filled = d == "gaussian" ? 7 : d == "lognormal" ? 5 : 13;
        return bernoulli ? filled - 1 : filled;
    };
    auto shift = [](const std::string& d) { return 0.004 * style::distribution_side(d); };
    double lo = INFINITY, hi = -INFINITY;
    bool any_bernoulli = false, any_value = false;
    for (auto& [line, members] : lines) {
        std::sort(members.begin(), members.end(), [](auto* a, auto* b) { return a->key.sigma < b->key.sigma; });
        const std::string colour = pal.of_ad(line.first);
        for (const bool bernoulli : {false, true}) {
            if (bernoulli && !p_c) continue;
            // The Bernoulli reading differs from the pooled one only where contacts are forced (z_min > 0).
            bool differs = false;
            for (const auto* c : members) differs |= std::abs(c->p_c_bernoulli.mean - c->p_c_pooled.mean) > 1e-12;
            if (bernoulli && !differs) continue;
            any_bernoulli |= bernoulli;
            std::vector<double> x, y;
            for (const auto* c : members) {
                const Estimate& e = value(*c, bernoulli);
                const double at = c->key.sigma + shift(c->key.distribution);
                x.push_back(at);
                y.push_back(e.mean);   // a NaN breaks the line there (gnuplot_script)
                lo = std::min(lo, at);
                hi = std::max(hi, at);
                if (!std::isfinite(e.mean)) continue;
                any_value = true;
                // The monodisperse point ends every distribution's line; drawn once.
                if (c->key.distribution == "mono" && line.second != *distributions.begin()) continue;
                Series p = Series::of("", SeriesStyle::errorbars, {at}, {e.mean}, {std::isfinite(e.se) ? e.se : 0.0});
                p.rgb = colour;
                p.point_type = marker(c->key.distribution, bernoulli);
                f.series.push_back(p);
            }
            Series l = Series::of("", SeriesStyle::lines, x, y);
            l.rgb = colour;
            l.dash = bernoulli ? 2 : 1;
            l.line_width = 1.5;
            f.series.push_back(l);
        }
    }
    if (!any_value) return Figure{};   // nothing measured (e.g. no Rayleigh fit in any case)
    std::set<double> ads;
    for (const auto& c : cases) ads.insert(c.key.ad);
    for (auto it = ads.rbegin(); it != ads.rend(); ++it) f.series.push_back(key_entry(style::ad_label(*it), SeriesStyle::points, 1, 7, pal.of_ad(*it)));
    std::set<std::string> drawn;
    for (const auto& c : cases) drawn.insert(c.key.distribution);
    for (const auto& d : drawn)
        f.series.push_back(key_entry(style::distribution_name(d) + (p_c ? ": ΣZ/Σn_b (filled)" + std::string(any_bernoulli ? ", Bernoulli (open)" : "") : ""),
                                     SeriesStyle::points, 1, marker(d, false), "#555555"));
    const double x0 = std::min(lo, 0.0) - 0.03, x1 = std::max(hi, 0.4) + 0.03;
    std::string marks;
    if (p_c) {
        f.series.push_back(reference_line(x0, x1, paper::p_c_nonadhesive, "paper: ≈ 0.41 non-adhesive", 4));
        f.series.push_back(reference_line(x0, x1, paper::p_c_ad12, "paper: ≈ 0.3 adhesive", 3));
        marks = "the paper's ≈ 0.41 non-adhesive (dash-dot) and ≈ 0.3 adhesive (dotted)";
    } else if (omega) {
        f.series.push_back(reference_line(x0, x1, paper::omega_nonadhesive_over_pi, "paper: ≈ 3.2π non-adhesive", 4));
        f.series.push_back(reference_line(x0, x1, paper::omega_ad12_over_pi, "paper: ≈ 2.2π at Ad = 12", 3));
        marks = "the paper's ≈ 3.2π non-adhesive (dash-dot) and ≈ 2.2π at Ad = 12 (dotted)";
    } else {
        f.series.push_back(reference_line(x0, x1, paper::rayleigh_ad12, "paper: 1.28 r_{p0} at Ad = 12", 3));
        marks = "the paper's 1.28 r_p0 at Ad = 12 (dotted)";
    }
    f.x_range = std::make_pair(x0, x1);
    f.key = "outside below center vertical maxcols 1 box";
    const std::string common = " Colour: Ad; marker: size distribution (the monodisperse case is the σ = 0 end of every line; Gaussian and "
                               "log-normal set 0.004 apart in σ). Black lines: " + marks + ". " + cases_sentence(s) + ".";
    if (p_c)
        f.caption = "The contact probability p_c of each case against its size variance σ (the paper's Fig. 5c), mean over seeds ± " + std::string(pooled_se_words) + ", in "
                    "both readings: the pooled ratio ΣZ/Σn_b (filled markers, solid lines) and the Bernoulli reading (⟨Z⟩ − z_min)/(⟨n_b⟩ − "
                    "z_min) that fitparams gives the model (open markers, dashed lines; drawn where z_min > 0, elsewhere the two are one)." +
                    common;
    else if (omega)
        f.caption = "⟨Ω_tot⟩/π of each case against its size variance σ, mean over seeds ± " + std::string(pooled_se_words) + " (not a figure of the paper: the model takes "
                    "one Ω*_tot per Ad whatever σ and distribution, which reads best here)." + common;
    else
        f.caption = "The scale of the Rayleigh law fitted to each case's gaps d_s (fitparams), in r_p0, against its size variance σ, "
                    "mean over seeds ± " + std::string(pooled_se_words) + " (not a figure of the paper, which reads the gap law as one per Ad whatever σ and "
                    "distribution, Fig. 6)." + common;
    return f;
}

Figure global_vs_ad_figure(const Study& s, GlobalQuantity q) {
    Figure f;
    const std::vector<CaseOverSeeds> cases = cases_over_seeds(s);
    if (cases.empty()) return f;
    const bool phi = q == GlobalQuantity::phi;
    const style::Palette pal = palette(s);
    f.xlabel = "Ad  (adhesion number; non-adhesive placed at 10^{-5})";
    f.ylabel = phi ? "φ  (global packing fraction, ΣV_p/ΣV_c)" : "⟨Z⟩  (contacts per particle)";
    f.log_x = true;
    std::set<std::pair<std::string, double>> sizes;
    for (const auto& c : cases) {
        const Estimate& e = phi ? c.phi_global : c.z_mean;
        const auto look = pal.of(c.key);
        // The two size distributions at one sigma a little apart, so that their error bars do not overlap.
        const double x = style::plot_ad(c.key.ad) * std::pow(1.15, style::distribution_side(c.key.distribution));
        Series p = Series::of("", SeriesStyle::errorbars, {x}, {e.mean}, {std::isfinite(e.se) ? e.se : 0.0});
        p.rgb = look.rgb;
        p.point_type = look.point_type;
        f.series.push_back(p);
        sizes.insert({c.key.distribution, c.key.sigma});
    }
    for (const auto& [d, sigma] : sizes)
        f.series.push_back(key_entry(style::size_label(d, sigma) + " (± SE)", SeriesStyle::points, 1, pal.point_type_of(d, sigma), "#555555"));
    const double x0 = 3e-6, x1 = 40;
    if (phi) {
        f.series.push_back(reference_line(x0, x1, literature::alp_phi, "adhesive loose packing, 1/8", 3));
        f.series.push_back(reference_line(x0, x1, literature::rlp_phi_lo, "random loose packing, 0.536–0.555", 4));
        f.series.push_back(reference_line(x0, x1, literature::rlp_phi_hi, "", 4));
        f.y_range = std::make_pair(0.0, 0.7);
    } else {
        f.series.push_back(reference_line(x0, x1, literature::alp_z, "adhesive loose packing, 2", 3));
        f.series.push_back(reference_line(x0, x1, literature::rlp_z, "random loose packing (frictional), 4", 4));
        f.y_range = std::make_pair(0.0, NAN);
    }
    f.x_range = std::make_pair(x0, x1);
    f.key = "outside below center vertical maxcols 1 box";
    f.caption = std::string(phi ? "The global packing fraction ΣV_p/ΣV_c of the bulk" : "The mean contact number ⟨Z⟩ of the bulk") +
                " against Ad (not a figure of the paper; its claims about global φ and Z read best here): one point per case, mean over "
                "its seeds ± " + std::string(pooled_se_words) + ", coloured by Ad, marker by size distribution and σ (Gaussian and log-normal set a little apart in "
                "Ad), the non-adhesive case at Ad = 10⁻⁵. Black lines: " +
                (phi ? "the adhesive loose packing limit 1/8 (dotted; Liu et al. 2015) and random loose packing, 0.536–0.555 "
                       "(dash-dot; Song, Wang & Makse 2008; Onoda & Liniger 1990)"
                     : "the adhesive loose packing limit 2 (dotted; Liu et al. 2015) and the isostatic random loose packing of "
                       "frictional spheres, 4 (dash-dot; Song, Wang & Makse 2008)") +
                ". " + cases_sentence(s) + ".";
    return f;
}

std::vector<DrawnFigure> draw_figures(const Study& s, const std::string& directory) {
    std::vector<DrawnFigure> made;
    const std::string dir = directory + "/";
    auto draw = [&](const Figure& f, const std::string& name) {
        if (render(f, dir + name)) made.push_back({dir + name, f.caption});
    };
    draw(profile_figure(s, ProfileQuantity::phi), "fig2_phi_local");
    draw(profile_figure(s, ProfileQuantity::z), "fig2_z_local");
    draw(profile_figure(s, ProfileQuantity::nb), "fig3_n_b");
    draw(omega_cdf_figure(s), "fig5a_omega_tot_cdf");
    draw(vs_ad_figure(s, AdPanel::omega), "fig5b_omega_tot_vs_ad");
    draw(vs_sigma_figure(s, SigmaPanel::p_c), "fig5c_p_c_vs_sigma");
    draw(vs_ad_figure(s, AdPanel::p_c), "fig5d_p_c_vs_ad");
    draw(ds_pdf_figure(s), "fig6_ds_pdf");
    draw(phi_pdf_figure(s), "fig7_phi_local_pdf");
    draw(global_vs_ad_figure(s, GlobalQuantity::phi), "extra_phi_global_vs_ad");
    draw(global_vs_ad_figure(s, GlobalQuantity::z), "extra_z_vs_ad");
    draw(vs_sigma_figure(s, SigmaPanel::omega), "extra_omega_tot_vs_sigma");
    draw(vs_sigma_figure(s, SigmaPanel::rayleigh), "extra_ds_scale_vs_sigma");
    if (!s.options.packing.empty()) {   // Fig. 1a: the packing ray-traced, coloured by r / r_p0 (lib/render).
        const io::Packing pk = io::read_packing(s.options.packing);
        io::Provenance provenance = s.provenance;
        provenance.input(pk.source, pk.sha256, pk.provenance);
        render::RenderOptions ro;
        ro.threads = int(std::max(1u, std::thread::hardware_concurrency()));
        render::render_packing(pk, ro, dir + "fig1a_packing.png", provenance.chain());
        made.push_back({dir + "fig1a_packing", "The packing " + s.options.packing + " (" + std::to_string(pk.size()) +
                                                   " spheres at their true radii, ray-traced by POV-Ray: cut-away view), coloured by r_p / r_p0."});
    }
    return made;
}

}  // namespace sizetopo::compare
