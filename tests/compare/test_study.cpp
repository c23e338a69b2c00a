// compare end to end on constructed inputs with known answers: a DEM case whose distributions are
// the model's shifted by known amounts; the agreement table must give those distances.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include "compare/figure.hpp"
#include "compare/study.hpp"
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"

using namespace sizetopo;
using namespace sizetopo::compare;

namespace {
std::string dir() { return ::testing::TempDir(); }

// A local.h5 with n bulk particles: phi uniform on [lo, lo + 0.2] (evenly spaced), n_b and Z
// alternating between two values, one excluded particle that must be ignored.
// Every particle has one contact and one gap, by default 0.5 + (i mod 10)/10 r_p0.
// `gap(u)` gives the non-contact gap d_s / r_p0 of particle i at u = (i + 0.5) / (n + 1) (a quantile
// function: the gaps then follow its distribution); `omega(r)` its Omega_tot.
using Quantile = std::function<double(double)>;
void write_local(const std::string& path, const std::string& distribution, double sigma, double ad, double phi_lo,
                 double nb_a, double nb_b, double z_a, double z_b, int n = 4000, const Quantile& gap = {},
                 const std::function<double(double)>& omega = {}) {
    io::H5Out out;
    std::vector<double> r, phi, z, nb, om;
    std::vector<std::int32_t> included;
    for (int i = 0; i < n; ++i) {
        r.push_back(0.6 + 0.8 * (i + 0.5) / n);
        phi.push_back(phi_lo + 0.2 * (i + 0.5) / n);
        nb.push_back(i % 2 ? nb_b : nb_a);
        z.push_back(i % 2 ? z_b : z_a);
        om.push_back(omega ? omega(r.back()) : 2.2 * M_PI);
        included.push_back(1);
    }
    r.push_back(1); phi.push_back(0.99); nb.push_back(99); z.push_back(99); om.push_back(0); included.push_back(0);
    out.write("/particles/r_over_r0", r);
    out.write("/particles/phi_local", phi);
    // the model's cones on the cells' own neighbours: 0.9 phi (paper's shares) and 1.02 phi
    // (occlusion); no true-face column (an old tess.h5); the excluded particle's must not count
    std::vector<double> cone, occlusion;
    for (std::size_t i = 0; i < phi.size(); ++i) { cone.push_back(0.9 * phi[i]); occlusion.push_back(1.02 * phi[i]); }
    cone.back() = occlusion.back() = 5.0;
    out.write("/particles/phi_cone", cone);
    out.write("/particles/phi_cone_occlusion", occlusion);
    // integers, as localstats writes them (fitparams' reader, which compare uses per run, insists)
    std::vector<std::int32_t> zi(z.begin(), z.end()), nbi(nb.begin(), nb.end());
    out.write("/particles/z_local", zi);
    out.write("/particles/n_neighbours", nbi);
    out.write("/particles/omega_tot", om, "sr");
    out.write("/particles/included", included);
    // Every particle has two neighbour pairs: one contact (d_s = 0) and one gap of 0.5 + (i mod 10)/10.
    std::vector<double> ds;
    std::vector<std::int64_t> offsets{0};
    std::vector<std::int32_t> contact;
    std::vector<std::int64_t> neighbours;   // both of particle i's neighbours are particle i + 1 (the last one's: 0)
    for (int i = 0; i <= n; ++i) {
        ds.push_back(0.0); contact.push_back(1);
        ds.push_back(gap ? gap((i + 0.5) / (n + 1)) : 0.5 + (i % 10) / 10.0); contact.push_back(0);
        neighbours.push_back((i + 1) % (n + 1));
        neighbours.push_back((i + 1) % (n + 1));
        offsets.push_back(2 * (i + 1));
    }
    out.write("/pairs/ds_over_r0", ds);
    out.write("/pairs/in_contact", contact);
    out.write("/pairs/neighbours", neighbours);
    out.write("/pairs/offsets", offsets);
    out.group("/parameters");
    out.attr("/parameters", "distribution", distribution);
    out.attr("/parameters", "sigma", sigma);
    out.attr("/parameters", "ad", ad);
    out.commit(path);
}

// An mc.h5 with phi uniform on [0.3, 0.5], n_b in {10, 12}, Z in {4, 6} (equal weights), run for `row`.
// `phi_lo` moves phi's range to [phi_lo, phi_lo + 0.2].
// `case_ad`: the param case_ad granocentric-mc records (then `row` need not name the Ad).
void write_model(const std::string& path, const std::string& distribution, double sigma, const std::string& row, double v_c_max_share = NAN,
                 double phi_lo = 0.3, const std::string& case_ad = "") {
    io::H5Out out;
    std::vector<double> edges, count, density;
    for (int k = 0; k <= 20; ++k) edges.push_back(phi_lo + 0.01 * k);
    for (int k = 0; k < 20; ++k) { count.push_back(100); density.push_back(5.0); }
    out.write("/pdf/phi_local/edges", edges);
    out.write("/pdf/phi_local/count", count);
    out.write("/pdf/phi_local/density", density);
    out.write("/pdf/n_b/value", std::vector<double>{10, 12});
    out.write("/pdf/n_b/count", std::vector<double>{500, 500});
    out.write("/pdf/z/value", std::vector<double>{4, 6});
    out.write("/pdf/z/count", std::vector<double>{500, 500});
    out.write("/pdf/omega_tot/edges", std::vector<double>{2.0 * M_PI, 2.4 * M_PI});
    out.write("/pdf/omega_tot/count", std::vector<double>{1000});
    out.write("/profiles/r_over_r0", std::vector<double>{0.5, 1.0, 1.5});
    out.write("/profiles/phi_mean", std::vector<double>{0.4, 0.4, 0.4});
    out.write("/profiles/z_mean", std::vector<double>{5, 5, 5});
    out.write("/profiles/nb_mean", std::vector<double>{11, 11, 11});
    out.group("/summary");
    out.attr("/summary", "phi_global", 0.4);
    out.attr("/summary", "z_mean", 5.0);
    out.attr("/summary", "nb_mean", 11.0);
    if (std::isfinite(v_c_max_share)) out.attr("/summary", "v_c_max_share", v_c_max_share);
    out.group("/parameters");
    out.attr("/parameters", "distribution", distribution);
    out.attr("/parameters", "sigma", sigma);
    io::Provenance p;  // the record granocentric-mc leaves: its command line names the --row
    io::ProvenanceRecord rec{{{"tool", "granocentric-mc"}, {"command_line", "granocentric-mc --params p.csv --row " + row}}};
    if (!case_ad.empty()) rec.fields.emplace_back("param.case_ad", case_ad);
    p.input("p.csv", "0", {rec});
    p.write(out);
    out.commit(path);
}

io::CsvTable run(const std::vector<std::string>& dem, const std::vector<std::string>& model, const std::string& figures = "") {
    CompareOptions o;
    o.dem = dem;
    o.model = model;
    o.output = dir() + "/agreement.csv";
    o.figures = figures;
    if (!figures.empty()) o.report = dir() + "/report.md";
    run_compare(o);
    return io::read_csv(o.output);
}
}  // namespace

