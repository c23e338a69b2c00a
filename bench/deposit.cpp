// Benchmark of deposit's DEM loop against LAMMPS on the same state: particle-steps/s on 1 and 2
// threads/ranks for a lattice of touching adhesive spheres, the ratio, scaling from N = 1000 to
// 50 000, and peak memory. LAMMPS is skipped with a message when `lmp` is missing.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
#include <map>
#include <vector>
#include <string>

#include "core/simd.hpp"
#include "dem/jkr.hpp"
#include "dem/units.hpp"
#include "deposit/system.hpp"

using namespace sizetopo;

namespace {
constexpr double r_si = 10e-6, dt_si = 1e-8, skin_over_r = 0.3;  // issue 5's benchmark state

/// Simple-cubic lattice of nx × nx × nz spheres of radius r_si at the zero-force overlap δ0 (so
/// every sphere has 6 JKR contacts at rest; 4 at the open faces), periodic in x and y.
struct Lattice {
    int nx, nz;
    double spacing;  ///< scaled
    dem::ScaledUnits units;
    dem::Material material;
};

Lattice lattice(int n_target) {
    Lattice l;
    l.units = dem::ScaledUnits::for_particles(r_si, dem::Material{});
    l.material = l.units.scale(dem::Material{});
    const dem::ContactModel model(dem::ContactOptions{}, l.material);
    const double m = dem::sphere_mass(1.0, l.material.density);
    const auto pc = model.pair(1.0, m, 1.0, m);
    l.spacing = 2.0 - dem::jkr::overlap_ratio_zero_force * pc.critical_overlap;
    l.nx = 10;
    while (l.nx * l.nx * (l.nx / 2) < n_target && l.nx < 60) l.nx += 2;
    l.nz = std::max(1, n_target / (l.nx * l.nx));
    return l;
}

deposit::System make_system(const Lattice& l, const dem::ContactModel& model) {
    const double box = l.nx * l.spacing;
    deposit::System s(model, deposit::PeriodicBox{box, box}, dt_si / l.units.time(), Vec3::Zero(), skin_over_r, false);
    for (int k = 0; k < l.nz; ++k)
        for (int j = 0; j < l.nx; ++j)
            for (int i = 0; i < l.nx; ++i)
                s.add_particle(Vec3((i + 0.5) * l.spacing, (j + 0.5) * l.spacing, 1.0 + k * l.spacing), Vec3::Zero(),
                               Vec3::Zero(), 1.0);
    s.start();
    return s;
}

// The reported repetitions (not the runs that size the iteration counts), from the reporter below.
std::map<std::pair<int, int>, std::vector<double>> ours;  // (N, threads) → particle-steps/s of each repetition

/// The console's report, and each reported repetition's particle-steps/s kept for the summary.
class Collector : public benchmark::ConsoleReporter {
public:
    Collector() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
            const auto rate = r.counters.find("particle_steps_per_s");
            if (rate == r.counters.end()) continue;
            const std::string& args = r.run_name.args;  // "N/threads"
            ours[{int(r.counters.at("N").value), std::atoi(args.c_str() + args.find('/') + 1)}].push_back(rate->second.value);
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

/// Median of a few noisy figures (the machine is shared: quote medians, not means).
double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}
std::string figures(const std::vector<double>& v) {
    std::string s;
    char buf[32];
    for (double x : v) {
        std::snprintf(buf, sizeof buf, "%s%.3g", s.empty() ? "" : " ", x);
        s += buf;
    }
    return s;
}

/// The lattice's system after 20 warm-up steps (contacts formed, list built).
deposit::System warmed_up(const Lattice& l, const dem::ContactModel& model) {
    auto s = make_system(l, model);
    for (int k = 0; k < 20; ++k) s.step();
    return s;
}

void BM_DepositSteps(benchmark::State& state) {
    const int n_target = int(state.range(0)), threads = int(state.range(1));
    omp_set_num_threads(threads);
    const Lattice l = lattice(n_target);
    const dem::ContactModel model(dem::ContactOptions{}, l.material);
    auto s = warmed_up(l, model);
    std::int64_t particle_steps = 0;
    for (auto _ : state) {
        s.steps(50);
        particle_steps += 50 * std::int64_t(s.particles().size());
    }
    state.counters["particle_steps_per_s"] = benchmark::Counter(double(particle_steps), benchmark::Counter::kIsRate);
    state.counters["N"] = double(s.particles().size());
    state.counters["contacts"] = double(s.pair_contacts());
}
BENCHMARK(BM_DepositSteps)->Args({5000, 1})->Args({5000, 2})->Args({1000, 1})->Args({1000, 2})->Args({20000, 1})->Args({50000, 1})->Args({50000, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

/// Our particle-steps/s on the lattice over about `seconds` of 50-step calls, after the warm-up.
double our_rate(const Lattice& l, int threads, double seconds) {
    omp_set_num_threads(threads);
    const dem::ContactModel model(dem::ContactOptions{}, l.material);
    auto s = warmed_up(l, model);
    std::int64_t particle_steps = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    while (elapsed < seconds) {
        s.steps(50);
        particle_steps += 50 * std::int64_t(s.particles().size());
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return double(particle_steps) / elapsed;
}

/// Writes the lattice as a LAMMPS data file (atom_style sphere, SI) and returns N.
int write_lammps_data(const Lattice& l, const std::string& path) {
    const double L = l.units.length, box = l.nx * l.spacing * L;
    std::ofstream f(path);
    const int n = l.nx * l.nx * l.nz;
    f << "sizetopo bench-deposit lattice\n\n" << n << " atoms\n1 atom types\n\n";
    f.precision(17);
    f << "0 " << box << " xlo xhi\n0 " << box << " ylo yhi\n0 " << (2.0 + l.nz * l.spacing) * L << " zlo zhi\n\nAtoms # sphere\n\n";
    int id = 1;
    for (int k = 0; k < l.nz; ++k)
        for (int j = 0; j < l.nx; ++j)
            for (int i = 0; i < l.nx; ++i)
                f << id++ << " 1 " << 2 * r_si << " 2500 " << (i + 0.5) * l.spacing * L << " " << (j + 0.5) * l.spacing * L
                  << " " << (1.0 + k * l.spacing) * L << "\n";
    return n;
}

/// Runs lmp on `ranks` MPI ranks and returns particle-steps/s from its "Loop time" line (0 on failure).
double run_lammps(const std::string& input, const std::string& data, int n, int ranks, int steps) {
    const std::string log = data + ".log" + std::to_string(ranks);
    const std::string cmd = (ranks > 1 ? "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " : std::string()) +
                            "lmp -nocite -screen none -log " + log + " -in " + input + " -var data " + data +
                            " -var dt " + std::to_string(dt_si) + " -var skin " + std::to_string(skin_over_r * r_si) +
                            " -var steps " + std::to_string(steps) + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return 0;
    std::ifstream f(log);
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("Loop time of ", 0) == 0) {
            const double seconds = std::atof(line.c_str() + 13);
            return seconds > 0 ? double(n) * steps / seconds : 0;
        }
    return 0;
}
std::string lammps_input = "bench/lammps/deposit_lattice.in", lammps_data;
bool have_lmp = false;

/// The side by side: `pairs` times, for 1 and 2 cores, our run and LAMMPS's back to back (about
/// 1.5 s each), so that the two runs of a pair see the same state of this noisy VM, whose
/// throughput drifts by ±20 % over seconds and minutes; the ratio of each pair, and the median
/// of those ratios.
void side_by_side(const Lattice& l, int pairs) {
    const int n = l.nx * l.nx * l.nz;
    std::printf("side by side, N = %d touching JKR spheres, dt = %g s, skin = %g r; %d pairs, each our run then "
                "LAMMPS's (1000 steps, its loop time):\n", n, dt_si, skin_over_r, pairs);
    std::map<int, std::vector<double>> mine, theirs, ratios;
    for (int p = 0; p < pairs; ++p)
        for (int cores : {1, 2}) {
            const double rate = our_rate(l, cores, 1.5);
            mine[cores].push_back(rate);
            if (!have_lmp) continue;
            const double lmp = run_lammps(lammps_input, lammps_data, n, cores, 1000);
            if (lmp <= 0) continue;
            theirs[cores].push_back(lmp);
            ratios[cores].push_back(rate / lmp);
        }
    for (int cores : {1, 2}) {
        if (!have_lmp)
            std::printf("  %d core(s): sizetopo %.3g [%s] particle-steps/s; LAMMPS skipped (lmp not found)\n", cores,
                        median(mine[cores]), figures(mine[cores]).c_str());
        else if (theirs[cores].empty())
            std::printf("  %d core(s): sizetopo %.3g particle-steps/s; LAMMPS failed (see %s)\n", cores,
                        median(mine[cores]), lammps_input.c_str());
        else
            std::printf("  %d core(s): sizetopo %.3g [%s], LAMMPS %.3g [%s] particle-steps/s; ratio per pair [%s], "
                        "median %.2f\n", cores, median(mine[cores]), figures(mine[cores]).c_str(), median(theirs[cores]),
                        figures(theirs[cores]).c_str(), figures(ratios[cores]).c_str(), median(ratios[cores]));
    }
}
}  // namespace

int main(int argc, char** argv) {
    int rate_only = 0;  // --lammps-rate-only=N: LAMMPS's rate on the N-sphere lattice, 1 and 2 ranks, and exit
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a.rfind("--lammps-input=", 0) == 0) lammps_input = a.substr(15);
        if (a.rfind("--lammps-rate-only=", 0) == 0) rate_only = std::atoi(a.c_str() + 19);
        if (a.rfind("--simd=", 0) == 0)  // baseline | avx2 | avx512 (default: the best the CPU has)
            simd::set_level(a == "--simd=baseline" ? simd::Level::baseline
                            : a == "--simd=avx2"   ? simd::Level::avx2
                                                   : simd::Level::avx512);
    }
    if (rate_only > 0) {  // for scripts/bench_deposit_study.sh
        const Lattice l = lattice(rate_only);
        const int n = l.nx * l.nx * l.nz;
        lammps_data = "/tmp/sizetopo_bench_rate_" + std::to_string(getpid()) + ".data";
        write_lammps_data(l, lammps_data);
        for (int cores : {1, 2}) {
            std::vector<double> rates;
            for (int k = 0; k < 3; ++k) rates.push_back(run_lammps(lammps_input, lammps_data, n, cores, 1000));
            std::printf("lammps %d core(s): %.4g particle-steps/s (median of [%s], N = %d settled lattice)\n", cores,
                        median(rates), figures(rates).c_str(), n);
            std::remove((lammps_data + ".log" + std::to_string(cores)).c_str());
        }
        std::remove(lammps_data.c_str());
        return 0;
    }
    std::printf("bench-deposit: contact kernels at SIMD level %s\n", simd::name(simd::level()));
    const Lattice l = lattice(5000);
    have_lmp = std::system("command -v lmp > /dev/null 2>&1") == 0;
    lammps_data = "/tmp/sizetopo_bench_deposit_" + std::to_string(getpid()) + ".data";
    if (have_lmp) write_lammps_data(l, lammps_data);
    benchmark::Initialize(&argc, argv);
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    std::printf("\nbench-deposit: peak memory %.1f MB (whole run, up to N = 50 000)\n", usage.ru_maxrss / 1024.0);
    std::printf("scaling (medians): ");
    for (auto& [key, rates] : ours) std::printf("N=%d, %d thread(s): %.3g  ", key.first, key.second, median(rates));
    std::printf("particle-steps/s\n");
    side_by_side(l, 5);
    if (have_lmp) {
        std::remove(lammps_data.c_str());
        for (int ranks : {1, 2}) std::remove((lammps_data + ".log" + std::to_string(ranks)).c_str());
    }
    return 0;
}
