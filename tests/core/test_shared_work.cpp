// SharedWork: every item is done exactly once per pass for any team size, chunk boundaries fall
// where they were asked to, and a slow thread's share is taken over by the others.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/shared_work.hpp"

using namespace sizetopo;

TEST(SharedWork, EveryItemOnceAPassForAnyTeam) {
    const std::vector<std::size_t> runs = {0, 37, 1000, 1003};
    constexpr int passes = 6;
    for (int team : {1, 2, 3, 4}) {
        std::vector<std::atomic<int>> done(runs.back());
        std::atomic<int> misaligned{0};
        SharedWork work;
#pragma omp parallel num_threads(team)
        {
#pragma omp single
            work.plan(runs, omp_get_num_threads(), 64, 8);
            for (int pass = 0; pass < passes; ++pass) {
                work.run(omp_get_thread_num(), [&](std::size_t lo, std::size_t hi) {
                    for (std::size_t k = lo; k < hi; ++k) done[k].fetch_add(1);
                    // A chunk lies within one run and starts on a multiple of 8 or at a run's start.
                    bool in_run = false, aligned = lo % 8 == 0;
                    for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
                        in_run = in_run || (runs[r] <= lo && hi <= runs[r + 1] && lo < hi);
                        aligned = aligned || lo == runs[r];
                    }
                    if (!in_run || !aligned) misaligned.fetch_add(1);
                });
#pragma omp barrier
            }
        }
        int wrong = 0;
        for (auto& d : done) wrong += d.load() != passes;
        EXPECT_EQ(wrong, 0) << "team of " << team;
        EXPECT_EQ(misaligned.load(), 0) << "team of " << team;
    }
}

TEST(SharedWork, ASlowThreadsShareIsTakenOver) {
    // Thread 0 takes 5 ms a chunk, thread 1 no time: thread 1 must do most of thread 0's share
    // (items below 800), which an equal static split would leave to thread 0 alone.
    SharedWork work;
    std::vector<int> by(1600, -1);
#pragma omp parallel num_threads(2)
    {
#pragma omp single
        work.plan({0, 1600}, omp_get_num_threads(), 100, 1);
        const int t = omp_get_thread_num();
        work.run(t, [&](std::size_t lo, std::size_t hi) {
            if (t == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            for (std::size_t k = lo; k < hi; ++k) by[k] = t;
        });
    }
    if (omp_get_max_threads() < 2) GTEST_SKIP() << "no second thread";
    int taken = 0, undone = 0;
    for (std::size_t k = 0; k < by.size(); ++k) {
        undone += by[k] < 0;
        taken += k < 800 && by[k] == 1;
    }
    EXPECT_EQ(undone, 0);
    EXPECT_GE(taken, 400);  // of thread 0's 8 chunks, thread 1 takes all but the one or two thread 0 is on
}
