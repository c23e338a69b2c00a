// Work shared by a team of threads whose speeds differ: each works through one contiguous share
// of the items, and the shares follow the threads' measured speeds from pass to pass.
#pragma once
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace sizetopo {

/// Items shared by a team of OpenMP threads, pass after pass (one pass per time step).
///
/// Why: on a shared 2-core VM one core runs for seconds at 0.7 of the other's speed (measured on
/// deposit's step: one thread took 1.5× the other's time for the same contacts), so an equal
/// static split waits for the slower core. Handing chunks to whichever thread is free moves the
/// chunks' data between the cores instead, and that costs more than it saves: a cache line
/// travels from one core to the other in ~250 ns here (measured, a ping-pong of one line), and
/// taking over one chunk of 512 contacts moves ~2200 (33 arrays of doubles the kernel reads or
/// writes, 64 lines each, and the two index arrays), while a step of a 1000-sphere fill
/// takes ~30 µs a thread (with such hand-overs two threads were no faster than one there).
/// So each thread owns one contiguous share of every run, the same from pass to pass but for the
/// items its bounds move over: after each pass every thread measures its speed (items per
/// second), and the next pass's shares move a tenth of the way towards the shares that would
/// have ended that pass together. A slow core's share shrinks within tens of passes and then
/// stays put; a hiccup of one pass moves the bounds by a tenth of it.
///
/// Which thread does an item never changes a result as long as every item writes only its own
/// outputs; every thread computes the same bounds from the same measurements.
class SharedWork {
public:
    /// Plans the items [runs[r], runs[r+1]) of each run r for a team of `threads`: thread t owns
    /// the same fraction of every run, done in chunks of `chunk` items (rounded to a multiple of
    /// `align`; those at a share's ends shorter). All bounds fall on multiples of `align` (e.g. a
    /// cache line of outputs: no two threads write one line). The shares learnt in earlier passes
    /// are kept while the team's size stays the same. Call it from one thread, then a barrier,
    /// before the first pass.
    void plan(const std::vector<std::size_t>& runs, int threads, std::size_t chunk, std::size_t align) {
        runs_ = runs;
        align_ = std::max<std::size_t>(align, 1);
        chunk_ = std::max(align_, chunk / align_ * align_);
        std::vector<double> share = own_.empty() ? std::vector<double>{} : own_[0].share;
        if (int(share.size()) != threads) share.assign(std::size_t(threads), 1.0 / threads);
        own_.assign(std::size_t(threads), Own{});
        for (auto& o : own_) o.share = share;
        for (auto& m : speed_) m.assign(std::size_t(threads), Speed{});
    }

    /// One pass, called by every thread `thread` of the planned team inside its parallel region:
    /// work(lo, hi) over its own share, chunk by chunk. Passes must be separated by a barrier (the
    /// caller's: the outputs of a pass are read after it anyway).
    template <class Work> void run(int thread, Work&& work) {
        Own& me = own_[std::size_t(thread)];
        const std::size_t pass = me.passes++;
        // The last pass's speeds (slot (pass − 1) mod 2) are all written: a barrier lay between.
        // This pass writes the other slot, which nobody reads until after the next barrier.
        if (pass > 0) follow(me.share, speed_[(pass - 1) % 2]);
        double before = 0.0;
        for (int t = 0; t < thread; ++t) before += me.share[std::size_t(t)];
        const double after = before + me.share[std::size_t(thread)];
        const bool last = thread + 1 == int(me.share.size());
        const auto start = std::chrono::steady_clock::now();
        std::size_t items = 0;
        for (std::size_t r = 0; r + 1 < runs_.size(); ++r) {
            const std::size_t lo = thread == 0 ? runs_[r] : cut(r, before), hi = last ? runs_[r + 1] : cut(r, after);
            for (std::size_t a = lo; a < hi;) {
                const std::size_t b = std::min(hi, (a + chunk_) / align_ * align_);  // > a: chunk_ ≥ align_
                work(a, b);
                a = b;
            }
            items += hi > lo ? hi - lo : 0;
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        speed_[pass % 2][std::size_t(thread)].items_per_second = items > 0 && seconds > 0 ? items / seconds : 0.0;
    }

    /// Thread t's current fraction of every run (for reports and tests).
    double share(int thread) const { return own_.empty() ? 0.0 : own_[0].share[std::size_t(thread)]; }

private:
    struct alignas(64) Own {        // written by its thread alone, one cache line each
        std::vector<double> share;  ///< every thread's fraction, this thread's copy
        std::size_t passes = 0;
    };
    struct alignas(64) Speed {
        double items_per_second = 0;  ///< 0: no measurement
    };

    /// The bound between two threads' items in run r at fraction f of it, on a multiple of
    /// align_ (monotone in f, so the shares tile the run).
    std::size_t cut(std::size_t r, double f) const {
        const std::size_t begin = runs_[r], end = runs_[r + 1];
        const std::size_t at = std::size_t(double(begin) + double(end - begin) * f) / align_ * align_;
        return std::clamp(at, begin, end);
    }
    /// Moves the shares a tenth of the way towards those proportional to the measured speeds;
    /// a pass in which some thread measured nothing (no items) leaves them as they are. No share
    /// falls below a tenth of an equal one, so every thread keeps measuring.
    static void follow(std::vector<double>& share, const std::vector<Speed>& speed) {
        double total = 0.0;
        for (const auto& s : speed) {
            if (!(s.items_per_second > 0.0)) return;
            total += s.items_per_second;
        }
        const double floor = 0.1 / double(share.size());
        double sum = 0.0;
        for (std::size_t t = 0; t < share.size(); ++t) {
            share[t] = std::max(floor, share[t] + 0.1 * (speed[t].items_per_second / total - share[t]));
            sum += share[t];
        }
        for (auto& s : share) s /= sum;
    }

    std::vector<std::size_t> runs_;
    std::size_t chunk_ = 1, align_ = 1;
    std::vector<Own> own_;
    std::vector<Speed> speed_[2];  ///< by pass parity, per thread
};

}  // namespace sizetopo
