// The size distributions beyond the paper's (uniform, bimodal, measured tables): their moments
// against the formulas of docs/size-distributions.md, KS distances of samples to the exact CDFs,
// the volume -> number conversion of a table worked by hand, the record round trip, and the
// messages for bad tables. Fixed seeds.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include <unistd.h>
#include "core/error.hpp"
#include "core/size_distribution.hpp"
#include "core/ziggurat.hpp"
#include "io/parameter_set.hpp"
#include "io/size_table.hpp"
#include "../support/sample_checks.hpp"

using namespace sizetopo;
using namespace sizetopo::testing;

namespace {
std::vector<double> sample(const SizeDistribution& d, std::size_t n, std::uint64_t seed) {
    SizeSampler s(d);
    return draws(n, seed, [&](Rng& r) { return s(r); });
}
std::string write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("sizetopo_test_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(path) << text;
    return path.string();
}
std::string error_of(const std::string& path) {
    try {
        SizeDistribution d;
        io::set_size_distribution(d, "table:" + path, false);
    } catch (const Error& e) {
        return std::to_string(int(e.code())) + " " + e.what();
    }
    return "no error";
}
}  // namespace

TEST(SizeDistribution, UniformMomentsAndKS) {
    SizeDistribution d;
    io::set_size_distribution(d, "uniform", false);
    d.sigma = 0.3;
    const auto x = sample(d, 100000, 3);
    EXPECT_NEAR(mean_of(x), 1.0, 0.004);
    EXPECT_NEAR(std::sqrt(var_of(x)), 0.3, 0.003);
    EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(x.size()));
    for (double v : x) ASSERT_TRUE(v >= 1 - std::sqrt(3.0) * 0.3 && v <= 1 + std::sqrt(3.0) * 0.3);
    d.r_max = 1.2;  // truncation: uniform on (1 - sqrt(3) 0.3, 1.2)
    const auto t = sample(d, 50000, 4);
    EXPECT_NEAR(mean_of(t), 0.5 * (1 - std::sqrt(3.0) * 0.3 + 1.2), 0.004);
    EXPECT_LT(ks_distance(t, [&](double v) { return d.cdf(v); }), ks_critical(t.size()));
}

TEST(SizeDistribution, BimodalPeaksMeanAndKS) {
    SizeDistribution d;
    io::set_size_distribution(d, "bimodal:3,0.25", false);
    d.sigma = 0.05;
    const double m1 = 1 / (0.75 + 0.25 * 3), m2 = 3 * m1;  // 0.6667 and 2
    const auto x = sample(d, 100000, 5);
    EXPECT_NEAR(mean_of(x), 1.0, 0.005);
    const double sd = std::sqrt(0.75 * m1 * m1 * (1 + 0.0025) + 0.25 * m2 * m2 * (1 + 0.0025) - 1);
    EXPECT_NEAR(std::sqrt(var_of(x)), sd, 0.005);
    std::size_t large = 0;
    for (double v : x) large += v > 0.5 * (m1 + m2);
    EXPECT_NEAR(double(large) / x.size(), 0.25, 0.005);
    EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(x.size()));
    // sigma 0: a binary mixture of exactly two sizes, not monodisperse.
    d.sigma = 0;
    EXPECT_FALSE(d.single_size());
    for (double v : sample(d, 1000, 6)) ASSERT_TRUE(std::abs(v - m1) < 1e-12 || std::abs(v - m2) < 1e-12) << v;
    EXPECT_THROW(io::set_size_distribution(d, "bimodal:0.5,0.3", false), Error);
    EXPECT_THROW(io::set_size_distribution(d, "bimodal:2", false), Error);
    EXPECT_THROW(io::set_size_distribution(d, "gaussian:2", false), Error);
}

TEST(SizeDistribution, ClassMomentsMatchIntegration) {
    const SizeClass c{1.5, 2.7, 1};
    for (int k = 1; k <= 3; ++k) {
        // Midpoint rule on the density 1 / (r ln(b/a)).
        const int n = 200000;
        double s = 0;
        for (int i = 0; i < n; ++i) {
            const double r = c.lo + (i + 0.5) * (c.hi - c.lo) / n;
            s += std::pow(r, k) / (r * std::log(c.hi / c.lo)) * (c.hi - c.lo) / n;
        }
        EXPECT_NEAR(SizeDistribution::class_moment(c, k), s, 1e-9 * s) << k;
    }
}

