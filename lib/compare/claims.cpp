// Per-run statistics and the paper's claims computed from them (claims.hpp). Rules and their
// sources are stated in each row and in docs/compare.md.
#include "compare/claims.hpp"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include "compare/distance.hpp"
#include "compare/style.hpp"
#include "core/error.hpp"
#include "fit/group_params.hpp"
#include "fit/run_input.hpp"
#include "io/h5.hpp"

namespace sizetopo::compare {

RunStats run_stats(const io::H5In& in, const DemCase& run) {
    RunStats s;
    // over the cells whose cones close (NaN: a cone past the sheet's asymptote), as the model
    // leaves flagged cells out of its phi statistics (docs/model.md, "Validity")
    s.cone_paper = across_runs(run.cone_paper).mean;
    s.cone_faces = across_runs(run.cone_faces).mean;
    s.cone_occlusion = across_runs(run.cone_occlusion).mean;
    s.key = run.key;
    s.source = run.sources.empty() ? std::string() : run.sources.front();
    s.n_particles = run.r.size();
    s.phi_global = phi_global(run);
    s.z_mean = mean_of(run.z);
    s.nb_mean = mean_of(run.nb);
    // The same numbers fitparams makes from this run alone (one piece of code for reading the run,
    // p_c and d_s). The grouping keys are compare's (fitparams' may be absent, e.g. no seed).
    try {
        fit::RunSample sample = fit::read_run_sample(in);
        sample.ad = run.key.ad;
        sample.sigma = run.key.sigma;
        sample.distribution = run.key.distribution;
        s.gaps = sample.gaps_over_r0;
        const auto g = fit::fit_groups({sample}, fit::GroupFitOptions{});
        s.omega_mean = g.front().omega_tot_mean;
        s.p_c_pooled = g.front().p_c_pooled;
        s.p_c_bernoulli = g.front().p_c_bernoulli;
        s.z_min = g.front().z_min;
        for (const auto& f : g.front().ds_fits)
            if (f.law == "rayleigh") s.rayleigh_scale = f.parameter;
    } catch (const Error& e) {
        std::cerr << "compare: warning: " << e.what() << " (its claims' values left out)\n";
    }
    return s;
}

std::string verdict_text(Verdict v) {
    switch (v) {
        case Verdict::agrees: return "agrees";
        case Verdict::differs: return "differs";
        case Verdict::partly: return "partly";
        case Verdict::holds: return "holds";
        case Verdict::fails: return "does not hold";
        case Verdict::undecided: return "undecided";
        case Verdict::no_data: return "no data";
    }
    return "";
}

Verdict numeric_verdict(const Estimate& ours, double expected, double rounding) {
    if (ours.n == 0) return Verdict::no_data;
    const double d = std::abs(ours.mean - expected);
    if (d <= rounding) return Verdict::agrees;  // whatever the SE: the rule below holds for any SE >= 0
    const Spread sp = spread_of(ours);
    if (!sp.known()) return Verdict::undecided;
    return d <= sp.half_width() + rounding ? Verdict::agrees : Verdict::differs;
}

namespace {
// Calls `f(i, j, se)` for each size bin the two profiles share (the same centre, >= `min_count`
// particles in both, a positive combined SE of the two means).
template <class F>
void for_each_shared_bin(const Profile& a, const Profile& b, double min_count, F&& f) {
    for (size_t i = 0; i < a.r.size(); ++i)
        for (size_t j = 0; j < b.r.size(); ++j) {
            if (std::abs(a.r[i] - b.r[j]) > 1e-9 * std::max(1.0, std::abs(a.r[i]))) continue;
            if (a.count[i] < min_count || b.count[j] < min_count) continue;
            const double se = std::hypot(a.sem[i], b.sem[j]);
            if (se > 0) f(i, j, se);
        }
}
}  // namespace

double profile_distance(const Profile& a, const Profile& b, double min_count, double* rms_difference) {
    double sum = 0, sum_d2 = 0;
    int bins = 0;
    for_each_shared_bin(a, b, min_count, [&](size_t i, size_t j, double se) {
        const double z = (a.mean[i] - b.mean[j]) / se;
        sum += z * z;
        sum_d2 += (a.mean[i] - b.mean[j]) * (a.mean[i] - b.mean[j]);
        ++bins;
    });
    if (rms_difference) *rms_difference = bins ? std::sqrt(sum_d2 / bins) : NAN;
    return bins ? std::sqrt(sum / bins) : NAN;
}

namespace {
// The size bins a weighted fit through a profile uses: >= 10 particles and a positive SEM (its
// weight 1/SEM²).
std::vector<size_t> fit_bins(const Profile& p) {
    std::vector<size_t> use;
    for (size_t k = 0; k < p.r.size(); ++k)
        if (p.count[k] >= 10 && p.sem[k] > 0) use.push_back(k);
    return use;
}
}  // namespace

double profile_bow(const Profile& p) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    double lo = INFINITY, hi = -INFINITY, scale = 0;
    int bins = 0;
    for (size_t k : fit_bins(p)) {
        scale = std::max(scale, std::abs(p.mean[k]));
        const double w = 1 / (p.sem[k] * p.sem[k]), x = p.r[k];
        const Eigen::Vector3d f(1, x, x * x);
        a += w * f * f.transpose();
        y += w * p.mean[k] * f;
        lo = std::min(lo, x), hi = std::max(hi, x);
        ++bins;
    }
    if (bins < 3) return NAN;
    const Eigen::Vector3d q = a.ldlt().solve(y);
    const double rise = std::abs(q[1] * (hi - lo) + q[2] * (hi * hi - lo * lo));
    return rise > 1e-9 * scale ? std::abs(q[2]) * (hi - lo) * (hi - lo) / 4 / rise : NAN;  // (a flat profile's rise is rounding)
}

