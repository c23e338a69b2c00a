// Benchmark of granocentric-mc's Monte Carlo: cells per second for 1e7 cells of the ad12 preset
// at lognormal sigma = 0.4, on 1 thread and on all threads, against the 2e5 cells/s per core of
// a vectorised NumPy implementation (issue 3). `make bench` runs it; CELLS=N overrides 1e7.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <omp.h>
#include "core/simd.hpp"
#include "model/monte_carlo.hpp"
#include "model/presets.hpp"

using namespace sizetopo;
using namespace sizetopo::model;

int main() {
    ModelParams p;
    apply_preset("ad12", p);
    p.sizes.kind = SizeKind::lognormal;
    p.sizes.sigma = 0.4;
    const Granocentric model(p);
    RunSettings s;
    s.cells = std::getenv("CELLS") ? std::strtoull(std::getenv("CELLS"), nullptr, 10) : 10000000ull;
    s.seed = 1;
    s.binning = default_binning(p.sizes);
    constexpr double numpy_per_core = 2e5;
    const int all = omp_get_num_procs();
    std::printf("granocentric-mc benchmark: %llu cells, preset ad12, lognormal sigma=0.4, %d cores, SIMD kernels: %s\n",
                (unsigned long long)s.cells, all, simd::name(simd::level()));
    double phi_one = 0;
    for (int threads : {1, all}) {
        s.threads = threads;
        const std::clock_t cpu0 = std::clock();
        const RunResult r = run_monte_carlo(model, s);
        const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
        const double rate = double(r.stats.cells) / r.seconds;
        std::printf("  %d thread%s: %.3g cells/s wall (%.2f s), %.3g cells/s per CPU-second; %.1fx NumPy's 2e5 cells/s per core "
                    "(%.1fx per core used); <phi_local> %.6f\n",
                    threads, threads > 1 ? "s" : " ", rate, r.seconds, double(r.stats.cells) / cpu, rate / numpy_per_core,
                    rate / numpy_per_core / threads, r.stats.phi.mean());
        if (threads == 1) phi_one = r.stats.phi.mean();
        else if (r.stats.phi.mean() != phi_one) { std::printf("  ERROR: result depends on the thread count\n"); return 1; }
        if (all == 1) break;
    }
    std::printf("  target: >= 3e6 cells/s on one core (15x NumPy)\n");
    return 0;
}
