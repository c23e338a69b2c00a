// Shared helpers of the lib/model tests: a Monte Carlo run, the plain reference loop's statistics
// for the same parameters, and the distance of two means in standard errors.
#pragma once
#include <cmath>
#include <cstdint>
#include "model/monte_carlo.hpp"

namespace sizetopo::model::testing {

inline RunResult run(const ModelParams& p, std::uint64_t cells, std::uint64_t seed, int threads = 1, bool keep = false) {
    Granocentric model(p);
    RunSettings s;
    s.cells = cells; s.seed = seed; s.threads = threads; s.keep_cells = keep;
    s.binning = default_binning(p.sizes);
    return run_monte_carlo(model, s);
}

/// `cells` cells of reference_cell() (lib/core's samplers, the paper's step order) from stream `seed`.
inline McStatistics reference_statistics(const ModelParams& p, std::uint64_t cells, std::uint64_t seed) {
    const Granocentric model(p);
    Rng rng(seed, 0);
    SizeSampler size(p.sizes);
    McStatistics ref(default_binning(p.sizes), FlaggedPolicy::exclude_volume);
    for (std::uint64_t i = 0; i < cells; ++i) ref.add(reference_cell(p, model.gap_law(), rng, size));
    return ref;
}

/// |a - b| in units of their combined standard error (0 for two equal constants).
inline double z_score(const Moments& a, const Moments& b) {
    const double d = std::fabs(a.mean() - b.mean()), se = std::hypot(a.sem(), b.sem());
    return d == 0 ? 0.0 : d / se;
}

}  // namespace sizetopo::model::testing