namespace {
std::string num(double v, int digits = 3) { return style::shown(v, digits); }
using CasePick = std::function<bool(const CaseKey&)>;

// A number of the paper's against each case (distribution, σ, Ad) the claim speaks of, by the
// case's mean over its seeds ± its SE (the seeds' scatter pooled over the cases at its Ad). Runs of different cases are not repeats of one measurement:
// pooled, their SE would measure how the cases differ (σ moves ⟨Ω_tot⟩ and p_c at one Ad) and
// the study's mix of cases (nine σ at Ad = 12, one in between) would set the mean. The row agrees
// if every case agrees, partly if some agree and some differ, differs if none agrees and one
// differs, undecided otherwise. Its number is the mean of the case means, ± their SE (one case:
// its own SE over seeds; n: cases).
Claim numeric_claim(const Study& s, std::string claim, std::string paper_text, double expected, double rounding, const CasePick& which,
                    Estimate CaseOverSeeds::*field, const std::string& unit = "",
                    const std::string& tolerance = "") {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    c.expected = expected;
    struct Judged { const CaseOverSeeds* k; Estimate e; Verdict v; };
    std::vector<Judged> judged;
    const std::vector<CaseOverSeeds> cases = cases_over_seeds(s);
    for (const auto& k : cases) {
        if (!which(k.key)) continue;
        const Estimate& e = k.*field;
        const Verdict v = numeric_verdict(e, expected, rounding);
        if (v != Verdict::no_data) judged.push_back({&k, e, v});
    }
    const auto count = [&](Verdict v) { return int(std::count_if(judged.begin(), judged.end(), [v](const Judged& j) { return j.v == v; })); };
    const int agreeing = count(Verdict::agrees), differing = count(Verdict::differs), total = int(judged.size());
    c.n = total;
    c.verdict = total == 0                    ? Verdict::no_data
                : agreeing == total           ? Verdict::agrees
                : agreeing > 0 && differing > 0 ? Verdict::partly
                : differing > 0               ? Verdict::differs
                                              : Verdict::undecided;
    auto shown = [&](const Judged& j) {
        return num(j.e.mean) + unit + (std::isfinite(j.e.se) ? " ± " + num(j.e.se, 2) + unit : std::string()) + " (" +
               style::size_label(j.k->key.distribution, j.k->key.sigma) + (j.e.n == 1 ? ", 1 seed" : "") +
               ")";
    };
    if (total == 0) {
        c.ours = "–";
    } else {
        std::vector<double> means;
        for (const auto& j : judged) means.push_back(j.e.mean);
        const Estimate over = across_runs(means);
        c.value = over.mean;
        c.se = total == 1 ? judged.front().e.se : over.se;  // one case: its SE over seeds
        const auto [lo, hi] = std::minmax_element(judged.begin(), judged.end(), [](const Judged& a, const Judged& b) { return a.e.mean < b.e.mean; });
        const std::string off = " (" + std::string(over.mean >= expected ? "+" : "−") + num(std::abs(over.mean / expected - 1) * 100, 2) + " %)";
        if (total == 1) {
            c.ours = shown(*lo) + off + (lo->e.n == 1 ? std::string() : ", " + std::to_string(lo->e.n) + " seeds");  // (shown() marks 1 seed)
        } else {
            c.ours = num(over.mean) + unit + " ± " + num(over.se, 2) + unit + off + " over " + std::to_string(total) + " cases, " + shown(*lo) +
                     " to " + shown(*hi) + "; " + std::to_string(agreeing) + " of " + std::to_string(total) + " agree";
            if (const int open = total - agreeing - differing; open > 0)
                c.ours += ", " + std::to_string(differing) + " differ, " + std::to_string(open) +
                          " undecided (1 seed, beyond the paper's digit, no case at its Ad with two)";
            // A partial verdict names its smaller side, so a reader sees which cases it is.
            if (c.verdict == Verdict::partly) {
                const bool one_ad = std::all_of(judged.begin(), judged.end(), [&](const Judged& j) { return j.k->key.ad == judged.front().k->key.ad; });
                const Verdict named = agreeing <= differing ? Verdict::agrees : Verdict::differs;
                std::string list;
                for (const auto& j : judged)
                    if (j.v == named)
                        list += (list.empty() ? "" : "; ") + (one_ad ? style::size_label(j.k->key.distribution, j.k->key.sigma) : style::case_label(j.k->key));
                c.ours += std::string(named == Verdict::agrees ? " (agree: " : " (differ: ") + list + ")";
            }
        }
    }
    c.rule = "each case (distribution, σ, Ad), mean over its seeds ± SE from the seeds' scatter pooled over the cases at its Ad "
             "(SE = s_p/√n, Σ(n − 1) degrees of freedom): it agrees if |ours − paper| ≤ t SE (Student's t, 95 %, at those degrees of "
             "freedom) + " +
             (tolerance.empty() ? num(rounding) + unit + " (half the paper's last digit)" : tolerance) +
             " (within that digit whatever the SE; beyond it, undecided without an SE: no case at its Ad with two seeds); the row agrees if every case agrees, partly if "
             "some agree and some differ, differs if none agrees and one differs, undecided otherwise; ours: the mean of the cases ± SE "
             "across them (one case: its own)";
    return c;
}

// The profiles of the study's cases for one quantity.
std::vector<Profile> profiles(const Study& s, std::vector<double> DemCase::*field) {
    std::vector<Profile> p;
    for (const auto& c : s.cases) p.push_back(size_profile(c.r, c.*field, s.options.bin_width));
    return p;
}

// A weighted straight line mean = a + b r through a profile's bins with >= 10 particles (weights
// 1/SEM²): its coefficients and weighted R²; `bins` < 3 means no line.
struct Line {
    double a = NAN, b = NAN, r2 = NAN;
    int bins = 0;
};
Line weighted_line(const Profile& p) {
    Line l;
    const std::vector<size_t> use = fit_bins(p);
    l.bins = int(use.size());
    if (use.size() < 3) return l;
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t k : use) {
        const double w = 1 / (p.sem[k] * p.sem[k]);
        sw += w; sx += w * p.r[k]; sy += w * p.mean[k]; sxx += w * p.r[k] * p.r[k]; sxy += w * p.r[k] * p.mean[k];
    }
    l.b = (sw * sxy - sx * sy) / (sw * sxx - sx * sx);
    l.a = (sy - l.b * sx) / sw;
    const double ybar = sy / sw;
    double res = 0, tot = 0;
    for (size_t k : use) {
        const double w = 1 / (p.sem[k] * p.sem[k]);
        res += w * std::pow(p.mean[k] - l.a - l.b * p.r[k], 2);
        tot += w * std::pow(p.mean[k] - ybar, 2);
    }
    l.r2 = tot > 0 ? 1 - res / tot : 1.0;  // every bin at the mean: the flat line through them is exact
    return l;
}

// The gaps d_s / r_p0 of each case, its runs pooled (fitparams' sample: each pair once).
std::map<CaseKey, std::vector<double>> gaps_by_case(const Study& s) {
    std::map<CaseKey, std::vector<double>> out;
    for (const auto& r : s.runs) out[r.key].insert(out[r.key].end(), r.gaps.begin(), r.gaps.end());
    return out;
}

// The centre of the fullest bin of width w (from 0) of positive samples.
double histogram_mode(const std::vector<double>& x, double w) {
    std::map<long, long> count;
    for (double v : x) ++count[long(std::floor(v / w))];
    long best = 0, most = -1;
    for (const auto& [bin, n] : count)
        if (n > most) best = bin, most = n;
    return (double(best) + 0.5) * w;
}