TEST(CompareStudy, IdenticalDistributionsGiveZeroDistances) {
    write_local(dir() + "/same.h5", "gaussian", 0.4, 12, 0.3, 10, 12, 4, 6);
    write_model(dir() + "/mc_same.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    const auto t = run({dir() + "/same.h5"}, {dir() + "/mc_same.h5"});
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_LT(t.number(0, "ks_phi"), 1.0 / 4000 + 1e-12);    // evenly spaced samples vs the uniform: 1/(2n) steps
    EXPECT_LT(t.number(0, "w1_phi"), 0.2 / 4000 + 1e-12);
    EXPECT_EQ(t.number(0, "ks_nb"), 0.0);
    EXPECT_EQ(t.number(0, "w1_nb"), 0.0);
    EXPECT_EQ(t.number(0, "ks_z"), 0.0);
    EXPECT_EQ(t.number(0, "n_particles"), 4000);  // the excluded particle is not counted
    EXPECT_EQ(t.text(0, "distribution_matches"), "yes");
}

TEST(CompareStudy, ShiftedDistributionsGiveTheKnownDistances) {
    // phi shifted by 0.05 (uniform of width 0.2: KS = 0.25, W1 = 0.05); n_b {11, 13} vs {10, 12}:
    // KS 0.5, W1 1; Z {5, 7} vs {4, 6}: KS 0.5, W1 1.
    write_local(dir() + "/shift.h5", "lognormal", 0.2, 2.4, 0.35, 11, 13, 5, 7);
    write_model(dir() + "/mc_shift.h5", "lognormal", 0.2, "ad=2.4,sigma=0.2,distribution=lognormal");
    const auto t = run({dir() + "/shift.h5"}, {dir() + "/mc_shift.h5"});
    EXPECT_NEAR(t.number(0, "ks_phi"), 0.25, 1e-3);
    EXPECT_NEAR(t.number(0, "w1_phi"), 0.05, 1e-4);
    EXPECT_NEAR(t.number(0, "ks_nb"), 0.5, 1e-12);
    EXPECT_NEAR(t.number(0, "w1_nb"), 1.0, 1e-12);
    EXPECT_NEAR(t.number(0, "ks_z"), 0.5, 1e-12);
    EXPECT_NEAR(t.number(0, "w1_z"), 1.0, 1e-12);
    EXPECT_NEAR(t.number(0, "z_mean_dem"), 6.0, 1e-12);
    EXPECT_NEAR(t.number(0, "nb_mean_model"), 11.0, 1e-12);
}

TEST(CompareStudy, RunsOfOneCasePoolAndOrderDoesNotMatter) {
    write_local(dir() + "/s1.h5", "gaussian", 0.1, 0.48, 0.3, 10, 12, 4, 6, 1000);
    write_local(dir() + "/s2.h5", "gaussian", 0.1, 0.48, 0.3, 10, 12, 4, 6, 3000);
    write_model(dir() + "/mc_pool.h5", "gaussian", 0.1, "ad=0.48,sigma=0.1,distribution=gaussian");
    const auto a = run({dir() + "/s1.h5", dir() + "/s2.h5"}, {dir() + "/mc_pool.h5"});
    const auto b = run({dir() + "/s2.h5", dir() + "/s1.h5"}, {dir() + "/mc_pool.h5"});
    EXPECT_EQ(a.number(0, "n_runs"), 2);
    EXPECT_EQ(a.number(0, "n_particles"), 4000);
    EXPECT_EQ(a.rows, b.rows);
}

TEST(CompareStudy, ModelOfAnotherDistributionIsLabelledAndMissingCasesLeftEmpty) {
    write_local(dir() + "/ln.h5", "lognormal", 0.4, 12, 0.3, 10, 12, 4, 6);
    write_local(dir() + "/other.h5", "gaussian", 0.3, 0.015, 0.3, 10, 12, 4, 6);
    write_model(dir() + "/mc_g.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    testing::internal::CaptureStderr();
    const auto t = run({dir() + "/ln.h5", dir() + "/other.h5"}, {dir() + "/mc_g.h5"});
    const std::string err = testing::internal::GetCapturedStderr();
    ASSERT_EQ(t.rows.size(), 2u);
    // rows are sorted by case: gaussian first
    EXPECT_EQ(t.text(0, "model"), dir() + "/mc_g.h5");  // the only model: used, with a warning
    EXPECT_EQ(t.text(1, "distribution_matches"), "no");
    EXPECT_NE(err.find("warning"), std::string::npos);
}

TEST(CompareStudy, NoMatchingModelIsAnError) {
    write_local(dir() + "/a.h5", "lognormal", 0.4, 12, 0.3, 10, 12, 4, 6);
    write_model(dir() + "/m1.h5", "gaussian", 0.1, "ad=2.4,sigma=0.1,distribution=gaussian");
    write_model(dir() + "/m2.h5", "gaussian", 0.2, "ad=0.48,sigma=0.2,distribution=gaussian");
    testing::internal::CaptureStderr();
    EXPECT_THROW(run({dir() + "/a.h5"}, {dir() + "/m1.h5", dir() + "/m2.h5"}), Error);
    testing::internal::GetCapturedStderr();
}

TEST(CompareStudy, NotALocalFileIsRejectedClearly) {
    write_model(dir() + "/m3.h5", "gaussian", 0.1, "ad=2.4");
    try {
        run({dir() + "/m3.h5"}, {dir() + "/m3.h5"});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(int(e.code()), 3);
        EXPECT_NE(std::string(e.what()).find("m3.h5"), std::string::npos) << e.what();
    }
}

TEST(CompareStudy, FiguresAndReportAreWritten) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
    write_local(dir() + "/f.h5", "gaussian", 0.4, 12, 0.3, 10, 12, 4, 6);
    write_model(dir() + "/mc_f.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    const std::string figs = dir() + "/figs";
    run({dir() + "/f.h5"}, {dir() + "/mc_f.h5"}, figs);
    for (const char* f : {"fig2_phi_local", "fig2_z_local", "fig3_n_b", "fig5a_omega_tot_cdf", "fig6_ds_pdf", "fig7_phi_local_pdf"}) {
        EXPECT_TRUE(looks_like_png(figs + "/" + f + ".png")) << f;
        EXPECT_TRUE(looks_like_svg(figs + "/" + f + ".svg")) << f;
    }
    EXPECT_TRUE(std::filesystem::exists(dir() + "/report.md"));
}

// --- the figures' content, the claims and the report (figures.hpp, claims.hpp, report.hpp) ---------
#include <fstream>
#include <map>
#include <set>
#include "compare/claims.hpp"
#include "compare/figures.hpp"
#include "compare/report.hpp"
#include "compare/style.hpp"

namespace {
// Two cases (Ad 12 and 2.4, Gaussian sigma 0.4), each with its model; `seeds` runs of the Ad 12 case.
Study two_case_study(int seeds, const std::string& params = "", const std::string& laws = "") {
    CompareOptions o;
    for (int k = 0; k < seeds; ++k) {
        const std::string p = dir() + "/c12_" + std::to_string(k) + ".h5";
        write_local(p, "gaussian", 0.4, 12, 0.3, 10, 12, 4, 6, 1000 + 10 * k);
        o.dem.push_back(p);
    }
    write_local(dir() + "/c24.h5", "gaussian", 0.4, 2.4, 0.35, 11, 13, 5, 7, 1000);
    o.dem.push_back(dir() + "/c24.h5");
    write_model(dir() + "/m12.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    write_model(dir() + "/m24.h5", "gaussian", 0.4, "ad=2.4,sigma=0.4,distribution=gaussian");
    o.model = {dir() + "/m12.h5", dir() + "/m24.h5"};
    o.params = params;
    o.laws = laws;
    o.report = dir() + "/compare/report.md";
    Study s = load_study(o);
    compute_agreement(s);
    return s;
}

// Every titled data series' colour, keyed by title, and the colour of the untitled lines that follow it.
void expect_one_colour_per_case(const Figure& f, size_t cases) {
    std::map<std::string, std::string> colour_of_case;
    std::string last;
    std::set<std::string> colours;
    for (const auto& se : f.series) {
        if (se.key_only) continue;
        if (!se.title.empty()) { last = se.rgb; colour_of_case[se.title] = se.rgb; colours.insert(se.rgb); }
        else if (se.style == SeriesStyle::lines && !se.rgb.empty() && se.rgb != style::reference_colour) { EXPECT_EQ(se.rgb, last) << "model line colour"; }
    }
    EXPECT_EQ(colour_of_case.size(), cases);
    EXPECT_EQ(colours.size(), cases) << "two Ad values: two colours";
}
}  // namespace

TEST(CompareFigures, ProfilesNameEveryCaseAndShareColoursWithTheirModelLines) {
    const Study s = two_case_study(1);
    for (auto q : {ProfileQuantity::phi, ProfileQuantity::z, ProfileQuantity::nb}) {
        const Figure f = profile_figure(s, q);
        std::set<std::string> titles;
        for (const auto& se : f.series) if (!se.key_only && !se.title.empty()) titles.insert(se.title);
        EXPECT_EQ(titles, (std::set<std::string>{"Gaussian σ = 0.4, Ad = 12", "Gaussian σ = 0.4, Ad = 2.4"}));
        expect_one_colour_per_case(f, 2);
        for (const auto& se : f.series) {
            if (se.key_only || se.x.empty()) continue;
            // DEM radii lie in [0.6, 1.4]: bins of 0.1 centred 0.65..1.35; model lines cut to that range +- a bin.
            EXPECT_GE(*std::min_element(se.x.begin(), se.x.end()), 0.5 - 1e-12) << se.title;
            EXPECT_LE(*std::max_element(se.x.begin(), se.x.end()), 1.5 + 1e-12) << se.title;
        }
        EXPECT_NE(f.caption.find("2 cases, 1 run"), std::string::npos) << f.caption;
        EXPECT_NE(f.key.find("outside"), std::string::npos);
    }
}

TEST(CompareFigures, DistributionFiguresMarkThePapersValues) {
    const Study s = two_case_study(1);
    const Figure a = omega_cdf_figure(s);
    expect_one_colour_per_case(a, 2);
    std::set<double> marks;
    for (const auto& se : a.series) if (se.rgb == style::reference_colour && se.style == SeriesStyle::lines && !se.key_only) marks.insert(se.x[0]);
    EXPECT_EQ(marks, (std::set<double>{2.2, 3.2}));
    const Figure d = ds_pdf_figure(s);
    std::set<std::string> titles;
    for (const auto& se : d.series) if (!se.key_only && se.style == SeriesStyle::points) titles.insert(se.title);
    EXPECT_EQ(titles, (std::set<std::string>{"Ad = 12 (1 size distribution)", "Ad = 2.4 (1 size distribution)"}));
    EXPECT_NE(d.caption.find("pooled"), std::string::npos);
    bool paper_law = false;
    for (const auto& se : d.series) paper_law |= se.title.find("1.28") != std::string::npos;
    EXPECT_TRUE(paper_law);
    expect_one_colour_per_case(phi_pdf_figure(s), 2);
}

TEST(CompareFigures, LawsAreDrawnOverTheDataAndMarkedBeyondIt) {
    // params.csv with three Ad values and a laws.csv row of each form.
    {
        std::ofstream p(dir() + "/params.csv");
        p << "ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,p_c,p_c_sem,ds_model,ds_scale\n";
        for (double ad : {0.48, 2.4, 12.0}) p << ad << ",0.4,gaussian,1,1000," << (2.2 + 1 / ad) * M_PI << ",0.01,0.3,0.01,rayleigh,1.2\n";
        std::ofstream l(dir() + "/laws.csv");
        l << "quantity,subset,form,a,a_err,b,b_err,c,c_err\n"
             "omega_tot,all,exp_log10_ad,6.9,0.1,1.0,0.1,-1.0,0.1\n"
             "omega_tot,all,no_such_form,1,0,1,0,1,0\n";
    }
    testing::internal::CaptureStderr();
    const Study s = two_case_study(1, dir() + "/params.csv", dir() + "/laws.csv");
    const Figure f = vs_ad_figure(s, AdPanel::omega);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("no_such_form"), std::string::npos) << "an unknown law form is named, not drawn";
    int labels = 0, laws = 0;
    for (const auto& se : f.series) {
        // one size distribution (named in the key): each point labelled by its Ad
        if (se.style == SeriesStyle::labels) { ++labels; EXPECT_EQ(se.text[0].rfind("Ad = ", 0), 0u) << se.text[0]; }
        if (se.style == SeriesStyle::lines && se.title.rfind("fit ", 0) == 0) {
            ++laws;
            EXPECT_NEAR(se.x.front(), 0.48, 0.48 * 0.05);
            EXPECT_NEAR(se.x.back(), 12, 12 * 0.05);
            // through the fit library's form: y = a + b exp(c log10 Ad), over pi
            EXPECT_NEAR(se.y.front(), (6.9 + std::exp(-std::log10(se.x.front()))) / M_PI, 1e-9);
        }
        if (se.style == SeriesStyle::lines && se.title.empty() && se.dash == 3)
            for (double x : se.x) {
                if (std::isfinite(x)) { EXPECT_TRUE(x < 0.48 || x > 12) << x; }
            }
    }
    EXPECT_EQ(labels, 3);
    EXPECT_EQ(laws, 1);
    bool paper = false;
    for (const auto& se : f.series) paper |= se.title.rfind("paper", 0) == 0 && se.y == std::vector<double>{3.2, 2.2};
    EXPECT_TRUE(paper);
    // Fig. 5d: the p_c of params.csv, no p_c law in laws.csv, the paper's 0.41 and 0.3 marked.
    const Figure d = vs_ad_figure(s, AdPanel::p_c);
    bool paper_pc = false, any_law = false;
    for (const auto& se : d.series) {
        paper_pc |= se.title.rfind("paper", 0) == 0 && se.y == std::vector<double>{0.41, 0.3};
        any_law |= se.title.rfind("fit ", 0) == 0;
        if (se.style == SeriesStyle::errorbars) { EXPECT_EQ(se.y[0], 0.3); }
    }
    EXPECT_TRUE(paper_pc);
    EXPECT_FALSE(any_law);
    EXPECT_NEAR(law_value("exp_ad", 1, 2, -1, 2), 1 + 2 * std::exp(-2.0), 1e-15);
    EXPECT_TRUE(std::isnan(law_value("log10", 1, 2, -1, 2)));
}

TEST(CompareFigures, PcAgainstSigmaDrawsBothReadingsPerCase) {
    // Ad = 12: n_b 10/12, Z 4/6 -> pooled 5/11, Bernoulli (z_min = 2) 3/9; Ad = 2.4: n_b 11/13,
    // Z 5/7 -> 6/12 and 4/10 (write_local's alternating values).
    const Study s = two_case_study(2);
    const Figure f = vs_sigma_figure(s, SigmaPanel::p_c);
    std::map<std::string, std::set<long>> at;   // colour -> the points' p_c, in 1e-6
    std::set<double> xs, refs;
    for (const auto& se : f.series) {
        if (se.style == SeriesStyle::errorbars) {
            at[se.rgb].insert(std::lround(se.y[0] * 1e6));
            xs.insert(se.x[0]);
            EXPECT_EQ(se.yerr[0], 0.0) << "both Ad = 12 seeds have the same p_c: zero spread";
            EXPECT_TRUE(se.point_type == 7 || se.point_type == 6) << "Gaussian: filled circle (pooled) or open (Bernoulli)";
        }
        if (se.rgb == style::reference_colour && !se.key_only) refs.insert(se.y[0]);
    }
    const style::Palette pal = style::Palette({{"gaussian", 0.4, 12}, {"gaussian", 0.4, 2.4}});
    EXPECT_EQ(at[pal.of_ad(12)], (std::set<long>{std::lround(3e6 / 9), std::lround(5e6 / 11)}));
    EXPECT_EQ(at[pal.of_ad(2.4)], (std::set<long>{400000, 500000}));
    ASSERT_EQ(xs.size(), 1u);
    EXPECT_NEAR(*xs.begin(), 0.4 - 0.004, 1e-12) << "Gaussian set left of its sigma";
    EXPECT_EQ(refs, (std::set<double>{0.3, 0.41}));
    EXPECT_NE(f.caption.find("2 cases, 1–2 runs"), std::string::npos) << f.caption;
    EXPECT_TRUE(vs_sigma_figure(Study{}, SigmaPanel::p_c).series.empty()) << "no case, no figure";
}

TEST(CompareFigures, OmegaAndGapScaleAgainstSigmaOnePointPerCaseWithThePapersValues) {
    // write_local gives every particle Omega_tot = 2.2 pi, and gaps 0.5, 0.6, ..., 1.4 r_p0 in
    // turn: the Rayleigh scale's maximum-likelihood value is sqrt(<d^2> / 2) = sqrt(0.985 / 2).
    const Study s = two_case_study(2);
    const style::Palette pal = style::Palette({{"gaussian", 0.4, 12}, {"gaussian", 0.4, 2.4}});
    for (const SigmaPanel panel : {SigmaPanel::omega, SigmaPanel::rayleigh}) {
        const bool omega = panel == SigmaPanel::omega;
        const Figure f = vs_sigma_figure(s, panel);
        std::set<std::string> colours;
        std::set<double> refs;
        for (const auto& se : f.series) {
            if (se.style == SeriesStyle::errorbars) {
                colours.insert(se.rgb);
                if (omega) { EXPECT_NEAR(se.y[0], 2.2, 1e-9); }
                else { EXPECT_NEAR(se.y[0], std::sqrt(0.985 / 2), 2e-3); }
                EXPECT_EQ(se.point_type, 7) << "one reading only: filled Gaussian marker";
                EXPECT_NEAR(se.x[0], 0.4 - 0.004, 1e-12);
            }
            if (se.rgb == style::reference_colour && !se.key_only) refs.insert(se.y[0]);
        }
        EXPECT_EQ(colours, (std::set<std::string>{pal.of_ad(12), pal.of_ad(2.4)}));
        EXPECT_EQ(refs, omega ? (std::set<double>{2.2, 3.2}) : (std::set<double>{1.28}));
        EXPECT_NE(f.caption.find(omega ? "one Ω*_tot per Ad" : "Rayleigh law fitted"), std::string::npos) << f.caption;
        EXPECT_EQ(f.caption.find("Bernoulli"), std::string::npos) << f.caption;
    }
}

TEST(CompareFigures, ACaseWithoutAValueBreaksItsSigmaLineThere) {
    // Gaussian sigma = 0.2, 0.3, 0.4 at Ad = 12; the sigma = 0.3 run's Omega_tot is not finite, so
    // that case has no <Omega_tot>: no point there, and a NaN in the line (gnuplot breaks it), not
    // a line drawn straight from 0.2 to 0.4 as if the value were known.
    CompareOptions o;
    for (double sigma : {0.2, 0.3, 0.4}) {
        const std::string p = dir() + "/gap_s" + std::to_string(int(sigma * 10)) + ".h5";
        write_local(p, "gaussian", sigma, 12, 0.3, 10, 12, 4, 6, 1000, {},
                    [sigma](double) { return sigma == 0.3 ? NAN : 2.2 * M_PI; });
        o.dem.push_back(p);
    }
    write_model(dir() + "/gap_m.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    o.model = {dir() + "/gap_m.h5"};
    o.report = dir() + "/compare_gap/report.md";
    testing::internal::CaptureStderr();
    Study s = load_study(o);
    testing::internal::GetCapturedStderr();
    const Figure f = vs_sigma_figure(s, SigmaPanel::omega);
    std::vector<double> points;
    const Series* line = nullptr;
    for (const auto& se : f.series) {
        if (se.style == SeriesStyle::errorbars) points.push_back(se.x[0]);
        if (se.style == SeriesStyle::lines && se.rgb != style::reference_colour && !se.key_only) line = &se;
    }
    ASSERT_EQ(points.size(), 2u) << "no point for the case without a value";
    EXPECT_NEAR(points[0], 0.2 - 0.004, 1e-12);
    EXPECT_NEAR(points[1], 0.4 - 0.004, 1e-12);
    ASSERT_NE(line, nullptr);
    ASSERT_EQ(line->x.size(), 3u) << "the line keeps the case without a value";
    EXPECT_NEAR(line->y[0], 2.2, 1e-9);
    EXPECT_TRUE(std::isnan(line->y[1]));
    EXPECT_NEAR(line->y[2], 2.2, 1e-9);
}

TEST(CompareFigures, TheVariantIsDrawnAndTabledBesideThePapersModel) {
    // A variant run for the Ad = 12 case only: its agreement row, its thin solid line in the case's
    // colour, the caption and the report say so; the Ad = 2.4 case has none (and a warning).
    CompareOptions o = two_case_study(1).options;
    write_model(dir() + "/v12.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian");
    o.variant = {dir() + "/v12.h5"};
    testing::internal::CaptureStderr();
    Study s = load_study(o);
    compute_agreement(s);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("no variant run for DEM case N σ=0.4 Ad=2.4"), std::string::npos);
    ASSERT_EQ(s.variant_rows.size(), 1u);
    EXPECT_EQ(s.variant_rows[0].key.ad, 12);
    const std::string table = agreement_table(s).str();
    EXPECT_NE(table.find(",paper,nan\n"), std::string::npos) << "a run that does not record its largest cell: nan";
    EXPECT_NE(table.find("v12.h5"), std::string::npos);
    EXPECT_EQ(std::count(table.begin(), table.end(), '\n') - std::count(table.begin(), table.end(), '#'), 4) << "header, two cases, one variant row:\n" << table;
    const style::Palette pal = style::Palette({{"gaussian", 0.4, 12}, {"gaussian", 0.4, 2.4}});
    for (auto q : {ProfileQuantity::phi, ProfileQuantity::nb}) {
        const Figure f = profile_figure(s, q);
        int thin = 0;
        for (const auto& se : f.series)
            if (!se.key_only && se.style == SeriesStyle::lines && se.dash == 1 && se.line_width < 2) { ++thin; EXPECT_EQ(se.rgb, pal.of_ad(12)); }
        EXPECT_EQ(thin, 1);
        EXPECT_NE(f.caption.find("measured ingredients"), std::string::npos);
    }
    EXPECT_EQ(profile_figure(two_case_study(1), ProfileQuantity::phi).caption.find("measured ingredients"), std::string::npos);
    const std::string md = report_markdown(s, {});
    EXPECT_NE(md.find("Gaussian σ = 0.4, Ad = 12, **variant**"), std::string::npos);
    EXPECT_NE(md.find("DEM against the model variant with measured ingredients"), std::string::npos);
}

TEST(CompareReport, ThePapersOwnValuesAreTabledTestedAndSetBesideOurFittedOnes) {
    // The paper's values for the Ad = 12 case only (it gives none at 2.4), its φ_local on [0.6, 0.8]:
    // far from the DEM's, where the fitted run's [0.3, 0.5] is not; n_b and Z as the fitted run's.
    CompareOptions o = two_case_study(1).options;
    // Its Ad from the case_ad granocentric-mc records (its --row a number); a second run, of a case not in the study, is named.
    write_model(dir() + "/p12.h5", "gaussian", 0.4, "0", NAN, 0.6, "12");
    write_model(dir() + "/p0.h5", "gaussian", 0.4, "1", NAN, 0.6, "0");
    o.paper_values = {dir() + "/p12.h5", dir() + "/p0.h5"};
    testing::internal::CaptureStderr();
    Study s = load_study(o);
    compute_agreement(s);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err.find("no paper's values run for DEM case"), std::string::npos) << "no warning for the Ad the paper gives no values for: " << err;
    const auto unused = err.find("paper's values run " + dir() + "/p0.h5 (");
    ASSERT_NE(unused, std::string::npos) << err;
    EXPECT_NE(err.find(") matches no DEM case: not used", unused), std::string::npos) << err;
    EXPECT_EQ(err.find("p12.h5"), std::string::npos) << "the matched run is not named: " << err;
    ASSERT_EQ(s.paper_rows.size(), 1u);
    EXPECT_EQ(s.paper_rows[0].key.ad, 12);
    ASSERT_EQ(s.rows.size(), 2u);
    EXPECT_GT(s.paper_rows[0].ks_phi, s.rows[1].ks_phi);
    EXPECT_EQ(s.paper_rows[0].ks_nb, s.rows[1].ks_nb);
    const std::string md = report_markdown(s, {});
    EXPECT_NE(md.find("| Gaussian σ = 0.4, Ad = 12, **paper's values** |"), std::string::npos);
    EXPECT_NE(md.find("DEM against the model at the paper's own values (Ad = 12: Ω* = 2.2π, p_c = 0.3, z_min = 2, gap law rayleigh:1.28; "
                      "non-adhesive: Ω* = 3.2π, p_c = 0.41, z_min = 0, gap law uniform:1)"), std::string::npos);
    EXPECT_NE(md.find("at each Ad the paper gives values for, the cases where each is the closer to the DEM (fitted / paper's): "
                      "Ad = 12 (1 case): KS φ_local 1 / 0, KS n_b 0 / 0, KS Z 0 / 0, profile φ_local 0 / 0"), std::string::npos)
        << md.substr(0, 3000);
    const std::string csv = agreement_table(s).str();
    EXPECT_NE(csv.find(",paper_values,"), std::string::npos);
    // The summary counts the model's rows on a line of their own, not in the lists of the packings' claims.
    const auto model_line = md.find("  - **the model against the DEM** (its φ_local, n_b and Z_local distributions and size profiles; table below): ");
    ASSERT_NE(model_line, std::string::npos) << md.substr(0, 3000);
    EXPECT_NE(md.find(" 12 ", model_line), std::string::npos) << "six rows of each model family: " << md.substr(model_line, 400);
    for (const char* list : {"  - **holds:** ", "  - **does not hold:** "})
        if (const auto at = md.find(list); at != std::string::npos) {
            EXPECT_EQ(md.substr(at, md.find('\n', at) - at).find("vs DEM"), std::string::npos) << md.substr(at, 400);
        }
    // The paper's claims of its model are tested on these runs too, beside ours.
    int paper_rows = 0;
    for (const Claim& c : evaluate_claims(s))
        if (c.claim.rfind("model at the paper's values vs DEM: ", 0) == 0) {
            ++paper_rows;
            EXPECT_EQ(c.n, 1) << c.claim;
        }
    EXPECT_EQ(paper_rows, 6);
    for (const Claim& c : evaluate_claims(two_case_study(1)))
        EXPECT_EQ(c.claim.find("paper's values"), std::string::npos) << "no rows without such runs: " << c.claim;
}

TEST(CompareFigures, Fig7FollowsTheSigmaThatSpansTheMostAd) {
    // σ = 0.4 at Ad = 12 and 2.4, σ = 0.1 at Ad = 12 only: Fig. 7 draws the two σ = 0.4 cases, as the paper's.
    CompareOptions o = two_case_study(1).options;
    write_local(dir() + "/c12_s01.h5", "gaussian", 0.1, 12, 0.3, 10, 12, 4, 6, 1000);
    write_model(dir() + "/m12_s01.h5", "gaussian", 0.1, "ad=12,sigma=0.1,distribution=gaussian");
    o.dem.push_back(dir() + "/c12_s01.h5");
    o.model.push_back(dir() + "/m12_s01.h5");
    Study s = load_study(o);
    compute_agreement(s);
    ASSERT_EQ(s.cases.size(), 3u);
    const Figure f = phi_pdf_figure(s);
    std::set<std::string> drawn;
    for (const auto& se : f.series)
        if (se.style == SeriesStyle::points && !se.key_only) drawn.insert(se.title);
    EXPECT_EQ(drawn, (std::set<std::string>{"Gaussian σ = 0.4, Ad = 12", "Gaussian σ = 0.4, Ad = 2.4"}));
    EXPECT_NE(f.caption.find("at σ = 0.4 for every Ad, as the paper's Fig. 7"), std::string::npos) << f.caption;
    EXPECT_NE(f.caption.find("2 cases"), std::string::npos) << f.caption;
    for (const auto& se : f.series) EXPECT_EQ(se.title.find("σ = 0.1"), std::string::npos) << "no key entry of the other σ: " << se.title;
    // One σ through the Ad already: every case, no σ named.
    const Figure all = phi_pdf_figure(two_case_study(1));
    EXPECT_EQ(all.caption.find("as the paper's Fig. 7"), std::string::npos);
}

TEST(CompareReport, AModelPhiGlobalHeldByOneCellIsNotUsed) {
    // The variant's run records that one cell holds 5 % of its volume: its phi_global is left out
    // (NaN in the table, named in the report); the paper's model (0.02 %) keeps its value.
    CompareOptions o = two_case_study(1).options;
    write_model(dir() + "/m12.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian", 0.0002);
    write_model(dir() + "/v12.h5", "gaussian", 0.4, "ad=12,sigma=0.4,distribution=gaussian", 0.05);
    o.variant = {dir() + "/v12.h5"};
    testing::internal::CaptureStderr();
    Study s = load_study(o);
    compute_agreement(s);
    testing::internal::GetCapturedStderr();
    EXPECT_EQ(s.rows[0].key.ad, 2.4);
    EXPECT_EQ(s.rows[1].phi_global_model, 0.4);
    EXPECT_EQ(s.rows[1].model_v_c_max_share, 0.0002);
    ASSERT_EQ(s.variant_rows.size(), 1u);
    EXPECT_TRUE(std::isnan(s.variant_rows[0].phi_global_model));
    const std::string md = report_markdown(s, {});
    EXPECT_NE(md.find("the model's global φ has not converged in any case"), std::string::npos) << "the variant's summary line";
    EXPECT_NE(agreement_table(s).str().find(",variant,0.05\n"), std::string::npos);
}

TEST(CompareFigures, GlobalValuesAgainstAdWithTheLiteraturesLimits) {
    // Two cases: Ad = 12 (two seeds) and 2.4; Z alternates 4/6 and 5/7 in write_local: <Z> 5 and 6.
    const Study s = two_case_study(2);
    const Figure z = global_vs_ad_figure(s, GlobalQuantity::z);
    std::map<long, double> z_at;   // Ad (x 10, Gaussian set left by 0.87) -> <Z>
    std::set<double> refs;
    for (const auto& se : z.series) {
        if (se.style == SeriesStyle::errorbars) z_at[std::lround(10 * se.x[0] / 0.87)] = se.y[0];
        if (se.rgb == style::reference_colour && !se.key_only && !se.y.empty()) refs.insert(se.y[0]);
    }
    EXPECT_EQ(z_at, (std::map<long, double>{{24, 6.0}, {120, 5.0}}));
    EXPECT_EQ(refs, (std::set<double>{2.0, 4.0}));
    refs.clear();
    for (const auto& se : global_vs_ad_figure(s, GlobalQuantity::phi).series)
        if (se.rgb == style::reference_colour && !se.key_only && !se.y.empty()) refs.insert(se.y[0]);
    EXPECT_EQ(refs, (std::set<double>{0.125, 0.536, 0.555}));
}

TEST(CompareFigures, RenderedFigureCarriesTheLegend) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
    const Study s = two_case_study(1);
    const std::string base = dir() + "/legend_check";
    ASSERT_TRUE(render(profile_figure(s, ProfileQuantity::phi), base));
    std::ifstream in(base + ".svg");
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(svg.find("Gaussian σ = 0.4, Ad = 12"), std::string::npos);
    EXPECT_NE(svg.find("rgb(  0, 114, 178)"), std::string::npos) << "Okabe-Ito blue";
}