TEST(SizeDistribution, VolumeTableToNumberWeightsByHand) {
    // Radii 1-2 um and 2-4 um, half the volume each. <r^3> = (b^3 - a^3) / (3 ln 2): 7 / (3 ln 2)
    // and 56 / (3 ln 2), a ratio of 8, so the number weights are 8/9 and 1/9; <r> = (b - a) / ln 2,
    // so r_p0 = (8/9 * 1 + 1/9 * 2) / ln 2 um = (10/9) / ln 2 um.
    const std::string path = write_temp("two_classes.csv", "radius_um,volume_percent\n1,0\n2,50\n4,50\n");
    SizeDistribution d;
    io::set_size_distribution(d, "table:" + path, false);
    ASSERT_EQ(d.kind, SizeKind::table);
    ASSERT_EQ(d.classes.size(), 2u);
    EXPECT_NEAR(d.classes[0].w, 8.0 / 9.0, 1e-14);
    EXPECT_NEAR(d.classes[1].w, 1.0 / 9.0, 1e-14);
    const double r0 = 10.0 / 9.0 / std::log(2.0) * 1e-6;
    EXPECT_NEAR(d.table_r0, r0, 1e-12 * r0);
    EXPECT_NEAR(d.classes[0].lo, 1e-6 / r0, 1e-12);
    EXPECT_EQ(d.table_sha256.size(), 64u);
    // sigma from <r^2> = (b^2 - a^2) / (2 ln 2).
    const double r2 = (8.0 / 9.0 * 3 / 2 + 1.0 / 9.0 * 12 / 2) / std::log(2.0) * 1e-12;
    EXPECT_NEAR(d.sigma, std::sqrt(r2 / (r0 * r0) - 1), 1e-12);
    // The same table by number: the weights are the shares.
    const std::string num = write_temp("two_classes_n.csv", "diameter_um,number_percent\n2,0\n4,25\n8,75\n");
    SizeDistribution n;
    io::set_size_distribution(n, "table:" + num, false);
    EXPECT_NEAR(n.classes[0].w, 0.25, 1e-14);
    EXPECT_NEAR(n.table_r0, (0.25 * 1 + 0.75 * 2) / std::log(2.0) * 1e-6, 1e-18);
    // Samples: mean 1 (in r_p0), the exact CDF, and the same law from the MC's sampler.
    const auto x = sample(d, 100000, 7);
    EXPECT_NEAR(mean_of(x), 1.0, 0.004);
    EXPECT_NEAR(std::sqrt(var_of(x)), d.sigma, 0.004);
    EXPECT_LT(ks_distance(x, [&](double v) { return d.cdf(v); }), ks_critical(x.size()));
    FastSizeSampler fast(d);
    const auto y = draws(50000, 8, [&](Rng& r) { return fast(r); });
    EXPECT_LT(ks_distance(y, [&](double v) { return d.cdf(v); }), ks_critical(y.size()));
    // /parameters round trip (a checkpoint resumes without the file).
    io::ParameterSet ps;
    io::record_size_extras(d, ps);
    SizeDistribution back;
    back.kind = SizeKind::table;
    io::read_size_extras(ps, back, "test");
    ASSERT_EQ(back.classes.size(), 2u);
    EXPECT_EQ(back.classes[1].hi, d.classes[1].hi);
    EXPECT_EQ(back.classes[0].w, d.classes[0].w);
    EXPECT_EQ(back.table_sha256, d.table_sha256);
    std::filesystem::remove(path);
    std::filesystem::remove(num);
}

TEST(SizeDistribution, BadTablesNameFileAndColumn) {
    const auto check = [](const std::string& name, const std::string& text, const std::string& expect) {
        const std::string path = write_temp(name, text);
        const std::string e = error_of(path);
        EXPECT_EQ(e.substr(0, 2), "3 ") << e;
        EXPECT_NE(e.find(path), std::string::npos) << e;
        EXPECT_NE(e.find(expect), std::string::npos) << e;
        std::filesystem::remove(path);
    };
    check("no_size.csv", "size,volume_percent\n1,0\n2,1\n", "diameter_um");
    check("no_share.csv", "diameter_um,percent\n1,0\n2,1\n", "volume_percent");
    check("first_row.csv", "diameter_um,volume_percent\n1,5\n2,1\n", "must have 0 %");
    check("decreasing.csv", "diameter_um,volume_percent\n1,0\n3,1\n2,1\n", "edges must increase");
    check("negative.csv", "diameter_um,volume_percent\n1,0\n3,-1\n", ">= 0");
    check("empty.csv", "diameter_um,volume_percent\n1,0\n3,0\n", "all percentages are 0");
    check("text.csv", "diameter_um,volume_percent\n1,0\n3,abc\n", "volume_percent");
    SizeDistribution d;
    try {
        io::set_size_distribution(d, "table:/nonexistent/t.csv", false);
        ADD_FAILURE();
    } catch (const Error& e) { EXPECT_EQ(int(e.code()), 4); }
    d.sigma = 0.2;
    EXPECT_THROW(io::set_size_distribution(d, "table:x.csv", true), Error);  // --sigma with a table
    EXPECT_THROW(io::set_size_distribution(d, "table", false), Error);
}
