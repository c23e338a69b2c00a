// Case matching and the agreement of DEM and model: distances, profile errors, the table.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include "compare/study.hpp"
#include "core/error.hpp"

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

double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / double(v.size());
}

double phi_global(const DemCase& d) {
    double vp = 0, vc = 0;
    for (size_t i = 0; i < d.r.size(); ++i) {
        if (!(d.phi[i] > 0)) continue;
        const double v = d.r[i] * d.r[i] * d.r[i];
        vp += v;
        vc += v / d.phi[i];
    }
    return vc > 0 ? vp / vc : NAN;
}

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
    // An unconverged phi_global (ModelCase::phi_global_converged) is not a measurement: NaN.
    a.phi_global_model = model.phi_global_converged() ? model.phi_global : NAN;
    a.model_v_c_max_share = model.v_c_max_share;
    a.z_mean_dem = mean_of(dem.z);
    a.z_mean_model = model.z_mean;
    a.nb_mean_dem = mean_of(dem.nb);
    a.nb_mean_model = model.nb_mean;
    return a;
}

Agreement unmatched(const DemCase& c) {
    Agreement a;
    a.key = c.key;
    a.model_source = "none";
    a.n_runs = int(c.sources.size());
    a.n_particles = c.r.size();
    for (double* v : {&a.ks_phi, &a.w1_phi, &a.ks_nb, &a.w1_nb, &a.ks_z, &a.w1_z, &a.profile_phi, &a.profile_z, &a.profile_nb,
                      &a.phi_global_model, &a.z_mean_model, &a.nb_mean_model}) *v = NAN;
    a.phi_global_dem = phi_global(c);
    a.z_mean_dem = mean_of(c.z);
    a.nb_mean_dem = mean_of(c.nb);
    return a;
}

const ModelCase* match_model(const DemCase& d, const std::vector<ModelCase>& models) {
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

const ModelCase* match_variant(const DemCase& d, const std::vector<ModelCase>& variants) {
    for (auto& m : variants) if (m.ad_known && m.key == d.key) return &m;
    return nullptr;
}

namespace {
// A family of model runs beside the paper's model with our fitted parameters (the variant, the
// paper's own values): each run belongs to exactly its case, and a case may have none.
void agree_exactly(const Study& s, const std::vector<ModelCase>& runs, std::vector<const ModelCase*>& matched,
                   std::vector<Agreement>& rows, bool warn_missing, const char* what) {
    matched.clear();
    rows.clear();
    for (auto& c : s.cases) {
        const ModelCase* v = match_variant(c, runs);
        matched.push_back(v);
        if (v) rows.push_back(agree(c, *v, s.options.bin_width));
        else if (warn_missing && !runs.empty()) std::cerr << "compare: warning: no " << what << " run for DEM case " << c.key.legend() << "\n";
    }
    // A run that belongs to no case is not used: say so (a case with none may be expected, a run without one is not).
    for (const ModelCase& m : runs)
        if (std::find(matched.begin(), matched.end(), &m) == matched.end())
            std::cerr << "compare: warning: " << what << " run " << m.source << " (" << (m.ad_known ? m.key.legend() : "Ad unknown")
                      << ") matches no DEM case: not used\n";
}
}  // namespace

void compute_agreement(Study& s) {
    s.matched.clear();
    s.rows.clear();
    agree_exactly(s, s.variants, s.matched_variant, s.variant_rows, true, "variant");
    // The paper gives its values at Ad = 12 and non-adhesive only, so the other cases have none: no warning.
    agree_exactly(s, s.paper_models, s.matched_paper, s.paper_rows, false, "paper's values");
    for (auto& c : s.cases) {
        const ModelCase* m = match_model(c, s.models);
        s.matched.push_back(m);
        if (!m) std::cerr << "compare: warning: no model run for DEM case " << c.key.legend() << " (row left empty)\n";
        s.rows.push_back(m ? agree(c, *m, s.options.bin_width) : unmatched(c));
    }
    if (std::none_of(s.matched.begin(), s.matched.end(), [](auto* m) { return m != nullptr; }))
        data_error(s.options.model.front(), "no model run matches any DEM case");
}

io::CsvWriter agreement_table(const Study& s) {
    const auto fmt = [](double v) { return io::format_double(v); };
    io::CsvWriter table({"case", "distribution", "sigma", "ad", "n_runs", "n_particles", "model", "model_case", "distribution_matches",
                         "ks_phi", "w1_phi", "ks_nb", "w1_nb", "ks_z", "w1_z", "profile_rms_z_phi", "profile_rms_z_z",
                         "profile_rms_z_nb", "profile_bins", "phi_global_dem", "phi_global_model", "z_mean_dem", "z_mean_model",
                         "nb_mean_dem", "nb_mean_model", "model_kind", "model_v_c_max_share"});
    table.meta(s.provenance.csv_metadata());
    table.meta("unfinished_runs", unfinished_note(s) + (s.unfinished ? " (--allow-unfinished): a pipeline check, not results" : ""));
    auto row = [&](const Agreement& a, const ModelCase* m, const char* kind) {
        table.row({a.key.id(), a.key.distribution, fmt(a.key.sigma), fmt(a.key.ad), std::to_string(a.n_runs), std::to_string(a.n_particles),
                   a.model_source, m ? m->key.id() : "none", a.distribution_matches ? "yes" : "no", fmt(a.ks_phi),
                   fmt(a.w1_phi), fmt(a.ks_nb), fmt(a.w1_nb), fmt(a.ks_z), fmt(a.w1_z), fmt(a.profile_phi), fmt(a.profile_z),
                   fmt(a.profile_nb), std::to_string(a.profile_bins), fmt(a.phi_global_dem), fmt(a.phi_global_model),
                   fmt(a.z_mean_dem), fmt(a.z_mean_model), fmt(a.nb_mean_dem), fmt(a.nb_mean_model), kind, fmt(a.model_v_c_max_share)});
    };
    // The paper's model (its construction, our fitted parameters), then the variant's rows.
    for (size_t i = 0; i < s.rows.size(); ++i) row(s.rows[i], s.matched[i], "paper");
    for (size_t i = 0, k = 0; i < s.cases.size(); ++i)
        if (s.matched_variant[i]) row(s.variant_rows[k++], s.matched_variant[i], "variant");
    for (size_t i = 0, k = 0; i < s.cases.size(); ++i)
        if (s.matched_paper[i]) row(s.paper_rows[k++], s.matched_paper[i], "paper_values");
    return table;
}

}  // namespace sizetopo::compare