TEST(CompareClaims, VerdictsFollowTheirRules) {
    EXPECT_EQ(numeric_verdict({2.25, 0.01, 3}, 2.2, 0.05), Verdict::agrees);
    EXPECT_EQ(numeric_verdict({2.40, 0.01, 3}, 2.2, 0.05), Verdict::differs);
    // One run: within half the paper's last digit it agrees whatever its SE; beyond, undecided.
    EXPECT_EQ(numeric_verdict({2.24, NAN, 1}, 2.2, 0.05), Verdict::agrees);
    EXPECT_EQ(numeric_verdict({2.3, NAN, 1}, 2.2, 0.05), Verdict::undecided);
    EXPECT_EQ(numeric_verdict({}, 2.2, 0.05), Verdict::no_data);
    // Two seeds: the SE has one degree of freedom, t = 12.7: 0.1 off with SE 0.01 agrees
    // (0.1 ≤ 0.127 + 0.05; at 2 SE it would differ), 0.2 off differs; with 4 seeds, t = 3.18.
    EXPECT_EQ(numeric_verdict({2.30, 0.01, 2}, 2.2, 0.05), Verdict::agrees);
    EXPECT_EQ(numeric_verdict({2.40, 0.01, 2}, 2.2, 0.05), Verdict::differs);
    EXPECT_EQ(numeric_verdict({2.30, 0.01, 4}, 2.2, 0.05), Verdict::differs);
    EXPECT_NEAR(spread_of({0, 1, 4}).half_width(), 3.182446, 1e-5);
    // Welch: two means of two seeds with SE 1: √2, dof (1 + 1)² / (1 + 1) = 2, t = 4.303; against
    // a single seed the other's SE × √(1 + 3) at its dof (the seed scatters like one of three);
    // two single seeds, nothing.
    const Spread w = combined({0, 1, 2}, {0, 1, 2});
    EXPECT_NEAR(w.se, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(w.t, 4.302653, 1e-5);
    EXPECT_NEAR(combined({0, NAN, 1}, {0, 0.5, 3}).half_width(), 0.5 * 2 * 4.302653, 1e-5);
    EXPECT_FALSE(combined({0, NAN, 1}, {0, NAN, 1}).known());
    const Estimate e = across_runs({1, 2, 3});
    EXPECT_DOUBLE_EQ(e.mean, 2);
    EXPECT_DOUBLE_EQ(e.se, 1 / std::sqrt(3.0));
}

TEST(CompareClaims, ProfileBowIsTheParabolasSagittaOverItsRise) {
    // r² on bins 0.65, 0.75, ..., 1.35: sagitta (0.7)²/4 = 0.1225 over a rise of 1.4 (by hand);
    // a line bows 0; a flat profile has no rise; two bins no parabola; sparse bins are left out.
    Profile sq, line, flat;
    for (int k = 0; k < 8; ++k) {
        const double r = 0.65 + 0.1 * k;
        for (Profile* p : {&sq, &line, &flat}) p->r.push_back(r), p->count.push_back(100), p->sem.push_back(0.01 * (1 + k));
        sq.mean.push_back(r * r), line.mean.push_back(3 - 2 * r), flat.mean.push_back(5);
    }
    EXPECT_NEAR(profile_bow(sq), 0.1225 / 1.4, 1e-9);
    EXPECT_NEAR(profile_bow(line), 0, 1e-9);
    EXPECT_TRUE(std::isnan(profile_bow(flat)));
    sq.count.back() = 9;  // the last bin leaves: span 0.65–1.25, sagitta 0.09, rise 1.14
    EXPECT_NEAR(profile_bow(sq), 0.09 / 1.14, 1e-9);
    Profile two{{1, 2}, {50, 50}, {1, 4}, {0.1, 0.1}};
    EXPECT_TRUE(std::isnan(profile_bow(two)));
}

TEST(CompareClaims, SeedScatterIsPooledOverTheCasesAtOneAd) {
    // Three cases of three seeds with sample variances 1, 2, 4 (SE = √(s²/3)): s_p² = 7/3 at 6
    // degrees of freedom; Bartlett's T = [6 ln(7/3) − 2 ln 8] / (1 + (3/2 − 1/6)/6) = 0.75674,
    // χ² at 2 dof: p = exp(−T/2) = 0.684977 (by hand).
    const SeedScatter p = pooled_scatter({{0, std::sqrt(1 / 3.0), 3}, {0, std::sqrt(2 / 3.0), 3}, {0, std::sqrt(4 / 3.0), 3}, {5, NAN, 1}});
    EXPECT_NEAR(p.sd, std::sqrt(7 / 3.0), 1e-12);
    EXPECT_EQ(p.dof, 6);
    EXPECT_EQ(p.groups, 3) << "the single seed adds no scatter";
    EXPECT_NEAR(p.equal_variance_p, 0.684977, 1e-6);
    EXPECT_TRUE(std::isnan(pooled_scatter({{0, 0.1, 2}}).equal_variance_p)) << "one case: nothing to compare";
    EXPECT_TRUE(std::isnan(pooled_scatter({{0, 0.1, 2}, {0, 0, 2}}).equal_variance_p)) << "seeds that agree exactly";
    EXPECT_EQ(pooled_scatter({{0, NAN, 1}}).dof, 0);
    // Every estimate of the pool, the single seed too, gets s_p/√n at the pool's dof and its tag;
    // two of one pool differ at that dof (not Welch's), across pools with Welch's.
    Estimate a{0, 1, 2}, b{0, 0.001, 2}, c{1, NAN, 1}, none{};
    pool_seed_scatter({&a, &b, &c, &none}, 3);
    const double sp = std::sqrt((2.0 + 2e-6) / 2);
    EXPECT_NEAR(a.se, sp / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(b.se, sp / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(c.se, sp, 1e-12);
    EXPECT_EQ(c.se_dof(), 2);
    EXPECT_EQ(c.pool, 3);
    EXPECT_EQ(none.n, 0);
    EXPECT_TRUE(std::isnan(none.se)) << "no value, no SE";
    EXPECT_NEAR(combined(a, c).se, sp * std::sqrt(1.5), 1e-12);
    EXPECT_NEAR(combined(a, c).t, 4.302653, 1e-5) << "the pool's 2 dof";
    // Across pools, Welch: two SEs alike at 2 dof each give (2v)² / (2v²/2) = 4 dof, t = 2.776445 (tables).
    Estimate other{0, a.se, 3};
    other.dof = 2, other.pool = 4;
    EXPECT_NEAR(combined(a, other).se, a.se * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(combined(a, other).t, 2.776445, 1e-6);
    // A single seed without an SE (no case at its Ad with two) against a pooled end: that end's SE
    // × √(1 + n) at its pool's dof.
    EXPECT_NEAR(combined(a, Estimate{1, NAN, 1}).se, a.se * std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(combined(a, Estimate{1, NAN, 1}).t, 4.302653, 1e-5);
}

TEST(CompareClaims, OmegaAtAd12IsPooledOverSeeds) {
    // Every constructed particle has Omega_tot = 2.2 pi: the claim agrees exactly, with SE 0 over
    // the 3 seeds of its one case.
    const Study s = two_case_study(3);
    const auto claims = evaluate_claims(s);
    const auto it = std::find_if(claims.begin(), claims.end(), [](const Claim& c) { return c.claim == "⟨Ω_tot⟩ at Ad = 12"; });
    ASSERT_NE(it, claims.end());
    EXPECT_EQ(it->n, 1) << "one case";
    EXPECT_NEAR(it->value, 2.2, 1e-12);
    EXPECT_NEAR(it->se, 0, 1e-12);
    EXPECT_EQ(it->verdict, Verdict::agrees);
    // p_c pooled = sum Z / sum n_b = 5 / 11 for the constructed Ad 12 runs.
    const auto pc = std::find_if(claims.begin(), claims.end(), [](const Claim& c) { return c.claim == "p_c at Ad = 12, pooled ΣZ/Σn_b"; });
    EXPECT_NEAR(pc->value, 5.0 / 11, 1e-12);
    EXPECT_EQ(pc->verdict, Verdict::differs);
    const auto nonadh = std::find_if(claims.begin(), claims.end(), [](const Claim& c) { return c.claim == "⟨Ω_tot⟩, non-adhesive"; });
    EXPECT_EQ(nonadh->verdict, Verdict::no_data);
    const Study one = two_case_study(1);
    const auto c1 = evaluate_claims(one);
    // One seed: 2.2π exactly agrees (within the paper's digit, whatever the SE); p_c 5/11, 0.15
    // from 0.3 with no SE, is undecided.
    EXPECT_EQ(std::find_if(c1.begin(), c1.end(), [](const Claim& c) { return c.claim == "⟨Ω_tot⟩ at Ad = 12"; })->verdict, Verdict::agrees);
    EXPECT_EQ(std::find_if(c1.begin(), c1.end(), [](const Claim& c) { return c.claim == "p_c at Ad = 12, pooled ΣZ/Σn_b"; })->verdict,
              Verdict::undecided);
}

TEST(CompareReport, SummaryFirstProvenanceCompact) {
    const Study s = two_case_study(2);
    const std::string md = report_markdown(s, {});
    const auto summary = md.find("## Summary"), claims = md.find("## The paper's claims"), prov = md.find("## Provenance");
    ASSERT_NE(summary, std::string::npos);
    EXPECT_LT(summary, claims);
    EXPECT_LT(claims, prov);
    EXPECT_EQ(md.find("## "), summary) << "the summary is the first section";
    EXPECT_NE(md.find("3 DEM runs in 2 cases"), std::string::npos) << md.substr(0, 400);
    EXPECT_EQ(compact_command("/x/build/bin/tessellate out/s/g/packing.h5 -o out/s/g/tess.h5 --top-clip 2e-4", "out/s"),
              "tessellate g/packing.h5 -o g/tess.h5 --top-clip 2e-4");
    std::vector<io::ProvenanceRecord> chain{{{{"tool", "localstats"}, {"version", "v1"}, {"command_line", "/a/b/localstats out/s/r1/p.h5"}}},
                                            {{{"tool", "localstats"}, {"version", "v1"}, {"command_line", "/a/b/localstats out/s/r2/p.h5"}}}};
    EXPECT_EQ(compact_provenance(chain, "out/s"), "- `localstats` v1 ×2, the first: `localstats r1/p.h5`\n");
    // Stage costs: deposit by its own wall_time, the others by wall_seconds; an untimed record apart.
    EXPECT_NE(md.find("## What it cost"), std::string::npos);
    std::vector<io::ProvenanceRecord> timed{{{{"tool", "deposit"}, {"param.wall_time", "100"}, {"wall_seconds", "1"}}},
                                            {{{"tool", "deposit"}, {"param.wall_time", "300"}}},
                                            {{{"tool", "deposit"}, {"param.wall_time", "200"}}},
                                            {{{"tool", "tessellate"}, {"wall_seconds", "2.5"}}},
                                            {{{"tool", "tessellate"}}}};
    const std::string costs = stage_costs(timed);
    EXPECT_NE(costs.find("| deposit | 3 | 600 s | 200 s (100–300 s) | 0 |"), std::string::npos) << costs;
    EXPECT_NE(costs.find("| tessellate | 1 | 2.5 s | 2.5 s (2.5–2.5 s) | 1 |"), std::string::npos) << costs;
}

TEST(CompareReport, EachRuleIsWrittenOnceAndEveryRowNamesItsOwn) {
    const Study s = two_case_study(2);
    const auto claims = evaluate_claims(s);
    const std::string md = report_markdown(s, {});
    const auto table = md.find("| claim | paper | ours | verdict | rule |"), list = md.find("The rules:\n\n", table);
    ASSERT_NE(table, std::string::npos);
    ASSERT_NE(list, std::string::npos);
    // The numbered list under the table, and each table row's number.
    std::vector<std::string> rules;
    std::istringstream in(md.substr(list + 12));
    for (std::string line; std::getline(in, line) && !line.empty();) {
        const auto dot = line.find(". ");
        ASSERT_NE(dot, std::string::npos) << line;
        EXPECT_EQ(std::stoul(line.substr(0, dot)), rules.size() + 1) << "numbered in order";
        rules.push_back(line.substr(dot + 2));
    }
    std::set<std::string> distinct;
    int shown = 0, shared = 0;
    for (const auto& c : claims) {
        distinct.insert(c.rule);
        const std::string row = "| " + c.claim + " | " + c.paper + " | " + c.ours + " | **" + verdict_text(c.verdict) + "** | ";
        const auto at = md.find(row, table);
        ASSERT_NE(at, std::string::npos) << c.claim;
        ASSERT_LT(at, list);
        const auto number = std::stoul(md.substr(at + row.size()));
        ASSERT_GE(number, 1u);
        ASSERT_LE(number, rules.size());
        EXPECT_EQ(rules[number - 1], c.rule) << c.claim;
        EXPECT_EQ(md.substr(table, list - table).find(c.rule), std::string::npos) << "not in the table: " << c.claim;
        ++shown;
        shared += std::count_if(claims.begin(), claims.end(), [&](const Claim& o) { return o.rule == c.rule; }) > 1;
    }
    EXPECT_EQ(rules.size(), distinct.size()) << "each rule once";
    EXPECT_GT(shown, 0);
    EXPECT_GT(shared, 0) << "some rows share a rule, so the list is shorter than the table";
}

TEST(CompareFigures, Fig5bLabelsItsPointsOnlyWhereFewShareAnAd) {
    // Four size distributions at Ad = 12 (a stack of four labels runs off the plot), two at Ad = 2.4.
    {
        std::ofstream p(dir() + "/params_crowded.csv");
        p << "ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,p_c,p_c_sem,ds_model,ds_scale\n";
        for (double sigma : {0.1, 0.2, 0.3, 0.4}) p << "12," << sigma << ",gaussian,2,1000," << (2.0 + sigma / 4) * M_PI << ",0.01,0.06,0.001,rayleigh,1.2\n";
        for (const char* d : {"gaussian", "lognormal"}) p << "2.4,0.4," << d << ",2,1000," << 2.56 * M_PI << ",0.01,0.11,0.001,rayleigh,0.85\n";
    }
    const Figure f = vs_ad_figure(two_case_study(1, dir() + "/params_crowded.csv"), AdPanel::omega);
    std::multiset<double> labelled_at;
    int points = 0;
    for (const auto& se : f.series) {
        if (se.style == SeriesStyle::labels) labelled_at.insert(se.x[0]);
        if (se.style == SeriesStyle::errorbars) ++points;
    }
    EXPECT_EQ(points, 6);
    EXPECT_EQ(labelled_at, (std::multiset<double>{2.4, 2.4})) << "labels at Ad = 2.4 only";
    EXPECT_NE(f.caption.find("where an Ad has at most 3 cases, elsewhere told apart by the key's point types"), std::string::npos) << f.caption;
}

TEST(CompareReport, TheFittedParametersShowTheirOwnAndThePooledSE) {
    {
        std::ofstream p(dir() + "/params_pooled.csv");
        p << "ad,sigma,distribution,n_runs,n_particles,omega_tot_mean,omega_tot_sem,omega_tot_sem_pooled,p_c,p_c_sem,p_c_sem_pooled,"
             "p_c_pooled,z_min,ds_model,ds_scale,sem_kind\n"
          << "12,0.4,gaussian,2,1000," << 2.25 * M_PI << "," << 0.01 * M_PI << "," << 0.02 * M_PI << ",0.3,0.004,0.006,0.25,2,rayleigh,1.2,runs\n"
          << "2.4,0.4,gaussian,1,1000," << 2.5 * M_PI << "," << 0.03 * M_PI << ",nan,0.2,0.005,nan,0.22,2,rayleigh,0.8,particles\n";
    }
    const Study s = two_case_study(1, dir() + "/params_pooled.csv");
    const std::string md = report_markdown(s, {});
    EXPECT_NE(md.find("| ⟨Ω_tot⟩/π | SE | pooled SE | p_c | SE | pooled SE | p_c pooled |"), std::string::npos);
    EXPECT_NE(md.find("| Gaussian σ = 0.4, Ad = 12 | 2 | 1000 | 2.25 | 0.01 | 0.02 | 0.3 | 0.004 | 0.006 | 0.25 | 2 | rayleigh | 1.2 | runs |"),
              std::string::npos)
        << md.substr(md.find("## Fitted model parameters"), 900);
    // Fig. 5b and 5d draw the SE the laws weigh by: the pooled one where it exists (Ad = 12), else the group's own (Ad = 2.4).
    for (const AdPanel panel : {AdPanel::omega, AdPanel::p_c}) {
        std::map<double, double> error_at;
        for (const auto& se : vs_ad_figure(s, panel).series)
            if (se.style == SeriesStyle::errorbars) error_at[se.x[0]] = se.yerr[0];
        ASSERT_EQ(error_at.size(), 2u);
        EXPECT_NEAR(error_at[12], panel == AdPanel::omega ? 0.02 : 0.006, 1e-6);   // the CSV holds 6 digits of 0.02π
        EXPECT_NEAR(error_at[2.4], panel == AdPanel::omega ? 0.03 : 0.005, 1e-6);
    }
}

TEST(CompareClaims, CasesOverSeedsAndTheClaimsCsv) {
    const Study s = two_case_study(3);
    const auto cases = cases_over_seeds(s);
    ASSERT_EQ(cases.size(), 2u);
    // sorted by case: Ad 2.4 (1 seed, p_c pooled 6/12) before Ad 12 (3 seeds, 5/11 in every seed)
    EXPECT_EQ(cases[0].key.ad, 2.4);
    EXPECT_EQ(cases[0].seeds, 1);
    EXPECT_NEAR(cases[0].p_c_pooled.mean, 0.5, 1e-12);
    EXPECT_TRUE(std::isnan(cases[0].omega_over_pi.se));
    EXPECT_EQ(cases[1].seeds, 3);
    EXPECT_NEAR(cases[1].p_c_pooled.mean, 5.0 / 11, 1e-12);
    EXPECT_NEAR(cases[1].p_c_pooled.se, 0, 1e-12);
    // the cone geometry: per run the mean of phi_cone / phi_local over the bulk cells
    EXPECT_NEAR(cases[1].cone_paper.mean, 0.9, 1e-12);
    EXPECT_NEAR(cases[1].cone_occlusion.mean, 1.02, 1e-12);
    EXPECT_EQ(cases[1].cone_faces.n, 0);
    const std::string md = report_markdown(s, {});
    const auto section = md.find("## The model's cone geometry on the DEM cells");
    ASSERT_NE(section, std::string::npos);
    EXPECT_NE(md.find("| Gaussian σ = 0.4, Ad = 2.4 | 1 | 0.9 | – | 1.02 |", section), std::string::npos) << md.substr(section, 1200);
    EXPECT_NE(md.find("| Gaussian σ = 0.4, Ad = 12 | 3 | 0.9 ± ", section), std::string::npos) << md.substr(section, 1200);

    CompareOptions o = s.options;
    o.output = dir() + "/agreement_claims.csv";
    o.claims = dir() + "/claims.csv";
    o.report.clear();
    run_compare(o);
    const io::CsvTable t = io::read_csv(o.claims);
    EXPECT_EQ(t.rows.size(), evaluate_claims(s).size());
    EXPECT_EQ(t.text(1, "claim"), "⟨Ω_tot⟩ at Ad = 12");
    EXPECT_EQ(t.text(1, "verdict"), "agrees");
    EXPECT_NEAR(t.number(1, "ours_mean"), 2.2, 1e-12);
    EXPECT_FALSE(t.meta("provenance.00.tool").empty());
}

namespace {
const Claim& find_claim(const std::vector<Claim>& claims, const std::string& name) {
    const auto it = std::find_if(claims.begin(), claims.end(), [&](const Claim& c) { return c.claim == name; });
    if (it == claims.end()) throw std::runtime_error("no claim " + name);
    return *it;
}
// One run per (Ad, gap law, Omega(r)), Gaussian sigma 0.4 unless given; each with the same model.
struct RunSpec { double ad; Quantile gap; std::function<double(double)> omega; double sigma = 0.4; int n = 4000; double phi_lo = 0.3; };  // n apart: seeds of one case
Study study_of(const std::vector<RunSpec>& specs) {
    CompareOptions o;
    int k = 0;
    for (const auto& r : specs) {
        const std::string p = dir() + "/spec" + std::to_string(k++) + ".h5";
        write_local(p, "gaussian", r.sigma, r.ad, r.phi_lo, 10, 12, 4, 6, r.n, r.gap, r.omega);
        o.dem.push_back(p);
    }
    write_model(dir() + "/mspec.h5", "gaussian", 0.4, "sigma=0.4,distribution=gaussian");
    o.model = {dir() + "/mspec.h5"};
    o.report = dir() + "/compare/report.md";
    Study s = load_study(o);
    compute_agreement(s);
    return s;
}
const Quantile rayleigh1 = [](double u) { return std::sqrt(-2 * std::log(1 - u)); };  // mode 1, 3.4e-4 beyond 4
const Quantile uniform1 = [](double u) { return u; };
const Quantile exponential = [](double u) { return -0.3 * std::log(1 - u); };        // mode at 0
}  // namespace

TEST(CompareClaims, TheMonteCarloExampleIsAlsoTestedOnThePapersBeds) {
    // The paper's beds alone: σ = 0.4 at 2.2π and σ = 0.1 at 2.0π, two seeds each. Over every σ
    // the mean of the two cases is 2.1π, σ = 0.4 agreeing and σ = 0.1 not (partly); the σ = 0.4
    // row takes its one case, 2.2π with SE 0 over its seeds (agrees).
    const auto flat = [](double v) { return [v](double) { return v * M_PI; }; };
    const auto mixed = evaluate_claims(study_of({{12, {}, flat(2.2)}, {12, {}, flat(2.2), 0.4, 4010}, {12, {}, flat(2.0), 0.1},
                                                 {12, {}, flat(2.0), 0.1, 4010}}));
    const Claim& every_sigma = find_claim(mixed, "⟨Ω_tot⟩ at Ad = 12");
    EXPECT_EQ(every_sigma.n, 2);
    EXPECT_NEAR(every_sigma.value, 2.1, 1e-9);
    EXPECT_EQ(every_sigma.verdict, Verdict::partly) << every_sigma.ours;
    EXPECT_NE(every_sigma.ours.find("2.1π ± 0.1π (−4.5 %) over 2 cases, 2π ± "), std::string::npos) << every_sigma.ours;
    EXPECT_NE(every_sigma.ours.find("(Gaussian σ = 0.1) to 2.2π ± "), std::string::npos) << every_sigma.ours;
    EXPECT_NE(every_sigma.ours.find("(Gaussian σ = 0.4); 1 of 2 agree (agree: Gaussian σ = 0.4)"), std::string::npos) << every_sigma.ours;
    const Claim& papers = find_claim(mixed, "⟨Ω_tot⟩ at Ad = 12, σ = 0.4 (both distributions)");
    EXPECT_EQ(papers.n, 1);
    EXPECT_NEAR(papers.value, 2.2, 1e-9);
    EXPECT_NEAR(papers.se, 0, 1e-9);
    EXPECT_EQ(papers.verdict, Verdict::agrees);
    // Two cases agree (one seed each, within the digit), one differs (two seeds, SE 0): partly,
    // and the smaller side, the differing case, is named.
    const Claim two_one = find_claim(evaluate_claims(study_of({{12, {}, flat(2.2)}, {12, {}, flat(2.21), 0.2}, {12, {}, flat(2.0), 0.1},
                                                               {12, {}, flat(2.0), 0.1, 4010}})),
                                     "⟨Ω_tot⟩ at Ad = 12");
    EXPECT_EQ(two_one.verdict, Verdict::partly) << two_one.ours;
    EXPECT_NE(two_one.ours.find("2 of 3 agree (differ: Gaussian σ = 0.1)"), std::string::npos) << two_one.ours;
}

TEST(CompareClaims, TheGapLawClaimsFollowTheGapsDistribution) {
    // Rayleigh gaps (scale r_p0: mode r_p0) at Ad = 12 and 2.4, uniform ones on [0, r_p0] at 0.48
    // and non-adhesive: both claims hold; and two sigmas with the same gaps at one Ad: KS 0.
    const auto ok = evaluate_claims(study_of({{12, rayleigh1, {}}, {2.4, rayleigh1, {}}, {0.48, uniform1, {}}, {0, uniform1, {}},
                                              {0.48, uniform1, {}, 0.2}}));
    const Claim& peak = find_claim(ok, "d_s: a peak near r_p0, gone beyond 4 r_p0, at Ad = 12 and 2.4");
    EXPECT_EQ(peak.verdict, Verdict::holds) << peak.ours;
    EXPECT_EQ(peak.n, 2);
    EXPECT_NE(peak.ours.find("peak at 0.95 r_p0"), std::string::npos) << peak.ours;  // the bin [0.9, 1.0) holds the mode 1
    const Claim& flat = find_claim(ok, "d_s: uniform on [0, r_p0] at Ad ≤ 0.48 and non-adhesive");
    EXPECT_EQ(flat.verdict, Verdict::holds) << flat.ours;
    EXPECT_EQ(flat.n, 3) << "cases: σ = 0.4 and 0.2 at Ad = 0.48, σ = 0.4 non-adhesive";
    EXPECT_NE(flat.ours.find("Ad = 0.48: 2 of 2 cases, 100 % ≤ r_p0"), std::string::npos) << flat.ours;
    const Claim& same = find_claim(ok, "d_s distribution at one Ad independent of σ and distribution");
    EXPECT_EQ(same.n, 1);
    EXPECT_NEAR(same.value, 0, 1e-12);
    EXPECT_EQ(same.verdict, Verdict::holds);
    // Swapped: exponential gaps (mode 0) at Ad = 12 and Rayleigh ones (39 % below r_p0) at 0.48.
    const auto bad = evaluate_claims(study_of({{12, exponential, {}}, {0.48, rayleigh1, {}}, {0.48, uniform1, {}, 0.2}}));
    EXPECT_EQ(find_claim(bad, "d_s: a peak near r_p0, gone beyond 4 r_p0, at Ad = 12 and 2.4").verdict, Verdict::fails);
    const Claim& notflat = find_claim(bad, "d_s: uniform on [0, r_p0] at Ad ≤ 0.48 and non-adhesive");
    EXPECT_EQ(notflat.verdict, Verdict::fails) << notflat.ours;
    // Case by case at Ad = 0.48: σ = 0.2 uniform holds, σ = 0.4 Rayleigh (1 - e^-1/2 = 39.3 % of
    // them <= 1) does not and is named; pooled they would read 69.7 %.
    EXPECT_NE(notflat.ours.find("Ad = 0.48: 1 of 2 cases, 39.4–100 % ≤ r_p0"), std::string::npos) << notflat.ours;
    EXPECT_NE(notflat.ours.find("(not: Gaussian σ = 0.4 39.4 % ≤ r_p0, KS to uniform 0.21)"), std::string::npos) << notflat.ours;
    const Claim& differ = find_claim(bad, "d_s distribution at one Ad independent of σ and distribution");
    EXPECT_EQ(differ.verdict, Verdict::fails);
    EXPECT_GT(differ.value, 0.3);  // sup |F_Rayleigh - F_uniform| = 0.39 at 1 (sampled)
}

TEST(CompareClaims, OmegaAndPcSetByAdAloneCompareTheCasesAtOneAd) {
    const std::string omega_claim = "⟨Ω_tot⟩ set by Ad alone, whatever σ and distribution";
    const std::string pc_claim = "p_c (pooled ΣZ/Σn_b) set by Ad alone, whatever σ and distribution";
    auto omega_of = [](double over_pi) { return [over_pi](double) { return over_pi * M_PI; }; };
    // Two cases at Ad = 12 (σ = 0.4 and 0.2), two seeds each (4000 and 4010 particles, the same Ω): SE 0.
    const auto same = evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.2), 0.4, 4010}, {12, {}, omega_of(2.2), 0.2},
                                                {12, {}, omega_of(2.2), 0.2, 4010}}));
    EXPECT_EQ(find_claim(same, omega_claim).verdict, Verdict::holds);
    EXPECT_EQ(find_claim(same, omega_claim).n, 1) << "one Ad with two cases";
    EXPECT_EQ(find_claim(same, pc_claim).verdict, Verdict::holds) << "write_local's Z and n_b are the same in every case";
    // 2.2π against 2.4π with SE 0: 0.2π apart, beyond one unit of the paper's digit (0.1π).
    const auto apart = evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.2), 0.4, 4010}, {12, {}, omega_of(2.4), 0.2},
                                                 {12, {}, omega_of(2.4), 0.2, 4010}}));
    const Claim& a = find_claim(apart, omega_claim);
    EXPECT_EQ(a.verdict, Verdict::fails);
    EXPECT_NEAR(a.value, 0.2, 1e-9);
    EXPECT_EQ(a.ours.rfind("Ad = 12: 2.2π ± ", 0), 0u) << a.ours;
    EXPECT_NE(a.ours.find("π (Gaussian σ = 0.4) to 2.4π ± "), std::string::npos) << a.ours;
    EXPECT_NE(a.ours.find("π (Gaussian σ = 0.2) over 2 cases"), std::string::npos) << a.ours;
    // One seed each: 0.2π apart cannot be told from seed-to-seed scatter; 0.02π and 0.08π are
    // within the digit (2.2π and 2.28π both print as 2.2π, or 2.3π: not told apart at the paper's
    // precision).
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.4), 0.2}})), omega_claim).verdict,
              Verdict::undecided);
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.22), 0.2}})), omega_claim).verdict,
              Verdict::holds);
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.28), 0.2}})), omega_claim).verdict,
              Verdict::holds);
    // One case per Ad: nothing to compare.
    EXPECT_EQ(find_claim(evaluate_claims(two_case_study(2)), omega_claim).verdict, Verdict::no_data);
    // Seeds that scatter: 2.25π ± 0.05π against 2.4π ± 0.05π, 0.15π apart, within 0.1π + 2 · 0.071π.
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.3), 0.4, 4010}, {12, {}, omega_of(2.35), 0.2},
                                                   {12, {}, omega_of(2.45), 0.2, 4010}})),
                         omega_claim).verdict,
              Verdict::holds);
    // 2.2π ± 0.01π against 2.345π ± 0.01π (two seeds each): 0.145π apart, beyond 0.1π + 2 combined
    // SE (0.128π) but within 0.1π + t = 4.30 of them (0.161π): holds.
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.19)}, {12, {}, omega_of(2.21), 0.4, 4010}, {12, {}, omega_of(2.335), 0.2},
                                                   {12, {}, omega_of(2.355), 0.2, 4010}})),
                         omega_claim).verdict,
              Verdict::holds);
    // Every pair counts: the extremes, one seed each at 2.18π and 2.52π, are within their errors
    // (SE s_p = 0.079π each, pooled from the inner cases' seeds: 0.34π ≤ 0.1π + t(8) 0.112π =
    // 0.358π), and so is each extreme against the far inner case (0.29π ≤ 0.1π + t(8) 0.0866π =
    // 0.2997π), but the two inner cases of five seeds each, 2.23π and 2.47π (SE 0.035π, their
    // difference's 0.05π), are not (0.24π > 0.1π + t(8) 0.05π = 0.215π).
    std::vector<RunSpec> every_pair{{12, {}, omega_of(2.18), 0.1}, {12, {}, omega_of(2.52), 0.4}};
    for (int k = 0; k < 5; ++k) {
        const double off = 0.05 * (k - 2);  // seeds' SD 0.079
        every_pair.push_back({12, {}, omega_of(2.23 + off), 0.2, 4000 + 10 * k});
        every_pair.push_back({12, {}, omega_of(2.47 + off), 0.3, 4000 + 10 * k});
    }
    const Claim pairs = find_claim(evaluate_claims(study_of(every_pair)), omega_claim);
    EXPECT_EQ(pairs.verdict, Verdict::fails) << pairs.ours;
    EXPECT_NE(pairs.ours.find("2.18π ± 0.079π (Gaussian σ = 0.1) to 2.52π ± 0.079π (Gaussian σ = 0.4) over 4 cases"), std::string::npos)
        << pairs.ours;
    // Two Ads: one undecided (one seed each), one failing: it does not hold.
    const auto two_ads = evaluate_claims(study_of({{12, {}, omega_of(2.2)}, {12, {}, omega_of(2.2), 0.4, 4010}, {12, {}, omega_of(2.4), 0.2},
                                                   {12, {}, omega_of(2.4), 0.2, 4010}, {2.4, {}, omega_of(2.6)}, {2.4, {}, omega_of(2.8), 0.2}}));
    EXPECT_EQ(find_claim(two_ads, omega_claim).verdict, Verdict::fails);
    EXPECT_EQ(find_claim(two_ads, omega_claim).n, 2) << "two Ad values compared";
}

