// Work shared by a team of threads whose speeds differ: each owns a contiguous share and helps
// the others once its own is done.
#pragma once
#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

namespace sizetopo {

/// Items shared by a team of OpenMP threads, pass after pass (one pass per time step).
///
/// Why: on a shared 2-core VM one core runs for seconds at 0.7 of the other's speed (measured on
/// deposit's step: one thread took 1.5× the other's time for the same contacts, and the faster
/// one spent 43 % of its samples waiting at the barrier). An equal static split waits for the
/// slower core; dealing small chunks in turn loses each thread's cache (it halved deposit's
/// two-thread speed). Here each thread owns one contiguous share, the same every pass, split into
/// chunks it works through in order; when it is done it takes the next unclaimed chunks of the
/// other shares. A thread therefore keeps its share in its own cache, and only the tail of a slow
/// thread's share moves.
///
/// Each chunk is claimed exactly once per pass (compare-and-swap on an integer counter, no
/// floating-point atomics), so when every item writes only its own outputs the results do not
/// depend on which thread did what, nor on the thread count.
class SharedWork {
public:
    /// Plans the items [runs[r], runs[r+1]) of each run r for a team of `threads`: each thread
    /// owns an equal contiguous part of every run, in chunks of about `chunk` items whose
    /// boundaries fall on multiples of `align` (e.g. a cache line of outputs: no two threads
    /// write one line). Call it from one thread, then a barrier, before the first pass.
    void plan(const std::vector<std::size_t>& runs, int threads, std::size_t chunk, std::size_t align) {
        chunks_.clear();
        owners_ = std::make_unique<Owner[]>(std::size_t(threads));
        const auto cut = [align](std::size_t begin, std::size_t end, std::size_t k, std::size_t parts) {
            if (k == 0) return begin;
            if (k >= parts) return end;
            const std::size_t at = (begin + (end - begin) * k / parts) / align * align;
            return at < begin ? begin : at > end ? end : at;
        };
        for (int t = 0; t < threads; ++t) {
            Owner& o = owners_[std::size_t(t)];
            o.first = chunks_.size();
            for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
                const std::size_t lo = cut(runs[r], runs[r + 1], std::size_t(t), std::size_t(threads)),
                                  hi = cut(runs[r], runs[r + 1], std::size_t(t) + 1, std::size_t(threads));
                const std::size_t pieces = (hi - lo + chunk - 1) / chunk;
                for (std::size_t k = 0; k < pieces; ++k)
                    chunks_.push_back({cut(lo, hi, k, pieces), cut(lo, hi, k + 1, pieces)});
            }
            o.count = chunks_.size() - o.first;
            o.claimed.store(0, std::memory_order_relaxed);
            o.passes = 0;
        }
        threads_ = threads;
    }

    /// One pass, called by every thread `thread` of the planned team inside its parallel region:
    /// work(lo, hi) for its own chunks in order, then for the others' unclaimed ones. Passes must
    /// be separated by a barrier (the caller's: the outputs of a pass are read after it anyway).
    template <class Work> void run(int thread, Work&& work) {
        const std::size_t pass = owners_[std::size_t(thread)].passes++;
        for (int k = 0; k < threads_; ++k) {
            Owner& o = owners_[std::size_t((thread + k) % threads_)];
            // The counter only grows: pass p's chunks of this owner are numbers p·count .. (p+1)·count − 1.
            const std::size_t base = pass * o.count, limit = base + o.count;
            std::size_t c = o.claimed.load(std::memory_order_relaxed);
            while (c < limit) {
                if (!o.claimed.compare_exchange_weak(c, c + 1, std::memory_order_relaxed)) continue;
                const Chunk& chunk = chunks_[o.first + (c - base)];
                work(chunk.lo, chunk.hi);
                c = o.claimed.load(std::memory_order_relaxed);
            }
        }
    }

private:
    struct Chunk {
        std::size_t lo, hi;
    };
    struct alignas(64) Owner {  // one cache line each: the owners' counters do not share lines
        std::atomic<std::size_t> claimed{0};
        std::size_t first = 0, count = 0;  ///< its chunks: chunks_[first .. first + count)
        std::size_t passes = 0;            ///< passes this thread has started (written by it alone)
    };
    std::vector<Chunk> chunks_;
    std::unique_ptr<Owner[]> owners_;
    int threads_ = 0;
};

}  // namespace sizetopo
