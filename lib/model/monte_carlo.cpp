// The parallel Monte Carlo driver (OpenMP, ordered merge of per-block statistics).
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

#pragma omp parallel num_threads(threads)
    {
        CellScratch scratch;
        McStatistics block_stats(s.binning, s.flagged);
        std::vector<Cell> block_cells;
        // ordered: each block's statistics join the total in block order (deterministic sums).
#pragma omp for ordered schedule(dynamic, 1)
        for (std::uint64_t b = 0; b < n_blocks; ++b) {
            block_stats.clear();
            block_cells.clear();
            if (!stop.load(std::memory_order_relaxed)) {
                const std::uint64_t first = b * s.block_cells;
                const std::uint64_t count = std::min(s.block_cells, s.cells - first);
                CellStream stream(model.params().sizes, s.seed, b);
                for (std::uint64_t i = 0; i < count; ++i) {
                    const Cell c = model.cell(stream, scratch);
                    block_stats.add(c);
                    if (s.keep_cells) block_cells.push_back(c);
                }
            }
#pragma omp ordered
            {
                if (!stop.load(std::memory_order_relaxed)) {
                    result.stats.merge(block_stats);
                    result.cells.insert(result.cells.end(), block_cells.begin(), block_cells.end());
                    if (s.on_progress) s.on_progress(result.stats.cells);
                    if (s.should_stop && s.should_stop()) stop = true;
                }
            }
        }
    }
    result.interrupted = stop.load();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace sizetopo::model