TEST(CompareClaims, ANoisyTwoSeedCaseNoLongerAgreesOnItsLuck) {
    // At Ad = 12: 2.05π from seeds 2.04π and 2.06π (its own SE 0.01π, t(1) = 12.7: 0.15π ≤ 0.127π +
    // 0.05π would agree) beside three cases whose seeds differ by 0.001π. Pooled: s_p = 0.0071π at
    // 4 dof, SE 0.005π, t 2.78: 0.15π > 0.014π + 0.05π, it differs.
    const auto omega_of = [](double v) { return [v](double) { return v * M_PI; }; };
    const auto claims = evaluate_claims(study_of({{12, {}, omega_of(2.04), 0.1}, {12, {}, omega_of(2.06), 0.1, 4010},
                                                  {12, {}, omega_of(2.2), 0.2}, {12, {}, omega_of(2.201), 0.2, 4010},
                                                  {12, {}, omega_of(2.19), 0.3}, {12, {}, omega_of(2.191), 0.3, 4010},
                                                  {12, {}, omega_of(2.21), 0.4}, {12, {}, omega_of(2.211), 0.4, 4010}}));
    const Claim& c = find_claim(claims, "⟨Ω_tot⟩ at Ad = 12");
    EXPECT_EQ(c.verdict, Verdict::partly) << c.ours;
    EXPECT_NE(c.ours.find("3 of 4 agree (differ: Gaussian σ = 0.1)"), std::string::npos) << c.ours;
    EXPECT_NE(c.ours.find("2.05π ± 0.005π (Gaussian σ = 0.1)"), std::string::npos) << c.ours;
    // The report shows the pooled scatter per Ad: SD 0.0071π, 4 dof, and Bartlett's p.
    const std::string md = report_markdown(study_of({{12, {}, omega_of(2.04), 0.1}, {12, {}, omega_of(2.06), 0.1, 4010},
                                                     {12, {}, omega_of(2.2), 0.2}, {12, {}, omega_of(2.201), 0.2, 4010}}), {});
    const auto table = md.find("The seeds' scatter");
    ASSERT_NE(table, std::string::npos);
    EXPECT_NE(md.find("| ⟨Ω_tot⟩/π | 0.01 (2 dof, p ", table), std::string::npos) << md.substr(table, 900);
}

