// The Markdown report (report.hpp).
#include "compare/report.hpp"
#include <cstdlib>
#include <numeric>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include "compare/claims.hpp"
#include "compare/style.hpp"
#include "model/presets.hpp"

namespace sizetopo::compare {

namespace fs = std::filesystem;

namespace {
std::string num(double v, int digits = 4) { return style::shown(v, digits); }
std::string range_text(const std::vector<double>& v, int digits = 3) {
    double lo = INFINITY, hi = -INFINITY;
    for (double x : v) if (std::isfinite(x)) { lo = std::min(lo, x); hi = std::max(hi, x); }
    if (!std::isfinite(lo)) return "–";
    return num(lo, digits) == num(hi, digits) ? num(lo, digits) : num(lo, digits) + "–" + num(hi, digits);
}
std::string list_text(const std::set<std::string>& v) {
    std::string s;
    size_t k = 0;
    for (auto& x : v) s += (k++ ? (k == v.size() ? " and " : ", ") : "") + x;
    return s;
}
// "6–10 % below", "2–5 % above", or "−3 to +4 % off" for percentages.
std::string signed_range(const std::vector<double>& pct) {
    double lo = INFINITY, hi = -INFINITY;
    for (double x : pct) if (std::isfinite(x)) { lo = std::min(lo, x); hi = std::max(hi, x); }
    if (!std::isfinite(lo)) return "–";
    if (hi <= 0) return range_text({-hi, -lo}, 2) + " % below";
    if (lo >= 0) return range_text({lo, hi}, 2) + " % above";
    return num(lo, 2) + " to +" + num(hi, 2) + " % off";
}
bool is_under(const fs::path& p, const fs::path& dir) {
    const auto rel = p.lexically_relative(dir);
    return !rel.empty() && *rel.begin() != "..";
}

// The paper's own parameter values, from the presets granocentric-mc --paper-values takes them from.
std::string paper_values_text() {
    std::string words;
    for (const model::Preset& p : model::presets())
        words += std::string(words.empty() ? "" : "; ") + style::ad_label(p.ad) + ": Ω* = " + num(p.omega_star_over_pi) + "π, p_c = " +
                 num(p.p_c) + ", z_min = " + std::to_string(p.z_min) + ", gap law " + p.gap;
    return words;
}

// "- **DEM against the model:** ..." over agreement rows (nothing without rows with a model).
std::string against_model(const std::vector<Agreement>& rows, const std::string& model) {
    std::vector<double> ks, ks_nb, ks_z, crit_ratio, prof_phi, prof_z, prof_nb, dphi;
    size_t unconverged = 0;   // model runs whose phi_global one cell holds (ModelCase::phi_global_converged)
    for (const auto& a : rows) {
        if (!std::isfinite(a.ks_phi)) continue;
        ks.push_back(a.ks_phi);
        ks_nb.push_back(a.ks_nb);
        ks_z.push_back(a.ks_z);
        crit_ratio.push_back(a.ks_phi / (1.36 / std::sqrt(double(a.n_particles))));
        prof_phi.push_back(a.profile_phi);
        prof_z.push_back(a.profile_z);
        prof_nb.push_back(a.profile_nb);
        if (std::isfinite(a.phi_global_model)) dphi.push_back(100 * (a.phi_global_model / a.phi_global_dem - 1));
        unconverged += !phi_global_converged(a.model_v_c_max_share);
    }
    if (ks.empty()) return "";
    const std::string phi_text = dphi.empty() ? (unconverged ? "the model's global φ has not converged in any case" : "no global φ of the model")
                                              : "the model's global φ is " + signed_range(dphi) + " the DEM's";
    return "- **DEM against " + model + ":** the φ_local distributions are " + range_text(ks, 2) + " apart in KS distance (" +
           range_text(crit_ratio, 2) + " times what sampling noise alone would give), n_b " + range_text(ks_nb, 2) + " and Z " +
           range_text(ks_z, 2) + "; the size profiles differ by " + range_text(prof_phi, 2) + " (φ_local), " + range_text(prof_z, 2) +
           " (Z) and " + range_text(prof_nb, 2) + " (n_b) standard errors rms; " + phi_text +
           (unconverged && !dphi.empty() ? " (" + std::to_string(unconverged) + " case" + (unconverged > 1 ? "s" : "") +
                                               " left out: one model cell holds ≥ " + num(100 * max_cell_share) + " % of the volume, so the ratio ΣV_p/ΣV_c depends on the seed; docs/model.md)"
                                         : std::string()) + ".\n";
}

// Which parameter values describe our DEM better, the paper's or our fitted ones (both in the
// paper's construction): case by case, the smaller distance of each kind.
std::string fitted_or_paper_values(const Study& s) {
    struct Distance { const char* name; double Agreement::*of; };
    const Distance distances[] = {{"KS φ_local", &Agreement::ks_phi}, {"KS n_b", &Agreement::ks_nb}, {"KS Z", &Agreement::ks_z},
                                  {"profile φ_local", &Agreement::profile_phi}, {"profile Z", &Agreement::profile_z},
                                  {"profile n_b", &Agreement::profile_nb}};
    // (fitted, paper's values) of one case, per Ad: the paper's values differ between its Ad, and so do the answers.
    std::map<double, std::vector<std::pair<const Agreement*, const Agreement*>>> pairs_at;
    for (size_t i = 0, k = 0; i < s.cases.size() && i < s.matched_paper.size(); ++i) {
        if (!s.matched_paper[i]) continue;
        const Agreement& paper = s.paper_rows[k++];
        if (i < s.rows.size() && s.rows[i].distribution_matches && std::isfinite(s.rows[i].ks_phi))
            pairs_at[s.cases[i].key.ad].emplace_back(&s.rows[i], &paper);
    }
    if (pairs_at.empty()) return "";
    std::string per_ad;
    for (const auto& [ad, pairs] : pairs_at) {
        std::string words;
        for (const Distance& d : distances) {
            int fitted = 0, paper = 0;
            for (const auto& [f, p] : pairs) {
                if (!std::isfinite(f->*d.of) || !std::isfinite(p->*d.of)) continue;
                fitted += f->*d.of < p->*d.of;
                paper += p->*d.of < f->*d.of;
            }
            words += std::string(words.empty() ? "" : ", ") + d.name + " " + std::to_string(fitted) + " / " + std::to_string(paper);
        }
        per_ad += std::string(per_ad.empty() ? "" : "; ") + style::ad_label(ad) + " (" + std::to_string(pairs.size()) +
                  (pairs.size() == 1 ? " case" : " cases") + "): " + words;
    }
    return "- **Our fitted values or the paper's?** Both in the paper's construction, at each Ad the paper gives values for, the "
           "cases where each is the closer to the DEM (fitted / paper's): " + per_ad + ".\n";
}

std::string summary(const Study& s, const std::vector<Claim>& claims) {
    std::set<std::string> sizes, ads;
    std::set<double> ad_values;   // ordered by value, not by text
    std::set<int> seeds_per_case;
    size_t particles = 0;
    for (const auto& c : s.cases) {
        sizes.insert(style::size_label(c.key.distribution, c.key.sigma));
        ad_values.insert(c.key.ad);
        seeds_per_case.insert(int(c.sources.size()));
        particles += c.r.size();
    }
    std::vector<std::string> ad_text;
    for (double ad : ad_values) ad_text.push_back(style::ad_label(ad));
    std::string ads_joined;
    for (size_t k = 0; k < ad_text.size(); ++k) ads_joined += (k ? (k + 1 == ad_text.size() ? " and " : ", ") : "") + ad_text[k];
    (void)ads;
    std::string md = "## Summary\n\n";
    md += "- **What ran:** " + std::to_string(s.runs.size()) + " DEM runs in " + std::to_string(s.cases.size()) + " cases (" + list_text(sizes) +
          "; " + ads_joined + "), " + (*seeds_per_case.rbegin() == 1 ? std::string("one seed per case") :
          (seeds_per_case.size() == 1 ? std::to_string(*seeds_per_case.begin())
                                      : std::to_string(*seeds_per_case.begin()) + "–" + std::to_string(*seeds_per_case.rbegin())) +
              " seeds per case") + ", " +
          std::to_string(particles) + " bulk particles; " + std::to_string(s.models.size()) + " model runs" +
          (s.variants.empty() ? std::string() : ", " + std::to_string(s.variants.size()) + " of the variant with " + variant_name(s)) +
          (s.paper_models.empty() ? std::string() : ", " + std::to_string(s.paper_models.size()) + " at the paper's own values") + ".\n";
    if (*seeds_per_case.rbegin() == 1)
        md += "- **Errors:** each case has one seed, so no case has an across-seed standard error: a case's number agrees with the "
              "paper's within half its last digit and is undecided beyond it.\n";
    int agree = 0, partly = 0, differ = 0, open = 0;
    std::string numbers, shapes;
    std::map<Verdict, std::string> by_verdict;   // the shape claims of the packings, grouped
    int model_rows = 0;                           // the model's against the DEM: counted, named only where they hold
    std::string model_holding;
    for (const auto& c : claims) {
        if (c.verdict == Verdict::no_data) continue;
        const bool numeric = std::isfinite(c.expected);
        (c.verdict == Verdict::agrees || c.verdict == Verdict::holds ? agree
         : c.verdict == Verdict::partly                               ? partly
         : c.verdict == Verdict::undecided                            ? open
                                                                      : differ)++;
        if (numeric) numbers += "  - " + c.claim + ": ours " + c.ours + "; paper " + c.paper + " — **" + verdict_text(c.verdict) + "**\n";
        else if (c.of_model) {
            ++model_rows;
            if (c.verdict == Verdict::holds) model_holding += std::string(model_holding.empty() ? "" : "; ") + c.claim;
        } else by_verdict[c.verdict] += std::string(by_verdict[c.verdict].empty() ? "" : "; ") + c.claim;
    }
    for (auto& [v, list] : by_verdict) shapes += "  - **" + verdict_text(v) + ":** " + list + ".\n";
    if (model_rows)
        shapes += "  - **the model against the DEM** (its φ_local, n_b and Z_local distributions and size profiles; table below): " +
                  (model_holding.empty() ? "none of the " + std::to_string(model_rows) + " rows holds"
                                         : "holds: " + model_holding + "; the other rows of " + std::to_string(model_rows) + " do not") + ".\n";
    md += "- **The paper's claims** (table below): " + std::to_string(agree) + " agree or hold, " + std::to_string(partly) +
          " agree in part of their cases, " + std::to_string(differ) + " differ or do not hold, " + std::to_string(open) +
          " undecided; the others have no data here.\n" + numbers + shapes;
    md += against_model(s.rows, "the model");
    md += against_model(s.variant_rows, "the model variant with " + variant_name(s));
    md += against_model(s.paper_rows, "the model at the paper's own values (" + paper_values_text() + ")");
    md += fitted_or_paper_values(s);
    return md + "\n";
}

std::string claims_table(const std::vector<Claim>& claims) {
    std::string md = "## The paper's claims\n\nComputed from the data at every run of `compare` (a re-analysis regenerates them). "
                     "A case is one size distribution, σ and Ad; its value is the mean over its seeds ± its standard error, the seeds' "
                     "scatter pooled over the cases at its Ad (\"Cases over seeds\" below). A number of the "
                     "paper's is tested on each case it speaks of (ours: the mean of those cases ± the standard error across them, "
                     "their range and how many agree); **partly**: some of its cases agree, some differ.\n\n"
                     "| claim | paper | ours | verdict | rule |\n|---|---|---|---|---|\n";
    // Many rows share a rule (every number of the paper's is tested alike); each text is written once, under the table,
    // and a row names its number, so the table stays readable. claims.csv keeps the full rule in every row.
    std::vector<std::string> rules;
    for (const auto& c : claims) {
        auto at = std::find(rules.begin(), rules.end(), c.rule);
        if (at == rules.end()) at = rules.insert(rules.end(), c.rule);
        md += "| " + c.claim + " | " + c.paper + " | " + c.ours + " | **" + verdict_text(c.verdict) + "** | " +
              std::to_string(at - rules.begin() + 1) + " |\n";
    }
    md += "\nThe rules:\n\n";
    for (std::size_t i = 0; i < rules.size(); ++i) md += std::to_string(i + 1) + ". " + rules[i] + "\n";
    return md + "\n";
}

std::string agreement_section(const Study& s) {
    std::string md = "## Agreement of DEM and model\n\n"
        "How to read the distances. **KS** is the largest gap between the two cumulative distributions: KS = 0.2 means that at some "
        "value of φ_local (or n_b, Z) 20 % of the particles lie on one side in the DEM and not in the model. With n independent DEM "
        "particles against a much larger model sample, sampling noise alone gives KS below 1.36/√n in 95 % of cases (column "
        "\"KS 5 %\"; neighbouring particles are correlated, so the true noise is somewhat larger). **W1** (Wasserstein-1) is the "
        "mean shift that turns one distribution into the other, in the quantity's own units (0.03 in φ_local; 1 neighbour in n_b). "
        "**profile** is the rms over the size bins of (model − DEM)/SE of the DEM bin mean: about 1 is agreement within the DEM's "
        "statistical error, above 3 a real difference of shape or level.\n\n" +
        std::string(s.variant_rows.empty() ? "" : "Rows marked **variant**: the model variant whose ingredients are measured on the "
        "DEM cells (granocentric-mc --measured: neighbours drawn size-biased, the case's own gap histogram, z_min the fewest contacts "
        "of any bulk particle and p_c read at it; docs/model.md), beside the paper's construction with our fitted parameters.\n\n") +
        std::string(s.paper_rows.empty() ? "" : "Rows marked **paper's values**: the paper's construction at the paper's own values (" +
        paper_values_text() + "; granocentric-mc --paper-values), for the cases at those Ad.\n\n") +
        "| case | runs | KS φ | KS 5 % | W1 φ | KS n_b | W1 n_b | KS Z | W1 Z | profile φ | profile Z | profile n_b | φ_global DEM | φ_global model | ⟨Z⟩ DEM | ⟨Z⟩ model |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::pair<const Agreement*, std::string>> all;
    for (const auto& a : s.rows) all.emplace_back(&a, style::case_label(a.key));
    for (const auto& a : s.variant_rows) all.emplace_back(&a, style::case_label(a.key) + ", **variant**");
    for (const auto& a : s.paper_rows) all.emplace_back(&a, style::case_label(a.key) + ", **paper's values**");
    for (const auto& [row, label] : all)
        md += "| " + label + " | " + std::to_string(row->n_runs) + " | " + num(row->ks_phi) + " | " +
              num(1.36 / std::sqrt(double(std::max<size_t>(1, row->n_particles))), 2) + " | " + num(row->w1_phi) + " | " + num(row->ks_nb) + " | " +
              num(row->w1_nb) + " | " + num(row->ks_z) + " | " + num(row->w1_z) + " | " + num(row->profile_phi, 3) + " | " + num(row->profile_z, 3) + " | " +
              num(row->profile_nb, 3) + " | " + num(row->phi_global_dem) + " | " + num(row->phi_global_model) + " | " + num(row->z_mean_dem) + " | " +
              num(row->z_mean_model) + " |\n";
    // In words, per case: the worst of the three distributions.
    md += "\n";
    for (const auto& a : s.rows) {
        if (!std::isfinite(a.ks_phi)) { md += "- " + style::case_label(a.key) + ": no model run.\n"; continue; }
        const double crit = 1.36 / std::sqrt(double(a.n_particles));
        auto word = [&](double ks) { return ks <= crit ? "within sampling noise" : ks <= 3 * crit ? "close, beyond sampling noise" : "clearly different"; };
        const std::string global = std::isfinite(a.phi_global_model)
            ? std::string("the model's φ_global ") + (a.phi_global_model > a.phi_global_dem ? "above" : "below") + " the DEM's by " +
                  num(std::abs(a.phi_global_model - a.phi_global_dem), 2)
            : !phi_global_converged(a.model_v_c_max_share)
                ? "the model's φ_global not converged: one cell holds " + num(100 * a.model_v_c_max_share, 2) + " % of its volume"
                : std::string("no φ_global of the model");
        md += "- " + style::case_label(a.key) + ": φ_local " + word(a.ks_phi) + " (" + global + "), n_b " + word(a.ks_nb) + ", Z " + word(a.ks_z) + "; size profiles off by " + num(a.profile_phi, 2) + " (φ), " +
              num(a.profile_z, 2) + " (Z), " + num(a.profile_nb, 2) + " (n_b) SE rms.\n";
    }
    return md + "\n";
}
// Each quantity's seed scatter pooled per Ad (what the SEs over seeds are made of), with
// Bartlett's p for the cases' equal variance, so a reader can see whether pooling is fair.
std::string seed_scatter_table(const Study& s) {
    const std::vector<CaseOverSeeds> own = cases_over_seeds(s, SeedErrors::own);
    std::map<double, std::vector<const CaseOverSeeds*>> at_ad;
    for (const auto& c : own) at_ad[c.key.ad].push_back(&c);
    std::string md = "\nThe seeds' scatter (SD of one seed's value) pooled over the cases at each Ad, s_p² = Σ(n − 1)s²/Σ(n − 1), "
                     "with its degrees of freedom and Bartlett's p for equal scatter across those cases (a small p: the cases "
                     "scatter differently and the pooled SE is too narrow for some; the test is rough with one or two degrees of "
                     "freedom per case, and no verdict acts on it; no p where a case's seeds agree exactly or fewer than two cases "
                     "have two seeds; – where no case at that Ad has two). A case's SE is s_p/√n.\n\n| quantity |";
    for (const auto& [ad, members] : at_ad) md += " " + style::ad_label(ad) + " |";
    md += "\n|---|";
    for (size_t k = 0; k < at_ad.size(); ++k) md += "---|";
    md += "\n";
    for (const auto& q : case_quantities) {
        std::string row = "| " + std::string(q.name) + " |";
        bool any = false;
        for (const auto& [ad, members] : at_ad) {
            std::vector<Estimate> e;
            for (const auto* c : members) e.push_back(c->*q.field);
            const SeedScatter p = pooled_scatter(e);
            any = any || p.dof > 0;
            row += p.dof == 0 ? " – |"
                              : " " + num(p.sd, 2) + " (" + num(p.dof) + " dof" +
                                    (std::isfinite(p.equal_variance_p) ? ", p " + num(p.equal_variance_p, 2) : std::string()) + ") |";
        }
        if (any) md += row + "\n";  // (a quantity no run has, e.g. the true faces' shares of an old tess.h5, is left out)
    }
    return md;
}
}  // namespace

std::string compact_command(const std::string& command_line, const std::string& run_dir) {
    std::istringstream in(command_line);
    std::string token, out;
    const fs::path cwd = fs::current_path(), root = fs::absolute(run_dir).lexically_normal();
    bool first = true;
    while (in >> token) {
        std::string t = token;
        if (first) t = fs::path(token).filename().string();
        else if (token.find('/') != std::string::npos && token[0] != '-') {
            const fs::path p = fs::absolute(token).lexically_normal();
            if (is_under(p, root)) t = p.lexically_relative(root).string();
            else if (is_under(p, cwd)) t = p.lexically_relative(cwd).string();
        }
        out += (first ? "" : " ") + t;
        first = false;
    }
    return out;
}

std::string compact_provenance(const std::vector<io::ProvenanceRecord>& chain, const std::string& run_dir) {
    std::vector<std::string> order;
    std::map<std::string, std::pair<int, const io::ProvenanceRecord*>> seen;
    for (const auto& rec : chain) {
        const std::string key = rec.get("tool") + " " + rec.get("version");
        if (!seen.count(key)) { order.push_back(key); seen[key] = {0, &rec}; }
        seen[key].first++;
    }
    std::string md;
    for (const auto& key : order) {
        const auto& [n, rec] = seen[key];
        md += "- `" + rec->get("tool") + "` " + rec->get("version") + (n > 1 ? " ×" + std::to_string(n) + ", the first" : std::string()) + ": `" +
              compact_command(rec->get("command_line"), run_dir) + "`\n";
    }
    return md;
}

// Wall time per tool over the chain (each record once): deposit's own wall_time parameter (all of
// a resumed run's segments), else the record's wall_seconds; records without either are counted
// apart (older builds).
std::string stage_costs(const std::vector<io::ProvenanceRecord>& chain) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<double>> seconds;
    std::map<std::string, int> untimed;
    for (const auto& rec : chain) {
        const std::string tool = rec.get("tool");
        if (!seconds.count(tool) && !untimed.count(tool)) order.push_back(tool);
        std::string t = rec.get("param.wall_time");
        if (t.empty()) t = rec.get("wall_seconds");
        char* end = nullptr;
        const double v = t.empty() ? NAN : std::strtod(t.c_str(), &end);
        if (std::isfinite(v)) seconds[tool].push_back(v);
        else ++untimed[tool];
    }
    std::string md = "| stage | runs timed | total wall time | per run: median (range) | not timed |\n|---|---|---|---|---|\n";
    for (const auto& tool : order) {
        auto v = seconds[tool];
        std::sort(v.begin(), v.end());
        const double total = std::accumulate(v.begin(), v.end(), 0.0);
        const double median = v.empty() ? NAN : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
        md += "| " + tool + " | " + std::to_string(v.size()) + " | " + (v.empty() ? "–" : num(total) + " s") + " | " +
              (v.empty() ? "–" : num(median) + " s (" + num(v.front()) + "–" + num(v.back()) + " s)") + " | " +
              std::to_string(untimed[tool]) + " |\n";
    }
    return md;
}

