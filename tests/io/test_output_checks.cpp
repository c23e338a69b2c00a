// io::check_outputs, the one "at most one output on stdout, and each writable" check of the tools.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/output_file.hpp"

using namespace sizetopo;

TEST(CheckOutputs, OneStdoutAtMostAndWritable) {
    EXPECT_NO_THROW(io::check_outputs({{"-o", "-"}, {"--profiles", ""}, {"--summary", "/tmp/x.csv"}}));
    try {
        io::check_outputs({{"-o", "-"}, {"--profiles", "-"}, {"--summary", ""}});
        ADD_FAILURE() << "two outputs on stdout accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::usage);
        EXPECT_EQ(std::string(e.what()), "only one of -o, --profiles, and --summary can be - (stdout)");
    }
    try {
        io::check_outputs({{"-o", "out.h5"}, {"--laws", "/nonexistent/dir/laws.csv"}});
        ADD_FAILURE() << "unwritable output accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::io);
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/laws.csv"), std::string::npos) << e.what();
    }
}