TEST(CompareClaims, OmegaFlatInRadiusAndFallingWithAdAndPcOverEveryAdhesiveRun) {
    const auto flat = evaluate_claims(study_of({{12, {}, [](double) { return 2.2 * M_PI; }}, {0, {}, [](double) { return 3.2 * M_PI; }}}));
    // Every case with the same number of seeds: one number in the summary, not a range.
    EXPECT_NE(report_markdown(study_of({{12, {}, {}}, {12, {}, [](double) { return 2.3 * M_PI; }}}), {}).find("2 seeds per case"), std::string::npos);
    EXPECT_NE(report_markdown(two_case_study(2), {}).find("1–2 seeds per case"), std::string::npos);
    const Claim& f = find_claim(flat, "⟨Ω_tot⟩ does not depend on the particle radius");
    EXPECT_EQ(f.verdict, Verdict::holds);
    EXPECT_NEAR(f.value, 0, 1e-9);
    const Claim& falls = find_claim(flat, "⟨Ω_tot⟩ falls as Ad grows");
    EXPECT_EQ(falls.verdict, Verdict::holds);  // one run per Ad: steps without an SE count by their sign
    EXPECT_NE(falls.ours.find("Gaussian σ = 0.4: non-adhesive 3.2π (1 seed), Ad = 12 2.2π (1 seed)"), std::string::npos) << falls.ours;
    EXPECT_NEAR(falls.value, 2.2, 1e-9);
    EXPECT_EQ(falls.n, 1);
    // Within each case, not pooled over cases: σ = 0.4 falls from 3.3π (non-adhesive) to 3.2π
    // (Ad = 0.015), σ = 0.1 from 3.0π to 2.2π (Ad = 12). Pooled per Ad, non-adhesive (3.15π) would
    // lie below Ad = 0.015 and the claim would fail; it holds in each case.
    const auto omega_of = [](double v) { return [v](double) { return v * M_PI; }; };
    const auto mixed = evaluate_claims(study_of({{0, {}, omega_of(3.3)}, {0.015, {}, omega_of(3.2)}, {0, {}, omega_of(3.0), 0.1},
                                                 {12, {}, omega_of(2.2), 0.1}}));
    const Claim& m = find_claim(mixed, "⟨Ω_tot⟩ falls as Ad grows");
    EXPECT_EQ(m.verdict, Verdict::holds) << m.ours;
    EXPECT_EQ(m.n, 2);
    // Two seeds at each end: a step of 0.1π against seeds 0.2π apart (SE 0.1π each) is undecided;
    // against seeds 0.02π apart it holds; rising by 0.1π does not hold.
    const auto two_seeds = [&](double nonadh, double at12, double spread) {
        return find_claim(evaluate_claims(study_of({{0, {}, omega_of(nonadh - spread / 2)}, {0, {}, omega_of(nonadh + spread / 2), 0.4, 4010},
                                                    {12, {}, omega_of(at12 - spread / 2)}, {12, {}, omega_of(at12 + spread / 2), 0.4, 4010}})),
                          "⟨Ω_tot⟩ falls as Ad grows")
            .verdict;
    };
    EXPECT_EQ(two_seeds(2.3, 2.2, 0.2), Verdict::undecided);
    EXPECT_EQ(two_seeds(2.3, 2.2, 0.02), Verdict::holds);
    EXPECT_EQ(two_seeds(2.2, 2.3, 0.02), Verdict::fails);
    EXPECT_EQ(two_seeds(2.2, 2.25, 0.2), Verdict::undecided) << "a rise within t SE";
    // A fall of 0.045π against SE 0.01π at each end: beyond 2 combined SE (0.028π) but within
    // t = 4.30 of them (Welch's 2 degrees of freedom: 0.061π), so undecided.
    EXPECT_EQ(two_seeds(2.245, 2.2, 0.02), Verdict::undecided);
    // The text marks the step that decides: within t SE, or a rise.
    const auto marked = [&](double nonadh, double at12, double spread) {
        return find_claim(evaluate_claims(study_of({{0, {}, omega_of(nonadh - spread / 2)}, {0, {}, omega_of(nonadh + spread / 2), 0.4, 4010},
                                                    {12, {}, omega_of(at12 - spread / 2)}, {12, {}, omega_of(at12 + spread / 2), 0.4, 4010}})),
                          "⟨Ω_tot⟩ falls as Ad grows")
            .ours;
    };
    EXPECT_NE(marked(2.3, 2.2, 0.2).find("Ad = 12 2.2π ± 0.1π (step within t SE)"), std::string::npos) << marked(2.3, 2.2, 0.2);
    EXPECT_NE(marked(2.2, 2.3, 0.02).find("Ad = 12 2.3π ± 0.01π (rises beyond t SE)"), std::string::npos) << marked(2.2, 2.3, 0.02);
    EXPECT_EQ(marked(2.3, 2.2, 0.02).find("(step"), std::string::npos) << "a clear fall is not marked";
    // One seed at Ad = 12 against two 0.2π apart non-adhesive (SE 0.1π): a fall of 0.1π is within
    // t (12.7) times the known SE, so undecided, not counted by its sign.
    const auto one_end = evaluate_claims(study_of({{0, {}, omega_of(2.2)}, {0, {}, omega_of(2.4), 0.4, 4010}, {12, {}, omega_of(2.2)}}));
    EXPECT_EQ(find_claim(one_end, "⟨Ω_tot⟩ falls as Ad grows").verdict, Verdict::undecided);
    // A single seed at an Ad where another case scatters takes that scatter: σ = 0.4 falls 0.2π
    // to one seed at Ad = 12, where σ = 0.1's seeds are 0.1π apart (s_p 0.071π, 1 dof). Widened
    // from its non-adhesive SE alone (0.001π × √3 × 12.7) the fall would be clear; against the
    // pooled SE, Welch's ≈ 1 dof (t ≈ 12.7 × 0.071π) it is within t SE: undecided. σ = 0.1 falls
    // 1.0π against 12.7 × 0.05π: clear.
    const auto pooled_single = evaluate_claims(study_of({{0, {}, omega_of(3.199)}, {0, {}, omega_of(3.201), 0.4, 4010},
                                                         {0, {}, omega_of(3.199), 0.1}, {0, {}, omega_of(3.201), 0.1, 4010},
                                                         {12, {}, omega_of(3.0)}, {12, {}, omega_of(2.15), 0.1}, {12, {}, omega_of(2.25), 0.1, 4010}}));
    const Claim& ps = find_claim(pooled_single, "⟨Ω_tot⟩ falls as Ad grows");
    EXPECT_EQ(ps.verdict, Verdict::undecided) << ps.ours;
    EXPECT_NE(ps.ours.find("Ad = 12 3π ± 0.071π (1 seed) (step within t SE)"), std::string::npos) << ps.ours;
    EXPECT_NE(ps.ours.find("Ad = 12 2.2π ± 0.05π;"), std::string::npos) << ps.ours;
    // Every case counts: σ = 0.4 falls, σ = 0.1 rises (one seed each, by sign): does not hold, and
    // the shorter case is named.
    const auto one_rises = evaluate_claims(study_of({{0, {}, omega_of(3.2)}, {0.48, {}, omega_of(2.9)}, {12, {}, omega_of(2.2)},
                                                     {0, {}, omega_of(2.0), 0.1}, {12, {}, omega_of(2.3), 0.1}}));
    const Claim& r = find_claim(one_rises, "⟨Ω_tot⟩ falls as Ad grows");
    EXPECT_EQ(r.verdict, Verdict::fails);
    EXPECT_NE(r.ours.find("1 more size distribution at fewer Ad: 0 of 1 falling (Gaussian σ = 0.1 rises)"), std::string::npos) << r.ours;
    EXPECT_NEAR(r.value, 2.25, 1e-9) << "both cases reach Ad = 12";
    // An Ad without a finite value (both seeds NaN) leaves the series: σ = 0.4 is read from
    // non-adhesive to Ad = 12 (falls); σ = 0.1 keeps one Ad and drops out (n = 1).
    const auto nan_ad = evaluate_claims(study_of({{0, {}, omega_of(3.2)}, {0.48, {}, omega_of(NAN)}, {0.48, {}, omega_of(NAN), 0.4, 4010},
                                                  {12, {}, omega_of(2.2)}, {0, {}, omega_of(3.0), 0.1}, {12, {}, omega_of(NAN), 0.1}}));
    const Claim& nn = find_claim(nan_ad, "⟨Ω_tot⟩ falls as Ad grows");
    EXPECT_EQ(nn.verdict, Verdict::holds) << nn.ours;
    EXPECT_EQ(nn.n, 1);
    EXPECT_NEAR(nn.value, 2.2, 1e-9);
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, omega_of(2.2)}})), "⟨Ω_tot⟩ falls as Ad grows").verdict, Verdict::no_data);
    // Ad = 0.015 against non-adhesive, each size distribution against itself: σ = 0.4 at both Ad
    // with one φ_local profile holds, though σ = 0.1 non-adhesive is far denser (across σ the
    // pair would measure σ).
    // With σ = 0.4 at Ad = 0.48 too, 0.1 looser in every bin, the row gives that step for scale.
    const auto low = evaluate_claims(study_of({{0, {}, {}}, {0.015, {}, {}}, {0, {}, {}, 0.1, 4000, 0.5}, {0.48, {}, {}, 0.4, 4000, 0.2}}));
    const Claim& close = find_claim(low, "⟨φ_local⟩(r): Ad = 0.015 close to non-adhesive");
    EXPECT_EQ(close.n, 1);
    EXPECT_EQ(close.verdict, Verdict::holds) << close.ours;
    EXPECT_NE(close.ours.find("(Gaussian σ = 0.4, non-adhesive vs Gaussian σ = 0.4, Ad = 0.015; rms difference 0)"), std::string::npos) << close.ours;
    EXPECT_NE(close.ours.find("; for scale, Ad = 0.015 to Ad = 0.48 of one distribution and σ: Gaussian σ = 0.4 "), std::string::npos) << close.ours;
    EXPECT_NE(close.ours.find(" SE (rms difference 0.1)"), std::string::npos) << close.ours;
    // Omega = (2 + 0.5 r) pi on r uniform in [0.6, 1.4]: between the 5th and 95th percentiles of
    // r (0.64, 1.36) the line changes by 0.5 * 0.72 / 2.5 = 14.4 % of its mean (the outer bin
    // centres, 0.65 .. 1.35, would give 14 %); and rising with Ad.
    const auto sloped = evaluate_claims(study_of({{12, {}, [](double r) { return (2 + 0.5 * r) * M_PI; }}, {0, {}, [](double) { return 2.0 * M_PI; }}}));
    const Claim& s = find_claim(sloped, "⟨Ω_tot⟩ does not depend on the particle radius");
    EXPECT_EQ(s.verdict, Verdict::fails);
    EXPECT_NEAR(s.value, 0.5 * 0.72 / 2.5, 0.001);
    EXPECT_EQ(find_claim(sloped, "⟨Ω_tot⟩ falls as Ad grows").verdict, Verdict::fails);
    // p_c of the adhesive cases: three seeds at Ad = 12 (5/11, SE 0: differs from 0.3) and one at
    // 2.4 (6/12, 0.2 off with no SE: undecided), so the row differs; its number is the mean of
    // the two cases. (A copy: the claims are a temporary.)
    const Study two = two_case_study(3);
    const Claim pc = find_claim(evaluate_claims(two), "p_c, adhesive (every case at Ad > 0), pooled ΣZ/Σn_b");
    EXPECT_EQ(pc.n, 2);
    EXPECT_EQ(pc.verdict, Verdict::differs);
    EXPECT_NEAR(pc.value, (5.0 / 11 + 0.5) / 2, 1e-12);
    EXPECT_NE(pc.ours.find("(Gaussian σ = 0.4) to 0.5 (Gaussian σ = 0.4, 1 seed); 0 of 2 agree, 1 differ, 1 undecided"), std::string::npos) << pc.ours;
}