// A claim about the law of the gaps at some Ad values, case by case (the gaps' law moves with σ,
// the row "independent of σ"; pooled, the study's mix of cases would set it): `test` decides one
// case's gaps and gives its two figures (`first`, `second`), shown per Ad as their ranges over
// the cases; holds when every case at those Ad passes, and names those that do not (where some do).
struct GapFinding { bool ok; double first, second; };
Claim gap_law_claim(const std::map<CaseKey, std::vector<double>>& gaps, std::string claim, std::string paper_text, const std::string& rule,
                    const std::function<bool(double ad)>& at, const std::function<GapFinding(const std::vector<double>&)>& test,
                    const std::function<std::string(double first_lo, double first_hi, double second_lo, double second_hi)>& describe) {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    struct AtAd { int cases = 0, ok = 0; double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY; std::string failing; };
    std::map<double, AtAd> by_ad;
    int ok = 0;
    for (const auto& [key, g] : gaps) {
        if (!at(key.ad) || g.empty()) continue;
        const GapFinding f = test(g);
        AtAd& a = by_ad[key.ad];
        ++a.cases;
        ++c.n;
        a.lo1 = std::min(a.lo1, f.first), a.hi1 = std::max(a.hi1, f.first);
        a.lo2 = std::min(a.lo2, f.second), a.hi2 = std::max(a.hi2, f.second);
        if (f.ok) ++a.ok, ++ok;
        else a.failing += (a.failing.empty() ? "" : "; ") + style::size_label(key.distribution, key.sigma) + " " + describe(f.first, f.first, f.second, f.second);
    }
    for (const auto& [ad, a] : by_ad) {
        c.ours += (c.ours.empty() ? "" : "; ") + style::ad_label(ad) + ": " + std::to_string(a.ok) + " of " + std::to_string(a.cases) +
                  (a.cases == 1 ? " case, " : " cases, ") + describe(a.lo1, a.hi1, a.lo2, a.hi2);
        if (a.ok > 0 && !a.failing.empty()) c.ours += " (not: " + a.failing + ")";  // (none passing: the ranges say it)
    }
    c.verdict = c.n == 0 ? Verdict::no_data : ok == c.n ? Verdict::holds : Verdict::fails;
    if (c.n == 0) c.ours = "–";
    c.rule = "each case's gaps (its runs pooled); holds if " + rule + " in every case at those Ad";
    return c;
}

// Largest (or smallest) distance(i, j) over the pairs of cases the predicate accepts (a NaN
// distance skips the pair); n = pairs.
std::pair<double, int> pair_distance(const Study& s, const std::function<double(size_t, size_t)>& distance,
                                     const std::function<bool(size_t, size_t)>& accept, bool largest, std::string* which = nullptr,
                                     std::pair<size_t, size_t>* at = nullptr) {
    double best = NAN;
    int pairs = 0;
    for (size_t i = 0; i < s.cases.size(); ++i)
        for (size_t j = i + 1; j < s.cases.size(); ++j) {
            if (!accept(i, j)) continue;
            const double d = distance(i, j);
            if (!std::isfinite(d)) continue;
            ++pairs;
            if (!std::isfinite(best) || (largest ? d > best : d < best)) {
                best = d;
                if (which) *which = style::case_label(s.cases[i].key) + " vs " + style::case_label(s.cases[j].key);
                if (at) *at = {i, j};
            }
        }
    return {best, pairs};
}

Claim same_curve_claim(const Study& s, std::string claim, std::string paper_text, const std::vector<Profile>& p,
                       const std::function<bool(size_t, size_t)>& accept, bool expect_same) {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    std::string which;
    std::pair<size_t, size_t> at;
    const auto [d, pairs] = pair_distance(s, [&](size_t i, size_t j) { return profile_distance(p[i], p[j]); }, accept, expect_same, &which, &at);
    c.n = pairs;
    c.value = d;
    if (pairs == 0) {
        c.verdict = Verdict::no_data;
        c.ours = "no pair of cases to compare";
    } else {
        c.verdict = (expect_same ? d <= 2 : d > 2) ? Verdict::holds : Verdict::fails;
        // The SE of a bin shrinks with the particles, so the distance alone cannot tell a small
        // difference measured on many particles from a large one; the rms difference in the
        // quantity's own units says how far apart the curves are.
        double rms = NAN;
        profile_distance(p[at.first], p[at.second], 10, &rms);
        c.ours = std::string(expect_same ? "largest" : "smallest") + " profile distance " + num(d) + " SE over " + std::to_string(pairs) +
                 (pairs == 1 ? " pair" : " pairs") + " (" + which + "; rms difference " + num(rms, 2) + ")";
    }
    c.rule = std::string("profile distance: rms over shared size bins (≥ 10 particles each) of the difference in combined SE; ") +
             (expect_same ? "holds if every pair ≤ 2" : "holds if every pair > 2");
    return c;
}

