// The parallel Monte Carlo driver: cells in fixed blocks, one random stream per block, per-block
// statistics merged in block order, so the result is identical whatever the thread count.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>
#include "model/granocentric.hpp"
#include "model/cell_statistics.hpp"

namespace sizetopo::model {

struct RunSettings {
    std::uint64_t cells = 1000000;
    std::uint64_t seed = 1;
    int threads = 0;                     ///< 0: OpenMP's default (all cores)
    std::uint64_t block_cells = 4096;    ///< cells per random stream; part of the result's identity
    bool keep_cells = false;             ///< also return every cell (memory grows with cells)
    ProfileBinning binning;
    FlaggedPolicy flagged = FlaggedPolicy::exclude_volume;
    /// Called (from one thread at a time) after each block with the cells done so far.
    std::function<void(std::uint64_t)> on_progress;
    /// Polled after each block; returning true stops the run early (result.interrupted).
    std::function<bool()> should_stop;
};

struct RunResult {
    McStatistics stats;
    std::vector<Cell> cells;   ///< in cell order, when keep_cells
    bool interrupted = false;
    double seconds = 0;        ///< wall-clock time of the run
};

/// Draws settings.cells cells. Block b (cells b*block_cells ...) uses Rng(seed, b).
RunResult run_monte_carlo(const Granocentric& model, const RunSettings& settings);

}  // namespace sizetopo::model