TEST(CompareClaims, NumbersAreTestedCaseByCaseNotAsAMeanOverTheStudysMixOfCases) {
    // p_c 0.2 at Ad = 12 and 0.4 at Ad = 0.48, two seeds each: the mean over the four runs is
    // 0.3 ± 0.058 and would agree with the paper's 0.3; each case alone is 0.1 off with SE 0.
    auto study = [](double z12, double z048) {
        CompareOptions o;
        int k = 0;
        for (auto [ad, z] : {std::pair{12.0, z12}, {0.48, z048}})
            for (int seed = 0; seed < 2; ++seed) {
                const std::string p = dir() + "/pc" + std::to_string(k++) + ".h5";
                write_local(p, "gaussian", 0.4, ad, 0.3, 10, 10, z, z, 4000 + 10 * seed);
                o.dem.push_back(p);
            }
        write_model(dir() + "/mpc.h5", "gaussian", 0.4, "sigma=0.4,distribution=gaussian");
        o.model = {dir() + "/mpc.h5"};
        o.report = dir() + "/compare/report.md";
        return load_study(o);
    };
    const std::string row = "p_c, adhesive (every case at Ad > 0), pooled ΣZ/Σn_b";
    const Claim split = find_claim(evaluate_claims(study(2, 4)), row);
    EXPECT_EQ(split.verdict, Verdict::differs) << split.ours;
    EXPECT_EQ(split.n, 2);
    EXPECT_NEAR(split.value, 0.3, 1e-12) << "the mean of the cases";
    EXPECT_NE(split.ours.find("0 of 2 agree"), std::string::npos) << split.ours;
    const Claim one_of_two = find_claim(evaluate_claims(study(3, 4)), row);
    EXPECT_EQ(one_of_two.verdict, Verdict::partly) << one_of_two.ours;
    EXPECT_NE(one_of_two.ours.find("0.3 ± 0 (Gaussian σ = 0.4) to 0.4 ± 0 (Gaussian σ = 0.4); 1 of 2 agree (agree: Gaussian σ = 0.4, Ad = 12)"),
              std::string::npos) << one_of_two.ours;
    const Claim both = find_claim(evaluate_claims(study(3, 3)), row);
    EXPECT_EQ(both.verdict, Verdict::agrees) << both.ours;
    EXPECT_NE(both.ours.find("2 of 2 agree"), std::string::npos) << both.ours;
}