// A trend with Ad (the paper's Fig. 2 and 5 follow one size distribution through every Ad), so
// it is read within each case, a distribution and sigma at two Ad or more: pooling every sigma at
// Ad = 12 and non-adhesive against sigma = 0.4 alone in between would compare size
// distributions, not Ad. Each step from one Ad to the next larger is a fall or a rise beyond t
// combined SE (combined(): Welch's over the two Ad's pooled scatters; the known end's, widened,
// when the other is a single seed without one),
// or within that: a step with no SE at either end counts by its sign. Holds if every step
// of every case falls beyond t SE and `end_check` passes at each case's largest Ad; does not hold
// if a step rises beyond t SE or an end check fails; otherwise undecided. The text lists the cases with the most
// Ad values in full and counts the others, naming those that do not fall.
Claim monotone_claim(const Study& s, std::string claim, std::string paper_text, Estimate CaseOverSeeds::*field, const std::string& extra_rule,
                     const std::function<bool(double last)>& end_check, const std::string& unit = "") {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    // Per size distribution, per Ad (non-adhesive first): the case's estimate over its seeds, at
    // the Ad where a seed has a finite value.
    std::map<std::pair<std::string, double>, std::map<double, Estimate>> series;
    for (const auto& k : cases_over_seeds(s))
        if ((k.*field).n > 0) series[{k.key.distribution, k.key.sigma}][k.key.ad] = k.*field;
    std::size_t longest = 0;
    double largest_ad = -1;
    for (const auto& [size, e] : series)
        if (e.size() >= 2) longest = std::max(longest, e.size()), largest_ad = std::max(largest_ad, e.rbegin()->first);
    enum class Step { falls, unclear, rises };
    bool rises = false, unclear = false, ends_ok = true;
    int short_series = 0, short_falling = 0;
    std::vector<std::string> not_falling;
    std::vector<double> at_largest_ad;
    for (const auto& [size, e] : series) {
        if (e.size() < 2) continue;
        ++c.n;
        const std::string name = style::size_label(size.first, size.second);
        Step worst = Step::falls;
        std::string text;
        const Estimate* prev = nullptr;
        for (auto& [ad, est] : e) {
            text += (text.empty() ? "" : ", ") + style::ad_label(ad) + " " + num(est.mean) + unit +
                    (std::isfinite(est.se) ? " ± " + num(est.se, 2) + unit : std::string()) + (est.n == 1 ? " (1 seed)" : "");
            if (prev) {
                const double step = prev->mean - est.mean;
                const Spread sp = combined(*prev, est);
                const double w = sp.half_width();
                const Step k = sp.known() ? (step > w ? Step::falls : step < -w ? Step::rises : Step::unclear)
                                          : (step > 0 ? Step::falls : Step::rises);
                worst = std::max(worst, k);
                // Name the steps that decide the verdict, so a reader sees which one it is.
                if (k == Step::unclear) text += " (step within t SE)";
                if (k == Step::rises) text += sp.known() ? " (rises beyond t SE)" : " (rises; no SE)";
            }
            prev = &est;
        }
        rises = rises || worst == Step::rises;
        unclear = unclear || worst == Step::unclear;
        const bool end = end_check(e.rbegin()->second.mean);
        ends_ok = ends_ok && end;
        if (e.rbegin()->first == largest_ad) at_largest_ad.push_back(e.rbegin()->second.mean);
        if (e.size() == longest) {
            c.ours += (c.ours.empty() ? "" : "; ") + name + ": " + text;
        } else {
            ++short_series;
            if (worst == Step::falls && end) ++short_falling;
            else not_falling.push_back(name + (worst == Step::rises ? " rises" : worst == Step::unclear ? " within t SE" : " fails the end check"));
        }
    }
    if (c.n == 0) {
        c.verdict = Verdict::no_data;
        c.ours = s.runs.empty() ? "no runs" : "no case at two Ad";
    } else {
        if (short_series) {
            c.ours += "; " + std::to_string(short_series) + " more size distribution" + (short_series == 1 ? "" : "s") + " at fewer Ad: " +
                      std::to_string(short_falling) + " of " + std::to_string(short_series) + " falling";
            for (size_t i = 0; i < not_falling.size(); ++i) c.ours += (i ? ", " : " (") + not_falling[i];
            if (!not_falling.empty()) c.ours += ")";
        }
        c.value = mean_of(at_largest_ad);  // the cases that reach the study's largest Ad, there
        c.verdict = rises || !ends_ok ? Verdict::fails : unclear ? Verdict::undecided : Verdict::holds;
    }
    c.rule = "within each case (distribution and σ) at ≥ 2 Ad, mean over its seeds ± SE from the seeds' scatter pooled over the cases "
             "at each Ad, step by step as Ad grows; holds if every step of every case falls by > t combined SE (Student's t, 95 %, "
             "Welch's degrees of freedom; the known end's SE × √(1 + n) if the other is one seed without an SE; by its sign if neither "
             "has an SE)" +
             extra_rule + "; does not hold if a step rises by more" + (extra_rule.empty() ? "" : " or that check fails") +
             "; undecided otherwise";
    return c;
}

// A trend of a size profile with Ad, at every r (the paper's Fig. 2a: "⟨φ_local⟩(r) rises as Ad
// falls"): within each size distribution and σ, at each size bin two successive Ad share (≥ 10
// particles in both; the case's seeds pooled), the larger Ad's mean below the smaller's by more
// than 2 combined SE of the two bins. Holds if every such step falls by more, does not hold if
// one rises by more, undecided otherwise; its number is the smallest step in SE.
Claim profile_trend_claim(const Study& s, std::string claim, std::string paper_text, const std::vector<Profile>& p) {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    std::map<std::pair<std::string, double>, std::map<double, size_t>> series;  // (distribution, σ) → Ad → case
    for (size_t i = 0; i < s.cases.size(); ++i) series[{s.cases[i].key.distribution, s.cases[i].key.sigma}][s.cases[i].key.ad] = i;
    int steps = 0, falling = 0, rising = 0;
    std::string smallest;
    for (const auto& [size, by_ad] : series) {
        if (by_ad.size() < 2) continue;
        ++c.n;
        for (auto lo = by_ad.begin(), hi = std::next(lo); hi != by_ad.end(); ++lo, ++hi) {
            const Profile &a = p[lo->second], &b = p[hi->second];
            for_each_shared_bin(a, b, 10, [&](size_t i, size_t j, double se) {
                const double z = (a.mean[i] - b.mean[j]) / se;
                ++steps;
                falling += z > 2;
                rising += z < -2;
                if (!std::isfinite(c.value) || z < c.value) {
                    c.value = z;
                    smallest = style::size_label(size.first, size.second) + ", " + style::ad_label(lo->first) + " → " +
                               style::ad_label(hi->first) + " at r = " + num(a.r[i], 3) + " r_p0, " + num(a.count[i]) + " and " +
                               num(b.count[j]) + " particles";
                }
            });
        }
    }
    c.verdict = steps == 0 ? Verdict::no_data : rising > 0 ? Verdict::fails : falling == steps ? Verdict::holds : Verdict::undecided;
    c.ours = steps == 0 ? "no size bin shared by two Ad of one case"
                        : std::to_string(steps) + " steps of a size bin from one Ad to the next in " + std::to_string(c.n) + " size distributions: " +
                              std::to_string(falling) + " fall by > 2 SE, " + std::to_string(rising) + " rise by > 2 SE; the smallest step " +
                              num(c.value) + " SE (" + smallest + ")";
    c.rule = "within each case (distribution and σ) at ≥ 2 Ad, each size bin (≥ 10 particles at both Ad, seeds pooled) from one Ad to the "
             "next larger; holds if every such step falls by > 2 combined SE of the two bins, does not hold if one rises by more, "
             "undecided otherwise (so the sparsest bins, whose SEs are widest, decide it; the text gives the smallest step's particles)";
    return c;
}

