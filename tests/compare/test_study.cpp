// compare end to end on constructed inputs with known answers: a DEM case whose distributions are
// the model's shifted by known amounts; the agreement table must give those distances.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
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
void write_local(const std::string& path, const std::string& distribution, double sigma, double ad, double phi_lo,
                 double nb_a, double nb_b, double z_a, double z_b, int n = 4000) {
    io::H5Out out;
    std::vector<double> r, phi, z, nb, om;
    std::vector<std::int32_t> included;
    for (int i = 0; i < n; ++i) {
        r.push_back(0.6 + 0.8 * (i + 0.5) / n);
        phi.push_back(phi_lo + 0.2 * (i + 0.5) / n);
        nb.push_back(i % 2 ? nb_b : nb_a);
        z.push_back(i % 2 ? z_b : z_a);
        om.push_back(2.2 * M_PI);
        included.push_back(1);
    }
    r.push_back(1); phi.push_back(0.99); nb.push_back(99); z.push_back(99); om.push_back(0); included.push_back(0);
    out.write("/particles/r_over_r0", r);
    out.write("/particles/phi_local", phi);
    out.write("/particles/z_local", z);
    out.write("/particles/n_neighbours", nb);
    out.write("/particles/omega_tot", om, "sr");
    out.write("/particles/included", included);
    // Every particle has two neighbour pairs: one contact (d_s = 0) and one gap of 0.5 + (i mod 10)/10.
    std::vector<double> ds, offsets{0};
    std::vector<std::int32_t> contact;
    for (int i = 0; i <= n; ++i) {
        ds.push_back(0.0); contact.push_back(1);
        ds.push_back(0.5 + (i % 10) / 10.0); contact.push_back(0);
        offsets.push_back(2.0 * (i + 1));
    }
    out.write("/pairs/ds_over_r0", ds);
    out.write("/pairs/in_contact", contact);
    out.write("/pairs/offsets", offsets);
    out.group("/parameters");
    out.attr("/parameters", "distribution", distribution);
    out.attr("/parameters", "sigma", sigma);
    out.attr("/parameters", "ad", ad);
    out.commit(path);
}

// An mc.h5 with phi uniform on [0.3, 0.5], n_b in {10, 12}, Z in {4, 6} (equal weights), run for `row`.
void write_model(const std::string& path, const std::string& distribution, double sigma, const std::string& row) {
    io::H5Out out;
    std::vector<double> edges, count, density;
    for (int k = 0; k <= 20; ++k) edges.push_back(0.3 + 0.01 * k);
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
    out.group("/parameters");
    out.attr("/parameters", "distribution", distribution);
    out.attr("/parameters", "sigma", sigma);
    io::Provenance p;  // the record granocentric-mc leaves: its command line names the --row
    io::ProvenanceRecord rec{{{"tool", "granocentric-mc"}, {"command_line", "granocentric-mc --params p.csv --row " + row}}};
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