TEST(CompareClaims, ANaNOmegaAndAModelOfAnotherCaseDoNotDecideARow) {
    // Ω = 2.2π (1 ± 1 %, ripples within each size bin, none across) but one NaN (its particle is
    // left out, as in the size profile): flat; before, the NaN mean made it "not flat".
    const auto nan_one = evaluate_claims(
        study_of({{12, {}, [](double r) { return r < 0.6002 ? NAN : 2.2 * M_PI * (1 + 0.01 * std::sin(2000 * r)); }}}));
    const Claim flat = find_claim(nan_one, "⟨Ω_tot⟩ does not depend on the particle radius");
    EXPECT_EQ(flat.verdict, Verdict::holds) << flat.ours;
    EXPECT_LT(flat.value, 0.01);
    // Two cases and the one model run, of Gaussian σ = 0.4: the σ = 0.1 case is set against it
    // (labelled in the agreement table) but the model-vs-DEM rows judge the matching case only.
    const Study s = study_of({{12, {}, {}}, {12, {}, {}, 0.1}});
    ASSERT_EQ(s.rows.size(), 2u);
    EXPECT_EQ(std::count_if(s.rows.begin(), s.rows.end(), [](const Agreement& a) { return !a.distribution_matches; }), 1);
    for (const char* row : {"model vs DEM: ⟨φ_local⟩(r) profiles", "model vs DEM: φ_local distributions"})
        EXPECT_EQ(find_claim(evaluate_claims(s), row).n, 1) << row;
}

