// Benchmark of tessellate's navigation map (issue 6): seconds for 5000 spheres with Gaussian radii
// (sigma = 0.4) on 1 and 2 threads, peak memory, and 20 000 / 100 000 spheres for linearity.
// Packings: seeded random sequential addition (tests/support/random_packing.hpp), periodic in x and y,
// clipped at the box top, since no `deposit` packing is needed to time the tessellation.
// `make bench-tess` runs it; SIZES=5000,20000 overrides the sizes.
#include <sys/resource.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>
#include "../tests/support/random_packing.hpp"
#include "tess/tessellation.hpp"

using namespace sizetopo;
using namespace sizetopo::tess;

namespace {

double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

std::vector<std::size_t> sizes() {
    std::vector<std::size_t> out;
    const char* env = std::getenv("SIZES");
    std::string text = env ? env : "5000,20000,100000";
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t comma = text.find(',', pos);
        out.push_back(std::strtoull(text.substr(pos, comma - pos).c_str(), nullptr, 10));
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return out;
}

}  // namespace

int main() {
    std::printf("tessellate benchmark: navigation map, Gaussian radii sigma = 0.4 (truncated to [0.1, 1.9] r0), "
                "RSA packing phi = 0.35, periodic x,y, clipped at the top; targets for 5000: <= 1.5 s on 1 thread, "
                "<= 1 s on 2, < 50 MB\n");
    for (std::size_t n : sizes()) {
        RsaSpec spec;
        spec.count = n;
        spec.relative_sd = 0.4;
        spec.volume_fraction = 0.35;
        spec.seed = 2026;
        const Input in = random_sequential_packing(spec);
        const double rss_before = peak_rss_mb();
        for (int threads : {1, 2}) {
            if (n > 20000 && threads == 1) continue;  // keep `make bench` short; linearity shows on 2 threads
            Options opt;
            opt.top_clip = in.box.z();
            opt.threads = threads;
            const auto t0 = std::chrono::steady_clock::now();
            const std::clock_t c0 = std::clock();
            const Result r = tessellate(in, opt);
            const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            double faces = static_cast<double>(r.neighbours.size()) / static_cast<double>(r.size());
            std::printf("  N = %6zu, %d thread%s: %.3f s wall, %.3f s CPU, %.2f us/cell wall, %.2f faces/cell, peak RSS %.1f MB (%.1f MB before)\n",
                        in.positions.size(), threads, threads > 1 ? "s" : " ", wall, cpu, 1e6 * wall / static_cast<double>(r.size()),
                        faces, peak_rss_mb(), rss_before);
            std::fflush(stdout);
        }
    }
    return 0;
}
