// SharedWork: every item is done exactly once per pass for any team size while the shares move,
// bounds fall where they were asked to, and a slow thread's share shrinks to its speed.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <vector>

#include "core/shared_work.hpp"

using namespace sizetopo;

TEST(SharedWork, EveryItemOnceAPassForAnyTeam) {
    const std::vector<std::size_t> runs = {0, 37, 1000, 1003};
    constexpr int passes = 30;  // the shares move between passes (the threads' speeds differ)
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

TEST(SharedWork, ASlowThreadsShareShrinksToItsSpeedAndStaysAcrossPlans) {
    // Thread 0 takes 3 µs an item, thread 1 1 µs: the shares must go from 1/2 each to about 1/4
    // and 3/4 (equal times), and a new plan of the same team keeps them.
    if (omp_get_max_threads() < 2) GTEST_SKIP() << "no second thread";
    SharedWork work;
    std::vector<int> by(1600, -1);
    auto busy = [](double microseconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(microseconds);
        while (std::chrono::steady_clock::now() < until) {
        }
    };
    for (int plan = 0; plan < 2; ++plan) {
#pragma omp parallel num_threads(2)
        {
#pragma omp single
            work.plan({0, 1600}, omp_get_num_threads(), 100, 8);
            const int t = omp_get_thread_num();
            for (int pass = 0; pass < 40; ++pass) {
                work.run(t, [&](std::size_t lo, std::size_t hi) {
                    for (std::size_t k = lo; k < hi; ++k) busy(t == 0 ? 3.0 : 1.0), by[k] = t;
                });
#pragma omp barrier
            }
        }
        int first = 0, undone = 0;
        for (const int t : by) first += t == 0, undone += t < 0;
        EXPECT_EQ(undone, 0);
        EXPECT_GT(work.share(0), 0.12) << "plan " << plan;
        EXPECT_LT(work.share(0), 0.38) << "plan " << plan;
        EXPECT_LT(first, 640) << "plan " << plan;  // 400 expected, 800 for an equal split
    }
    // A team of another size starts again from equal shares.
#pragma omp parallel num_threads(1)
    work.plan({0, 1600}, omp_get_num_threads(), 100, 8);
    EXPECT_EQ(work.share(0), 1.0);
}