// A model parameter the paper takes as set by Ad alone ("the model parameters <Omega_tot> and p_c
// can be readily accessed by estimating the Ad"): at each Ad, every pair of cases (sigma,
// distribution), each a mean over its seeds. `digit(ad)` is one unit of the paper's last digit
// there: two values that both print as the paper's (3.2π: 3.15π to 3.25π) can be that far apart.
Claim set_by_ad_claim(const Study& s, std::string claim, std::string paper_text, Estimate CaseOverSeeds::*field,
                      const std::function<double(double ad)>& digit, const std::string& digit_text, const std::string& unit = "") {
    Claim c;
    c.claim = std::move(claim);
    c.paper = std::move(paper_text);
    const std::vector<CaseOverSeeds> cases = cases_over_seeds(s);
    std::map<double, std::vector<const CaseOverSeeds*>> at_ad;
    for (const auto& k : cases) if (std::isfinite((k.*field).mean)) at_ad[k.key.ad].push_back(&k);
    bool fails = false, undecided = false;
    for (const auto& [ad, members] : at_ad) {
        if (members.size() < 2) continue;
        ++c.n;
        // Every pair is tested (two extremes with large SEs could hide two decisive inner cases);
        // the text names the two farthest apart.
        for (size_t i = 0; i < members.size(); ++i)
            for (size_t j = i + 1; j < members.size(); ++j) {
                const Estimate &x = members[i]->*field, &y = members[j]->*field;
                const double d = std::abs(x.mean - y.mean);
                const Spread sp = combined(x, y);
                if (d <= digit(ad)) continue;
                if (!sp.known()) undecided = true;
                else if (d > digit(ad) + sp.half_width()) fails = true;
            }
        const auto [lo, hi] = std::minmax_element(members.begin(), members.end(),
                                                  [&](auto* a, auto* b) { return (a->*field).mean < (b->*field).mean; });
        const Estimate &a = (*lo)->*field, &b = (*hi)->*field;
        const double spread = b.mean - a.mean;
        if (!std::isfinite(c.value) || spread > c.value) c.value = spread;
        auto shown = [&](const Estimate& e, const CaseOverSeeds& k) {
            return num(e.mean) + unit + (std::isfinite(e.se) ? " ± " + num(e.se, 2) + unit : std::string()) + " (" +
                   style::size_label(k.key.distribution, k.key.sigma) + ")";
        };
        c.ours += (c.ours.empty() ? "" : "; ") + style::ad_label(ad) + ": " + shown(a, **lo) + " to " + shown(b, **hi) + " over " +
                  std::to_string(members.size()) + " cases";
    }
    c.verdict = c.n == 0 ? Verdict::no_data : fails ? Verdict::fails : undecided ? Verdict::undecided : Verdict::holds;
    if (c.n == 0) c.ours = "no Ad with two cases";
    c.rule = "per Ad with ≥ 2 cases, every pair of case means (over seeds; the text names the two farthest apart); holds if each "
             "pair differs by ≤ t combined SE (the seeds' scatter pooled over the cases at that Ad; Student's t, 95 %, at the pool's "
             "degrees of freedom) + " + digit_text + " at every Ad; does not hold if a pair differs by more; "
             "undecided where a pair differs by more than that digit and there is no SE (no case at that Ad with two seeds)";
    return c;
}
}  // namespace

std::vector<CaseOverSeeds> cases_over_seeds(const Study& s, SeedErrors errors) {
    std::map<CaseKey, std::vector<const RunStats*>> by_case;
    for (const auto& r : s.runs) by_case[r.key].push_back(&r);
    std::vector<CaseOverSeeds> out;
    for (auto& [key, runs] : by_case) {
        CaseOverSeeds c;
        c.key = key;
        c.seeds = int(runs.size());
        auto est = [&](double RunStats::*f, double scale = 1.0) {
            std::vector<double> v;
            for (auto* r : runs) v.push_back(r->*f * scale);
            return across_runs(v);
        };
        c.omega_over_pi = est(&RunStats::omega_mean, 1 / M_PI);
        c.p_c_pooled = est(&RunStats::p_c_pooled);
        c.p_c_bernoulli = est(&RunStats::p_c_bernoulli);
        c.rayleigh_scale = est(&RunStats::rayleigh_scale);
        c.phi_global = est(&RunStats::phi_global);
        c.z_mean = est(&RunStats::z_mean);
        c.cone_paper = est(&RunStats::cone_paper);
        c.cone_faces = est(&RunStats::cone_faces);
        c.cone_occlusion = est(&RunStats::cone_occlusion);
        out.push_back(c);
    }
    if (errors == SeedErrors::own) return out;
    // Cases at one Ad share each quantity's pooled seed scatter (tags: Ad group × quantity).
    std::map<double, std::vector<CaseOverSeeds*>> at_ad;
    for (auto& c : out) at_ad[c.key.ad].push_back(&c);
    int pool = 0;
    for (auto& [ad, members] : at_ad)
        for (const auto& q : case_quantities) {
            std::vector<Estimate*> e;
            for (auto* c : members) e.push_back(&(c->*q.field));
            pool_seed_scatter(e, pool++);
        }
    return out;
}

io::CsvWriter claims_csv(const Study& s, const std::vector<Claim>& claims) {
    io::CsvWriter t({"claim", "paper", "paper_value", "ours_mean", "ours_se", "n", "verdict", "ours", "rule"});
    t.meta(s.provenance.csv_metadata());
    for (const auto& c : claims)
        t.row({c.claim, c.paper, io::format_double(c.expected), io::format_double(c.value), io::format_double(c.se), std::to_string(c.n),
               verdict_text(c.verdict), c.ours, c.rule});
    return t;
}

