// Issue 20, item 1: in cooperative mode a second signal (timeout, Make and Ctrl-C signal the
// process and then its group) must not end the process while it writes its checkpoint; a third
// ends it at once, after removing the temporaries, and says what was kept.
#include <gtest/gtest.h>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <unistd.h>
#include "core/signals.hpp"

using namespace sizetopo;

TEST(SignalsDeathTest, ASecondSignalIsOnlyAcknowledged) {
    EXPECT_EXIT(
        {
            signals::install();
            signals::set_cooperative(true);
            std::raise(SIGINT);
            std::raise(SIGTERM);
            // Still running: the checkpoint would be written here.
            std::fprintf(stderr, "alive, interrupted=%d\n", int(signals::interrupted()));
            std::exit(7);
        },
        ::testing::ExitedWithCode(7), "second signal: still stopping cleanly(.|\n)*alive, interrupted=1");
}

TEST(SignalsDeathTest, AThirdSignalExitsAtOnceSayingWhatWasKept) {
    const std::string tmp = ::testing::TempDir() + "signals_test.tmp." + std::to_string(::getpid());
    EXPECT_EXIT(
        {
            signals::install();
            signals::set_cooperative(true);
            std::ofstream(tmp) << "partial";
            signals::register_temporary(tmp);
            signals::set_exit_note("test: kept: the checkpoint c.h5 of step 10");
            for (int k = 0; k < 3; ++k) std::raise(SIGINT);
            std::exit(0);  // not reached
        },
        ::testing::ExitedWithCode(5), "kept: the checkpoint c.h5 of step 10");
    EXPECT_NE(::access(tmp.c_str(), F_OK), 0) << "the temporary was not removed";
}

TEST(SignalsDeathTest, OutsideCooperativeModeTheFirstSignalExits) {
    EXPECT_EXIT(
        {
            signals::install();
            std::raise(SIGINT);
            std::exit(0);
        },
        ::testing::ExitedWithCode(5), "");
}