std::string report_markdown(const Study& s, const std::vector<DrawnFigure>& figures) {
    const auto claims = evaluate_claims(s);
    const fs::path report_dir = fs::absolute(s.options.report).parent_path();
    // The run directory of the pipelines' layout (ROOT/compare/report.md) is ROOT.
    const fs::path run_dir = report_dir.filename() == "compare" ? report_dir.parent_path() : report_dir;

    std::string md = "# sizetopo study report\n\n";
    if (s.unfinished)
        md += "**A pipeline check, not results:** " + unfinished_note(s) +
              " (their deposits stopped before the rest criterion; used with --allow-unfinished).\n\n";
    md += summary(s, claims);
    md += claims_table(claims);

    md += "## Cases\n\nSize distributions: Gaussian and log-normal of standard deviation σ in units of the mean radius r_p0 "
          "(the paper's N and LN); Ad is the adhesion number, Ad = 0 the non-adhesive case.\n\n"
          "| case | runs (seeds) | bulk particles | model run |\n|---|---|---|---|\n";
    for (size_t i = 0; i < s.rows.size(); ++i)
        md += "| " + style::case_label(s.rows[i].key) + " | " + std::to_string(s.rows[i].n_runs) + " | " + std::to_string(s.rows[i].n_particles) + " | " +
              (s.matched[i] ? fs::path(s.matched[i]->source).filename().string() + (s.rows[i].distribution_matches ? "" : " (other distribution!)") : "none") +
              " |\n";
    {
        md += "\n## Cases over seeds\n\nEach run's own values (p_c and the Rayleigh scale by fitparams' code on that run alone), "
              "mean over the case's seeds ± standard error, " + std::string(pooled_se_words) + " (next table; no SE where no case at "
              "that Ad has two seeds).\n\n"
              "| case | seeds | ⟨Ω_tot⟩/π | p_c pooled | p_c Bernoulli | Rayleigh scale/r_p0 | φ_global | ⟨Z⟩ |\n|---|---|---|---|---|---|---|---|\n";
        auto pm = [](const Estimate& e) { return num(e.mean) + (std::isfinite(e.se) ? " ± " + num(e.se, 2) : std::string()); };
        const auto cases = cases_over_seeds(s);
        for (const auto& c : cases)
            md += "| " + style::case_label(c.key) + " | " + std::to_string(c.seeds) + " | " + pm(c.omega_over_pi) + " | " + pm(c.p_c_pooled) + " | " +
                  pm(c.p_c_bernoulli) + " | " + pm(c.rayleigh_scale) + " | " + pm(c.phi_global) + " | " + pm(c.z_mean) + " |\n";
        md += seed_scatter_table(s);
        if (std::any_of(cases.begin(), cases.end(), [](const CaseOverSeeds& c) { return c.cone_paper.n > 0; })) {
            md += "\n## The model's cone geometry on the DEM cells\n\nSteps (vi)–(vii) (Eqs. 5 and 7) applied to each bulk cell's own "
                  "neighbours, with their actual sizes and gaps, over the cell's tessellated φ_local (mean over the cells, then over "
                  "seeds ± " + std::string(pooled_se_words) + "): the model's geometry alone, free of its statistics. The paper's shares 4π Ω_i/Ω_tot; the true faces' solid "
                  "angles with the same circular caps (needs a tess.h5 with face solid angles); the occlusion variant's shares "
                  "(docs/model.md, \"The occlusion variant\"). 1 would be exact. Cells whose cones pass the sheet's asymptote are left out, as the model leaves them out of its φ; "
                  "\"(k runs)\" where fewer of the case's runs have the column.\n\n"
                  "| case | seeds | paper's shares | true faces' shares | occlusion shares |\n|---|---|---|---|---|\n";
            for (const auto& c : cases) {
                auto cell = [&](const Estimate& e) {
                    return e.n == 0 ? std::string("–") : pm(e) + (e.n < c.seeds ? " (" + std::to_string(e.n) + " runs)" : std::string());
                };
                md += "| " + style::case_label(c.key) + " | " + std::to_string(c.seeds) + " | " + cell(c.cone_paper) + " | " + cell(c.cone_faces) +
                      " | " + cell(c.cone_occlusion) + " |\n";
            }
        }
    }
    if (s.params) {
        const io::CsvTable& t = *s.params;
        auto col = [&](size_t r, const char* c, double scale = 1.0) { return t.has(c) ? num(t.number(r, c) * scale) : std::string("–"); };
        md += "\n## Fitted model parameters (fitparams)\n\np_c is the Bernoulli reading (⟨Z⟩ − z_min)/(⟨n_b⟩ − z_min) the model draws "
              "with; the pooled reading ΣZ/Σn_b beside it. SE: the group's own, across runs with two or more runs, else across particles "
              "(column \"SE over\"); pooled SE: the runs' scatter pooled over the groups at its Ad, s_p/√n_runs, as in the tables above, "
              "which the laws in Ad weigh by.\n\n"
              "| case | runs | particles | ⟨Ω_tot⟩/π | SE | pooled SE | p_c | SE | pooled SE | p_c pooled | z_min | d_s law | scale/r_p0 | SE over |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (size_t r = 0; r < t.rows.size(); ++r)
            md += "| " + style::case_label({t.text(r, "distribution"), t.number(r, "sigma"), t.number(r, "ad")}) + " | " + t.text(r, "n_runs") + " | " +
                  t.text(r, "n_particles") + " | " + col(r, "omega_tot_mean", 1 / M_PI) + " | " + col(r, "omega_tot_sem", 1 / M_PI) + " | " +
                  col(r, "omega_tot_sem_pooled", 1 / M_PI) + " | " + col(r, "p_c") + " | " + col(r, "p_c_sem") + " | " + col(r, "p_c_sem_pooled") +
                  " | " + col(r, "p_c_pooled") + " | " + (t.has("z_min") ? t.text(r, "z_min") : "–") +
                  " | " + t.text(r, "ds_model") + " | " + col(r, "ds_scale") + " | " + (t.has("sem_kind") ? t.text(r, "sem_kind") : "–") + " |\n";
        if (t.has("neighbour_bias") && t.has("z_min_measured") && t.has("p_c_measured")) {
            md += "\nThe measured ingredients of the variant (granocentric-mc --measured): the neighbours' size bias K (from the cells' "
                  "linear n_b(r) = a + b r, K = b/(a + b)), the fewest contacts of any bulk particle, and p_c read at that z_min.\n\n"
                  "| case | K | z_min measured | p_c at it |\n|---|---|---|---|\n";
            for (size_t r = 0; r < t.rows.size(); ++r)
                md += "| " + style::case_label({t.text(r, "distribution"), t.number(r, "sigma"), t.number(r, "ad")}) + " | " + col(r, "neighbour_bias") +
                      " | " + t.text(r, "z_min_measured") + " | " + col(r, "p_c_measured") + " |\n";
        }
    }
    if (s.laws) {
        const io::CsvTable& l = *s.laws;
        md += "\n## Laws in Ad (fitparams)\n\ny = a + b·exp(c·x), x = Ad or log10 Ad; ± one standard error.\n\n"
              "| quantity | subset | law | a | b | c | points | χ²/dof |\n|---|---|---|---|---|---|---|---|\n";
        auto pm = [&](size_t r, const char* c, const char* e) {
            return num(l.number(r, c)) + (l.has(e) ? " ± " + num(l.number(r, e), 2) : std::string());
        };
        for (size_t r = 0; r < l.rows.size(); ++r)
            md += "| " + (l.has("quantity") ? l.text(r, "quantity") : "") + " | " + (l.has("subset") ? l.text(r, "subset") : "") + " | " +
                  (l.has("formula") ? l.text(r, "formula") : l.text(r, "form")) + " | " + pm(r, "a", "a_err") + " | " + pm(r, "b", "b_err") + " | " +
                  pm(r, "c", "c_err") + " | " + (l.has("n_points") ? l.text(r, "n_points") : "") + " | " +
                  (l.has("chi2_red") ? num(l.number(r, "chi2_red"), 3) : "") + " |\n";
        md += "\nWith three points a three-coefficient law passes through every point (χ²/dof undefined): its coefficients describe, "
              "they do not test.\n";
    }
    md += "\n" + agreement_section(s);
    if (!figures.empty()) {
        md += "## Figures\n\n";
        int k = 0;
        for (const auto& f : figures) {
            const std::string name = fs::path(f.base).filename().string();
            md += "![" + name + "](" + fs::relative(fs::absolute(f.base + ".png"), report_dir).string() + ")\n\n**Figure " +
                  std::to_string(++k) + "** (`" + name + "`, SVG beside it). " + f.caption + "\n\n";
        }
    }
    md += "## Provenance\n\nEach tool once (×N: how many runs of it), paths relative to the run directory " + run_dir.filename().string() +
          "/; the whole chain, with every input's checksum, is in agreement.csv.\n\n";
    md += compact_provenance(s.provenance.chain(), run_dir.string());
    md += "\n## What it cost\n\nWall time of each stage on the machine that ran it, per run of the tool (deposit: its own wall_time, "
          "every segment of a resumed run; the others: their time when they wrote the output; compare: this report so far).\n\n";
    md += stage_costs(s.provenance.chain());
    return md;
}

}  // namespace sizetopo::compare