std::vector<Claim> evaluate_claims(const Study& s) {
    std::vector<Claim> out;
    const CasePick nonadh = [](const CaseKey& k) { return k.ad == 0; };
    const CasePick ad12 = [](const CaseKey& k) { return k.ad == 12; };
    out.push_back(numeric_claim(s, "⟨Ω_tot⟩, non-adhesive", "≈ 3.2π (jammed packings)", paper::omega_nonadhesive_over_pi, 0.05, nonadh,
                                &CaseOverSeeds::omega_over_pi, "π"));
    out.push_back(numeric_claim(s, "⟨Ω_tot⟩ at Ad = 12", "≈ 2.2π", paper::omega_ad12_over_pi, 0.05, ad12, &CaseOverSeeds::omega_over_pi, "π"));
    // Non-adhesive, z_min = 0 (fitparams: z_min = 2 from Ad > 0.48 on), so the Bernoulli reading
    // (⟨Z⟩ − z_min)/(⟨n_b⟩ − z_min) is the pooled one: one row for both.
    out.push_back(numeric_claim(s, "p_c non-adhesive, pooled ΣZ/Σn_b (= the Bernoulli reading, z_min = 0)", "≈ 0.41", paper::p_c_nonadhesive, 0.005,
                                nonadh, &CaseOverSeeds::p_c_pooled));
    out.push_back(numeric_claim(s, "p_c at Ad = 12, pooled ΣZ/Σn_b", "≈ 0.3", paper::p_c_ad12, 0.05, ad12, &CaseOverSeeds::p_c_pooled));
    out.push_back(numeric_claim(s, "p_c at Ad = 12, Bernoulli (z_min = 2), as fitparams", "≈ 0.3", paper::p_c_ad12, 0.05, ad12,
                                &CaseOverSeeds::p_c_bernoulli));
    out.push_back(numeric_claim(s, "d_s Rayleigh scale at Ad = 12", "1.28 r_p0", paper::rayleigh_ad12, 0.005, ad12, &CaseOverSeeds::rayleigh_scale,
                                " r_p0"));
    // The paper's Monte Carlo example at Ad = 12 (2.2π, 0.3, Rayleigh 1.28) is what it sets beside
    // its σ = 0.4 beds (Fig. 7; Fig. 1a is σ = 0.4 too), so the same numbers on those beds alone,
    // both distributions; the rows above take every σ at Ad = 12, as "set by Ad" would allow.
    const CasePick ad12_sigma04 = [](const CaseKey& k) { return k.ad == 12 && std::abs(k.sigma - 0.4) < 1e-9; };
    out.push_back(numeric_claim(s, "⟨Ω_tot⟩ at Ad = 12, σ = 0.4 (both distributions)", "≈ 2.2π", paper::omega_ad12_over_pi, 0.05,
                                ad12_sigma04, &CaseOverSeeds::omega_over_pi, "π"));
    out.push_back(numeric_claim(s, "p_c at Ad = 12, σ = 0.4 (both distributions), pooled ΣZ/Σn_b", "≈ 0.3", paper::p_c_ad12, 0.05, ad12_sigma04,
                                &CaseOverSeeds::p_c_pooled));
    out.push_back(numeric_claim(s, "p_c at Ad = 12, σ = 0.4 (both distributions), Bernoulli (z_min = 2), as fitparams", "≈ 0.3", paper::p_c_ad12, 0.05,
                                ad12_sigma04, &CaseOverSeeds::p_c_bernoulli));
    out.push_back(numeric_claim(s, "d_s Rayleigh scale at Ad = 12, σ = 0.4 (both distributions)", "1.28 r_p0", paper::rayleigh_ad12, 0.005, ad12_sigma04,
                                &CaseOverSeeds::rayleigh_scale, " r_p0"));
    // "around 0.3 for the adhesive particles, slightly different between Ad": every adhesive case.
    const CasePick adhesive = [](const CaseKey& k) { return k.ad > 0; };
    out.push_back(numeric_claim(s, "p_c, adhesive (every case at Ad > 0), pooled ΣZ/Σn_b", "≈ 0.3, slightly different between Ad (Fig. 5c)",
                                paper::p_c_ad12, 0.05, adhesive, &CaseOverSeeds::p_c_pooled));
    out.push_back(numeric_claim(s, "p_c, adhesive (every case at Ad > 0), Bernoulli, as fitparams", "≈ 0.3, slightly different between Ad (Fig. 5c)",
                                paper::p_c_ad12, 0.05, adhesive, &CaseOverSeeds::p_c_bernoulli));
    out.push_back(monotone_claim(s, "⟨Ω_tot⟩ falls as Ad grows", "from ≈ 3.2π (non-adhesive) to ≈ 2.2π (Fig. 5b)", &CaseOverSeeds::omega_over_pi, "",
                                 [](double) { return true; }, "π"));
    {
        // The model draws neighbours until one constant Omega*_tot (the paper, after Clusel et al.
        // 2009 and Newhall et al. 2011): a <Omega_tot> that changes with r biases n_b(r).
        Claim c;
        c.claim = "⟨Ω_tot⟩ does not depend on the particle radius";
        c.paper = "independent of r (the model's constant Ω*_tot)";
        int flat = 0, fitted = 0;
        double worst = NAN;
        std::string where;
        for (const auto& dc : s.cases) {
            const Line l = weighted_line(size_profile(dc.r, dc.omega, s.options.bin_width));
            if (l.bins < 3) continue;
            // Over the middle 90 % of the radii: the bins with >= 10 particles would reach further
            // out with more seeds and make the same slope a larger change.
            std::vector<double> r;  // the particles the profile holds (a NaN Ω is left out there)
            for (size_t k = 0; k < dc.r.size(); ++k)
                if (std::isfinite(dc.omega[k])) r.push_back(dc.r[k]);
            const auto at = [&](double q) {
                auto it = r.begin() + std::ptrdiff_t(q * double(r.size() - 1));
                std::nth_element(r.begin(), it, r.end());
                return *it;
            };
            const double r_lo = at(0.05), r_hi = at(0.95);
            const double change = std::abs(l.b) * (r_hi - r_lo) / across_runs(dc.omega).mean;  // (NaN Ω skipped, as in the profile)
            ++fitted;
            flat += change <= 0.05;
            if (!std::isfinite(worst) || change > worst) worst = change, where = style::case_label(dc.key);
        }
        c.n = fitted;
        c.value = worst;
        c.verdict = fitted == 0 ? Verdict::no_data : flat == fitted ? Verdict::holds : Verdict::fails;
        c.ours = fitted ? std::to_string(flat) + " of " + std::to_string(fitted) + " cases flat; largest change " + num(worst * 100, 2) +
                              " % (" + where + ")"
                        : "–";
        c.rule = "weighted straight line through the size bins (≥ 10 particles); holds if it changes by ≤ 5 % of ⟨Ω_tot⟩ "
                 "between the 5th and 95th percentiles of the radii in every case";
        out.push_back(c);
    }
    out.push_back(set_by_ad_claim(s, "⟨Ω_tot⟩ set by Ad alone, whatever σ and distribution",
                                  "one value per Ad: \"readily accessed by estimating the Ad\" (Fig. 5b)", &CaseOverSeeds::omega_over_pi,
                                  [](double) { return 0.1; }, "0.1π (one unit of the paper's last digit)", "π"));
    out.push_back(set_by_ad_claim(s, "p_c (pooled ΣZ/Σn_b) set by Ad alone, whatever σ and distribution",
                                  "one value per Ad: \"readily accessed by estimating the Ad\" (Fig. 5c, d)", &CaseOverSeeds::p_c_pooled,
                                  [](double ad) { return ad == 0 ? 0.01 : 0.1; },
                                  "one unit of the paper's last digit (0.01 non-adhesive, ≈ 0.41; 0.1 adhesive, ≈ 0.3)"));
    const auto gaps = gaps_by_case(s);
    const PiecewiseCdf uniform = PiecewiseCdf::from_histogram({0.0, 1.0}, {1.0});
    const auto range = [](double lo, double hi, int digits, double scale = 1) {
        return lo == hi ? num(lo * scale, digits) : num(lo * scale, digits) + "–" + num(hi * scale, digits);
    };
    out.push_back(gap_law_claim(
        gaps, "d_s: a peak near r_p0, gone beyond 4 r_p0, at Ad = 12 and 2.4", "peak at d_s = r_p0, decays to zero after 4 r_p0 (Fig. 6a, b)",
        "the fullest bin of 0.1 r_p0 is within 0.5–1.5 r_p0 and < 5 % of the gaps exceed 4 r_p0",
        [](double ad) { return ad == 12 || ad == 2.4; },
        [](const std::vector<double>& g) {
            const double mode = histogram_mode(g, 0.1);
            const double beyond = double(std::count_if(g.begin(), g.end(), [](double x) { return x > 4; })) / double(g.size());
            return GapFinding{mode >= 0.5 && mode <= 1.5 && beyond < 0.05, mode, beyond};
        },
        [&](double m_lo, double m_hi, double b_lo, double b_hi) {
            return "peak at " + range(m_lo, m_hi, 3) + " r_p0, " + range(b_lo, b_hi, 2, 100) + " % beyond 4 r_p0";
        }));
    out.push_back(gap_law_claim(
        gaps, "d_s: uniform on [0, r_p0] at Ad ≤ 0.48 and non-adhesive", "almost constant on 0–r_p0, drops to zero beyond r_p0 (Fig. 6c, d)",
        "≥ 90 % are ≤ r_p0 and those are within KS 0.1 of uniform on [0, r_p0]", [](double ad) { return ad <= 0.48; },
        [&uniform](const std::vector<double>& g) {
            std::vector<double> inside;
            for (double x : g) if (x <= 1) inside.push_back(x);
            const double share = double(inside.size()) / double(g.size());
            const double ks = inside.empty() ? 1.0 : ks_distance(PiecewiseCdf::from_samples(inside), uniform);
            return GapFinding{share >= 0.9 && ks <= 0.1, share, ks};
        },
        [&](double s_lo, double s_hi, double k_lo, double k_hi) {
            return range(s_lo, s_hi, 3, 100) + " % ≤ r_p0, KS to uniform " + range(k_lo, k_hi, 2);
        }));
    {
        Claim c;
        c.claim = "d_s distribution at one Ad independent of σ and distribution";
        c.paper = "PDFs for the same Ad almost identical (Fig. 6)";
        std::string which;
        const auto [worst, pairs] = pair_distance(
            s,
            [&](size_t i, size_t j) {
                const auto &a = gaps.at(s.cases[i].key), &b = gaps.at(s.cases[j].key);
                return a.empty() || b.empty() ? NAN : ks_distance(PiecewiseCdf::from_samples(a), PiecewiseCdf::from_samples(b));
            },
            [&](size_t i, size_t j) { return s.cases[i].key.ad == s.cases[j].key.ad; }, true, &which);
        c.n = pairs;
        c.value = worst;
        c.verdict = c.n == 0 ? Verdict::no_data : worst <= 0.05 ? Verdict::holds : Verdict::fails;
        c.ours = c.n == 0 ? "no pair of cases at one Ad" : "largest KS " + num(worst, 2) + " over " + std::to_string(c.n) +
                                                              (c.n == 1 ? " pair (" : " pairs (") + which + ")";
        c.rule = "two-sample KS distance of the gaps of every pair of cases at one Ad; holds if every pair ≤ 0.05";
        out.push_back(c);
    }

    // Shapes of the size profiles (Figs. 2 and 3).
    const auto nb = profiles(s, &DemCase::nb), phi = profiles(s, &DemCase::phi), z = profiles(s, &DemCase::z);
    {
        Claim c;
        c.claim = "⟨n_b⟩(r) quasi-linear";
        c.paper = "quasi-linear in r (Fig. 3)";
        int linear = 0, fitted = 0;
        double worst = NAN, most_bowed = NAN;
        std::string bowed_case;
        for (size_t i = 0; i < nb.size(); ++i) {
            const Line l = weighted_line(nb[i]);
            if (l.bins < 3) continue;
            ++fitted;
            if (l.r2 >= 0.95) ++linear;
            if (!std::isfinite(worst) || l.r2 < worst) worst = l.r2;
            const double b = profile_bow(nb[i]);
            if (std::isfinite(b) && !(b <= most_bowed)) most_bowed = b, bowed_case = style::case_label(s.cases[i].key);
        }
        c.n = fitted;
        c.value = worst;
        c.verdict = fitted == 0 ? Verdict::no_data : linear == fitted ? Verdict::holds : Verdict::fails;
        c.ours = fitted ? std::to_string(linear) + " of " + std::to_string(fitted) + " cases linear; lowest weighted R² " + num(worst) +
                              (std::isfinite(most_bowed) ? "; most bowed " + bowed_case + ": its parabola departs from its chord by " +
                                                               num(most_bowed * 100, 2) + " % of the rise" : std::string())
                        : "–";
        c.rule = "weighted straight line through the size bins (≥ 10 particles); holds if weighted R² ≥ 0.95 in every case (R² hides "
                 "curvature: a profile ∝ r² over 0.45–2.15 r_p0 has R² 0.97; the text gives the largest bow, a weighted parabola's "
                 "departure from its chord over the rise, 16 % for that r²)";
        out.push_back(c);
    }
    out.push_back(same_curve_claim(s, "⟨n_b⟩(r) independent of distribution, σ and Ad", "one curve (Fig. 3)", nb,
                                   [](size_t, size_t) { return true; }, true));
    out.push_back(same_curve_claim(s, "⟨φ_local⟩(r): one curve per Ad whatever σ and distribution", "one curve per Ad (Fig. 2a)", phi,
                                   [&](size_t i, size_t j) { return s.cases[i].key.ad == s.cases[j].key.ad; }, true));
    // Ad = 0.015 against non-adhesive: each size distribution against itself (a profile depends on
    // σ, the row above; across σ the pair would measure σ, not Ad).
    const auto low_ad_pair = [&](size_t i, size_t j) {
        const CaseKey &a = s.cases[i].key, &b = s.cases[j].key;
        return a.distribution == b.distribution && a.sigma == b.sigma && ((a.ad == 0 && b.ad == 0.015) || (b.ad == 0 && a.ad == 0.015));
    };
    // "Close" wants a scale: the same size distribution's step from Ad = 0.015 to the next Ad, 0.48.
    const auto same_size = [&](Claim c, const std::vector<Profile>& p) {
        c.rule = "pairs of one distribution and σ; " + c.rule;
        std::string scale;
        for (size_t i = 0; i < s.cases.size(); ++i)
            for (size_t j = 0; j < s.cases.size(); ++j) {
                const CaseKey &a = s.cases[i].key, &b = s.cases[j].key;
                if (a.distribution != b.distribution || a.sigma != b.sigma || a.ad != 0.015 || b.ad != 0.48) continue;
                double rms = NAN;
                const double d = profile_distance(p[i], p[j], 10, &rms);
                scale += (scale.empty() ? "" : ", ") + style::size_label(a.distribution, a.sigma) + " " + num(d) + " SE (rms difference " +
                         num(rms, 2) + ")";
            }
        if (!scale.empty()) c.ours += "; for scale, Ad = 0.015 to Ad = 0.48 of one distribution and σ: " + scale;
        return c;
    };
    out.push_back(same_size(same_curve_claim(s, "⟨φ_local⟩(r): Ad = 0.015 close to non-adhesive", "quite close (Fig. 2a)", phi, low_ad_pair, true), phi));
    // (The global φ falling with Ad is the row "global φ falls towards 1/8" below.)
    out.push_back(profile_trend_claim(s, "⟨φ_local⟩(r) rises as Ad falls, at every r", "⟨φ_local⟩(r) rises as Ad falls (Fig. 2a)", phi));
    out.push_back(same_curve_claim(s, "⟨Z_local⟩(r): one curve for all Ad ≥ 0.48", "one curve (Fig. 2b)", z,
                                   [&](size_t i, size_t j) { return s.cases[i].key.ad >= 0.48 && s.cases[j].key.ad >= 0.48; }, true));
    out.push_back(same_curve_claim(s, "⟨Z_local⟩(r): non-adhesive a separate branch", "separate from Ad ≥ 0.48 (Fig. 2b)", z,
                                   [&](size_t i, size_t j) {
                                       const double a = s.cases[i].key.ad, b = s.cases[j].key.ad;
                                       return (a == 0 && b >= 0.48) || (b == 0 && a >= 0.48);
                                   }, false));
    out.push_back(same_size(same_curve_claim(s, "⟨Z_local⟩(r): Ad = 0.015 close to non-adhesive", "close (Fig. 2b)", z, low_ad_pair, true), z));
    // Global values against the adhesive loose packing (ALP) limits phi = 1/8, Z = 2 (Liu et al.
    // 2015, the paper's ref. Liu15) and random loose packing (Onoda & Liniger 1990: 0.555; Song,
    // Wang & Makse 2008: 0.536).
    out.push_back(monotone_claim(s, "global φ falls towards 1/8 (ALP) as Ad grows", "φ → 1/8 as Ad grows", &CaseOverSeeds::phi_global,
                                 ", and each case's φ at its largest Ad > 1/8", [](double last) { return last > literature::alp_phi; }));
    out.push_back(monotone_claim(s, "⟨Z⟩ falls towards 2 (ALP) as Ad grows", "Z → 2 as Ad grows", &CaseOverSeeds::z_mean,
                                 ", and each case's ⟨Z⟩ at its largest Ad > 2", [](double last) { return last > literature::alp_z; }));
    {
        constexpr double mid = 0.5 * (literature::rlp_phi_lo + literature::rlp_phi_hi), half = 0.5 * (literature::rlp_phi_hi - literature::rlp_phi_lo);
        out.push_back(numeric_claim(s, "global φ, non-adhesive, vs random loose packing", "near RLP, 0.536–0.555", mid, half, nonadh,
                                    &CaseOverSeeds::phi_global, "", num(half, 2) + " (half the span of the two RLP values, about " + num(mid, 4) + ")"));
    }
    // Model against DEM, per quantity: the KS distance against its 5 % value for n independent particles.
    struct Quantity { const char* name; double Agreement::*ks; double Agreement::*profile; const char* paper_distribution; const char* paper_profile; };
    const Quantity quantities[] = {
        {"φ_local", &Agreement::ks_phi, &Agreement::profile_phi, "fairly good agreement (Fig. 7)", "model lines on the DEM points (Fig. 2a)"},
        {"n_b", &Agreement::ks_nb, &Agreement::profile_nb, "not shown in the paper", "model lines on the DEM points (Fig. 3)"},
        {"Z_local", &Agreement::ks_z, &Agreement::profile_z, "not shown in the paper", "model lines on the DEM points (Fig. 2b)"}};
    // The paper's construction with our fitted values, and (where there are such runs) with the paper's own values,
    // which are what its figures draw (Fig. 7: 2.2π, 0.3, Rayleigh 1.28 at Ad = 12).
    struct Family { const std::vector<Agreement>* rows; const char* name; };
    std::vector<Family> families{{&s.rows, "model vs DEM"}};
    if (!s.paper_rows.empty()) families.push_back({&s.paper_rows, "model at the paper's values vs DEM"});
    for (const Family& family : families)
    for (const Quantity& q : quantities) {
        Claim c;
        c.claim = std::string(family.name) + ": ⟨" + q.name + "⟩(r) profiles";
        c.of_model = true;
        c.paper = q.paper_profile;
        int ok = 0, n = 0;
        double worst = 0;
        for (const auto& a : *family.rows) {
            if (!std::isfinite(a.*q.profile) || !a.distribution_matches) continue;  // a model of another case says nothing of this one
            ++n;
            ok += a.*q.profile <= 2;
            worst = std::max(worst, a.*q.profile);
        }
        c.n = n;
        c.value = worst;
        c.verdict = n == 0 ? Verdict::no_data : ok == n ? Verdict::holds : Verdict::fails;
        c.ours = n ? std::to_string(ok) + " of " + std::to_string(n) + " cases within 2 SE rms; worst " + num(worst, 2) + " SE" : "–";
        c.rule = "profile error (rms over size bins of (model − DEM)/SE) ≤ 2 in every case";
        out.push_back(c);
    }
    for (const Family& family : families)
    for (const Quantity& q : quantities) {
        Claim c;
        c.claim = std::string(family.name) + ": " + q.name + " distributions";
        c.of_model = true;
        c.paper = q.paper_distribution;
        int ok = 0, n = 0;
        double worst = 0;
        for (const auto& a : *family.rows) {
            if (!std::isfinite(a.*q.ks) || a.n_particles == 0 || !a.distribution_matches) continue;
            ++n;
            const double crit = 1.36 / std::sqrt(double(a.n_particles));
            ok += a.*q.ks <= crit;
            worst = std::max(worst, a.*q.ks / crit);
        }
        c.n = n;
        c.value = worst;
        c.verdict = n == 0 ? Verdict::no_data : ok == n ? Verdict::holds : Verdict::fails;
        c.ours = n ? std::to_string(ok) + " of " + std::to_string(n) + " cases within sampling noise; worst KS " + num(worst, 2) +
                         "× its 5 % critical value"
                   : "–";
        c.rule = "KS ≤ 1.36/√n (5 % level, n bulk particles; optimistic, neighbours are correlated) in every case";
        out.push_back(c);
    }
    return out;
}

}  // namespace sizetopo::compare
