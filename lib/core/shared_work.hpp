// Work shared by a team of threads whose speeds differ: each owns a contiguous share and helps
// the others once its own is done.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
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
/// chunks it works through from the front; when it is done it takes the other shares' unclaimed
/// chunks from their back. While the speeds stay put, the same last chunks of a slower thread's
/// share go to the same helper pass after pass, so they stay in the helper's cache: the boundary
/// between the threads' work moves to where they finish together, and no data moves after that.
///
/// Each chunk is claimed exactly once per pass (compare-and-swap on an integer word, no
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
            if (o.count > field_mask) throw std::length_error("SharedWork: too many chunks for one thread");
            o.state.store(pack(pass_mask, 0, 0), std::memory_order_relaxed);  // "a pass before the first"
            o.passes = 0;
        }
        threads_ = threads;
    }

    /// One pass, called by every thread `thread` of the planned team inside its parallel region:
    /// work(lo, hi) for its own chunks from the front, then for the others' unclaimed ones from
    /// their back. Passes must be separated by a barrier (the caller's: the outputs of a pass are
    /// read after it anyway).
    template <class Work> void run(int thread, Work&& work) {
        const std::uint64_t pass = owners_[std::size_t(thread)].passes++ & pass_mask;
        for (int k = 0; k < threads_; ++k) {
            Owner& o = owners_[std::size_t((thread + k) % threads_)];
            std::size_t c;
            while (claim(o, pass, k > 0, c)) {
                const Chunk& chunk = chunks_[o.first + c];
                work(chunk.lo, chunk.hi);
            }
        }
    }

private:
    struct Chunk {
        std::size_t lo, hi;
    };
    // An owner's claims: one word of (pass, front, back), its chunks [front, back) unclaimed in
    // that pass. A word from an earlier pass means all of them: every thread has passed the
    // barrier since, so none is still claiming in it. The owner claims in every pass it has
    // chunks, so a pass number cannot come round again (mod 2^20) on a stale word.
    static constexpr int field_bits = 22;
    static constexpr std::uint64_t field_mask = (std::uint64_t{1} << field_bits) - 1;
    static constexpr std::uint64_t pass_mask = (std::uint64_t{1} << (64 - 2 * field_bits)) - 1;
    static std::uint64_t pack(std::uint64_t pass, std::uint64_t front, std::uint64_t back) {
        return pass << (2 * field_bits) | front << field_bits | back;
    }
    struct alignas(64) Owner {  // one cache line each: the owners' words do not share lines
        std::atomic<std::uint64_t> state{0};
        std::size_t first = 0, count = 0;  ///< its chunks: chunks_[first .. first + count)
        std::size_t passes = 0;            ///< passes this thread has started (written by it alone)
    };
    /// Claims owner o's next chunk of this pass, from its front (the owner) or its back (a helper).
    static bool claim(Owner& o, std::uint64_t pass, bool from_back, std::size_t& chunk) {
        std::uint64_t word = o.state.load(std::memory_order_relaxed);
        for (;;) {
            std::uint64_t front = 0, back = o.count;
            if (word >> (2 * field_bits) == pass) {
                front = (word >> field_bits) & field_mask;
                back = word & field_mask;
            }
            if (front >= back) return false;
            const std::uint64_t next = from_back ? pack(pass, front, back - 1) : pack(pass, front + 1, back);
            if (o.state.compare_exchange_weak(word, next, std::memory_order_relaxed)) {
                chunk = std::size_t(from_back ? back - 1 : front);
                return true;
            }
        }
    }
    std::vector<Chunk> chunks_;
    std::unique_ptr<Owner[]> owners_;
    int threads_ = 0;
};

}  // namespace sizetopo
