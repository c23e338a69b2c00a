// Figures: gnuplot produces valid, non-empty PNG and SVG files, atomically.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include "compare/figure.hpp"

using namespace sizetopo::compare;

TEST(Figure, RendersValidPngAndSvg) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
    Figure f;
    f.title = "test";
    f.xlabel = "r / r_{p0}";
    f.ylabel = "{/Symbol f}_{local}";
    f.series = {Series::of("DEM", SeriesStyle::errorbars, {0.5, 1, 1.5}, {0.3, 0.35, 0.4}, {0.01, 0.01, 0.02}),
                Series::of("model", SeriesStyle::lines, {0.5, 1, 1.5}, {0.31, 0.36, 0.41})};
    const std::string base = ::testing::TempDir() + "/fig_test";
    render(f, base);
    EXPECT_TRUE(looks_like_png(base + ".png"));
    EXPECT_TRUE(looks_like_svg(base + ".svg"));
    EXPECT_GT(std::filesystem::file_size(base + ".png"), 1000u);
    for (auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Figure, ScriptHoldsDataInlineAndLabels) {
    Figure f;
    f.xlabel = "Ad";
    f.log_x = true;
    f.series = {Series::of("fit", SeriesStyle::lines, {1e-5, 1}, {2.2, 3.2})};
    const std::string g = gnuplot_script(f, "svg", "x.svg");
    EXPECT_NE(g.find("set logscale x"), std::string::npos);
    EXPECT_NE(g.find("1e-05 2.2"), std::string::npos);
    EXPECT_NE(g.find("title \"fit\""), std::string::npos);
}

TEST(Figure, ANaNBreaksALineAndIsMissingInPoints) {
    // gnuplot joins a line across a 'missing' value and breaks it only at a blank line: a law
    // drawn dotted on both sides of the data must not be one segment across it.
    Figure f;
    f.series = {Series::of("law", SeriesStyle::lines, {1, 2, NAN, 10, 20}, {1, 2, NAN, 3, 4}),
                Series::of("dem", SeriesStyle::points, {1, NAN}, {1, 2})};
    const std::string g = gnuplot_script(f, "svg", "x.svg");
    EXPECT_NE(g.find("$d0 << EOD\n1 1\n2 2\n\n10 3\n20 4\nEOD"), std::string::npos) << g;
    EXPECT_NE(g.find("$d1 << EOD\n1 1\nNaN 2\nEOD"), std::string::npos) << g;
}

TEST(Figure, LooksLikeRejectsOtherFiles) {
    const std::string p = ::testing::TempDir() + "/not_an_image.txt";
    FILE* fp = std::fopen(p.c_str(), "w");
    std::fputs("hello", fp);
    std::fclose(fp);
    EXPECT_FALSE(looks_like_png(p));
    EXPECT_FALSE(looks_like_svg(p));
}

TEST(Figure, AKeyOfLongEntriesTakesOneColumn) {
    // Twelve entries: two columns when they are short, one when an entry is too long for half the
    // width (the canvas is then sized for twelve rows, not six).
    Figure f;
    for (int k = 0; k < 12; ++k) f.series.push_back(Series::of("case " + std::to_string(k), SeriesStyle::points, {1.0}, {1.0}));
    EXPECT_NE(gnuplot_script(f, "svg", "x.svg").find("maxcols 2"), std::string::npos);
    f.series[3].title = "log-normal σ = 0.4, non-adhesive";
    const std::string s = gnuplot_script(f, "svg", "x.svg");
    EXPECT_NE(s.find("maxcols 1"), std::string::npos);
    EXPECT_EQ(s.find("maxcols 2"), std::string::npos);
}