TEST(CompareClaims, PhiLocalRisesAsAdFallsAtEverySize) {
    // Gaussian σ = 0.4, φ_local 0.1 lower at each larger Ad in every size bin: every step falls.
    const std::string row = "⟨φ_local⟩(r) rises as Ad falls, at every r";
    const Claim falls = find_claim(evaluate_claims(study_of({{0, {}, {}, 0.4, 4000, 0.5}, {0.48, {}, {}, 0.4, 4000, 0.4}, {12, {}, {}, 0.4, 4000, 0.3}})), row);
    EXPECT_EQ(falls.verdict, Verdict::holds) << falls.ours;
    EXPECT_EQ(falls.n, 1);
    EXPECT_GT(falls.value, 2);
    // Ad = 12 0.0005 below Ad = 0.48 (≈ 1 combined SE in a full bin: the bins hold ≈ 500 particles
    // whose φ spans 0.025, SEM ≈ 0.0003 each): those steps fall within noise (undecided); denser: a rise.
    const Claim level = find_claim(evaluate_claims(study_of({{0, {}, {}, 0.4, 4000, 0.5}, {0.48, {}, {}, 0.4, 4000, 0.4}, {12, {}, {}, 0.4, 4000, 0.3995}})), row);
    EXPECT_EQ(level.verdict, Verdict::undecided) << level.ours;
    EXPECT_NE(level.ours.find(" 0 rise by > 2 SE"), std::string::npos) << level.ours;
    EXPECT_GT(level.value, 0) << "a fall, not a rise";
    EXPECT_LT(level.value, 2);
    const Claim rises = find_claim(evaluate_claims(study_of({{0, {}, {}, 0.4, 4000, 0.5}, {0.48, {}, {}, 0.4, 4000, 0.4}, {12, {}, {}, 0.4, 4000, 0.45}})), row);
    EXPECT_EQ(rises.verdict, Verdict::fails) << rises.ours;
    EXPECT_NE(rises.ours.find("(Gaussian σ = 0.4, Ad = 0.48 → Ad = 12 at r = "), std::string::npos) << rises.ours;
    // A σ = 0.1 case at one Ad has no step.
    EXPECT_EQ(find_claim(evaluate_claims(study_of({{12, {}, {}, 0.1}})), row).verdict, Verdict::no_data);
}
