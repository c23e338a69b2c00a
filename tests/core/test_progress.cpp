// Progress reporter: log lines carry label, counts and rate; none mode prints nothing.
#include <gtest/gtest.h>
#include "core/error.hpp"
#include "core/progress.hpp"

using namespace sizetopo;

TEST(Progress, LogModePrintsLabelPercentAndDetail) {
    testing::internal::CaptureStderr();
    {
        Progress p("deposit", 200, ProgressMode::log, 0.0);
        p.update(50, "KE=1e-9");
        p.finish("ok");
    }
    const std::string out = testing::internal::GetCapturedStderr();
    EXPECT_NE(out.find("deposit: 50/200 (25.0%)"), std::string::npos) << out;
    EXPECT_NE(out.find("KE=1e-9"), std::string::npos);
    EXPECT_NE(out.find("deposit: done in"), std::string::npos);
}

TEST(Progress, LogModeIsRateLimited) {
    testing::internal::CaptureStderr();
    {
        Progress p("x", 10, ProgressMode::log, 3600.0);
        for (int i = 0; i < 10; ++i) p.update(i);
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, NoneModeIsSilent) {
    testing::internal::CaptureStderr();
    {
        Progress p("x", 10, ProgressMode::none, 0.0);
        p.update(5, "detail");
        p.finish();
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, ModesParse) {
    EXPECT_EQ(parse_progress_mode("bar"), ProgressMode::bar);
    EXPECT_EQ(parse_progress_mode("none"), ProgressMode::none);
    EXPECT_THROW(parse_progress_mode("fancy"), Error);
}
