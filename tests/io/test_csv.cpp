// CSV reader/writer: RFC 4180 quoting, metadata lines, precise errors, exact number round trips.
#include <gtest/gtest.h>
#include <cmath>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/provenance.hpp"

using namespace sizetopo;
using namespace sizetopo::io;

namespace {
// Message of the Error thrown by f (fails the test if none is thrown).
template <class F>
std::string error_of(F f, ExitCode expected = ExitCode::bad_data) {
    try { f(); } catch (const Error& e) { EXPECT_EQ(int(e.code()), int(expected)); return e.what(); }
    ADD_FAILURE() << "no error thrown";
    return "";
}
}  // namespace

TEST(Csv, ParsesQuotedFieldsAndMetadata) {
    const auto t = parse_csv("# tool=x\n# a = b=c\nname,value\n\"a,b\",1\n\"he said \"\"hi\"\"\",2.5\n\"multi\nline\",-3\n", "t.csv");
    ASSERT_EQ(t.metadata.size(), 2u);
    EXPECT_EQ(t.meta("tool"), "x");
    EXPECT_EQ(t.meta("a"), "b=c");
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.text(0, "name"), "a,b");
    EXPECT_EQ(t.text(1, "name"), "he said \"hi\"");
    EXPECT_EQ(t.text(2, "name"), "multi\nline");
    EXPECT_EQ(t.numbers("value"), (std::vector<double>{1, 2.5, -3}));
}

TEST(Csv, WriterRoundTripsExactly) {
    CsvWriter w({"x", "label"});
    w.meta("k", "v");
    const std::vector<double> xs{0.1, 1.0 / 3.0, 6.02214076e23, -1e-300, 5e-324};
    for (double x : xs) w.row(std::vector<std::string>{format_double(x), "a,\"b\""});
    const auto t = parse_csv(w.str(), "mem");
    EXPECT_EQ(t.meta("k"), "v");
    const auto back = t.numbers("x");
    for (size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(back[i], xs[i]);
    EXPECT_EQ(t.text(0, "label"), "a,\"b\"");
}

TEST(Csv, NanAndInfinityParse) {
    const auto t = parse_csv("v\nnan\ninf\n-inf\n", "m");
    const auto v = t.numbers("v");
    EXPECT_TRUE(std::isnan(v[0]));
    EXPECT_EQ(v[1], INFINITY);
    EXPECT_EQ(v[2], -INFINITY);
}

TEST(Csv, ErrorsNameFileColumnAndRow) {
    EXPECT_NE(error_of([] { parse_csv("a,b\n1,2\n3\n", "f.csv"); }).find("f.csv: line 3: 1 fields, header has 2 (ragged row)"), std::string::npos);
    EXPECT_NE(error_of([] { parse_csv("a,b\n1,2\n", "f.csv").numbers("c"); }).find("f.csv: missing column 'c'"), std::string::npos);
    EXPECT_NE(error_of([] { parse_csv("a\n1\nx1\n", "f.csv").numbers("a"); }).find("f.csv: line 3, column 'a': 'x1' is not a number"), std::string::npos);
    EXPECT_NE(error_of([] { parse_csv("a\n\"open\n", "f.csv"); }).find("unterminated"), std::string::npos);
    EXPECT_NE(error_of([] { parse_csv("", "f.csv"); }).find("no header"), std::string::npos);
    EXPECT_NE(error_of([] { parse_csv("a,a\n1,2\n", "f.csv"); }).find("appears twice"), std::string::npos);
}

TEST(Csv, ProvenanceSurvivesTheCsvHeader) {
    Provenance p;
    p.param("sigma", 0.4);
    p.input("in.h5", "abc", {ProvenanceRecord{{{"tool", "deposit"}, {"param.seed", "3"}}}});
    CsvWriter w({"a"});
    w.meta(p.csv_metadata());
    w.row(std::vector<double>{1});
    const auto t = parse_csv(w.str(), "m");
    const auto chain = read_provenance(t);
    ASSERT_EQ(chain.size(), 2u);
    EXPECT_EQ(chain[0].get("tool"), "deposit");
    EXPECT_EQ(chain[0].get("param.seed"), "3");
    EXPECT_EQ(chain[1].get("param.sigma"), "0.4");
    EXPECT_EQ(chain[1].get("input.0.sha256"), "abc");
}
