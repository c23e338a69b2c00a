// The parallel Monte Carlo driver (OpenMP rounds of blocks, slots merged in block order).
#include "model/monte_carlo.hpp"
#include <atomic>
#include <chrono>
#include <omp.h>
#include "core/error.hpp"

namespace sizetopo::model {

RunResult run_monte_carlo(const Granocentric& model, const RunSettings& s) {
    if (s.block_cells == 0) usage_error("block size must be >= 1");
    s.binning.validate();
    const auto start = std::chrono::steady_clock::now();
    RunResult result{McStatistics(s.binning, s.flagged), {}, false, 0.0};
    if (s.keep_cells) result.cells.reserve(s.cells);
    const std::uint64_t n_blocks = (s.cells + s.block_cells - 1) / s.block_cells;
    const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
    std::atomic<bool> stop{false};

    // Rounds of `round` blocks: the blocks of a round run in parallel (dynamic schedule), each
    // into its own slot; then one thread merges the slots in block order. Memory is `round`
    // slots whatever the number of cells, and no thread waits for another within a round
    // (32 blocks per thread: the wait at the end of a round, about one block, stays ~3%).
    const std::uint64_t round = std::uint64_t(threads) * 32;
    std::vector<McStatistics> slot_stats(round, McStatistics(s.binning, s.flagged));
    std::vector<std::vector<Cell>> slot_cells(s.keep_cells ? round : 0);
#pragma omp parallel num_threads(threads)
    {
        CellScratch scratch;
        constexpr std::size_t batch = 256;  // cells drawn per call of the fast path
        Cell cells[batch];
        for (std::uint64_t base = 0; base < n_blocks; base += round) {
            const std::uint64_t in_round = std::min(round, n_blocks - base);
#pragma omp for schedule(dynamic, 1)
            for (std::uint64_t k = 0; k < in_round; ++k) {
                const std::uint64_t b = base + k;
                McStatistics& stats = slot_stats[k];
                stats.clear();
                const std::uint64_t first = b * s.block_cells;
                const std::uint64_t count = std::min(s.block_cells, s.cells - first);
                CellStream stream(model.neighbour_sizes(), s.seed, b, model.centre_sizes());
                if (s.keep_cells) slot_cells[k].clear();
                for (std::uint64_t i = 0; i < count; i += batch) {
                    const std::size_t n = std::size_t(std::min<std::uint64_t>(batch, count - i));
                    model.cells(stream, scratch, cells, n);
                    stats.add(cells, n);
                    if (s.keep_cells) slot_cells[k].insert(slot_cells[k].end(), cells, cells + n);
                }
            }  // implicit barrier: the round is complete
#pragma omp single
            {
                for (std::uint64_t k = 0; k < in_round; ++k) {
                    result.stats.merge(slot_stats[k]);
                    if (s.keep_cells) result.cells.insert(result.cells.end(), slot_cells[k].begin(), slot_cells[k].end());
                }
                if (s.on_progress) s.on_progress(result.stats.cells);
                if (s.should_stop && s.should_stop()) stop = true;
            }  // implicit barrier: every thread sees `stop`
            if (stop.load()) break;
        }
    }
    result.interrupted = stop.load();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace sizetopo::model
