// Benchmark: contact evaluations per second on one core, for a bed of touching polydisperse
// spheres (Gaussian radii σ = 0.2, r_p0 = 10 µm, E = 1e8, scaled units as deposit uses them).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "core/samplers.hpp"
#include "dem/contact_model.hpp"
#include "dem/units.hpp"

using namespace sizetopo;
using namespace sizetopo::dem;

namespace {

// One stored contact of the bed: the pair's coefficients (cached per contact, as deposit can),
// its geometry and kinematics, and its history.
struct BedContact {
    PairCoefficients coefficients;
    Vec3 separation, v_i, w_i, v_j, w_j;
    ContactHistory history;
};

// A simple-cubic bed of 20³ spheres, each touching its 6 lattice neighbours: overlaps drawn
// from −0.5 δ_C (necks) to 3 δ_C, directions jittered by a few degrees, small random velocities
// and spins (the mix of a bed settling under gravity). About 3 contacts per particle.
std::vector<BedContact> make_bed(const ContactModel& model, std::uint64_t seed) {
    const int n = 20;
    Rng rng(seed, 1);
    TruncatedNormalSampler radius_sampler(1.0, 0.2, 0.3, 1.7);
    NormalSampler normal;
    std::vector<double> radius(n * n * n);
    for (auto& r : radius) r = radius_sampler(rng);
    auto index = [n](int x, int y, int z) { return (x * n + y) * n + z; };
    std::vector<BedContact> contacts;
    const double density = model.particle_material().density;
    for (int x = 0; x < n; ++x)
        for (int y = 0; y < n; ++y)
            for (int z = 0; z < n; ++z)
                for (int axis = 0; axis < 3; ++axis) {
                    int nb[3] = {x, y, z};
                    if (++nb[axis] == n) continue;
                    const double ri = radius[index(x, y, z)], rj = radius[index(nb[0], nb[1], nb[2])];
                    BedContact c;
                    c.coefficients = model.pair(ri, sphere_mass(ri, density), rj, sphere_mass(rj, density));
                    const double overlap = c.coefficients.critical_overlap * sample_uniform(rng, -0.5, 3.0);
                    Vec3 dir = Vec3::Zero();
                    dir[axis] = 1.0;
                    dir += 0.05 * Vec3(normal(rng), normal(rng), normal(rng));
                    c.separation = (ri + rj - overlap) * dir.normalized();
                    c.v_i = 1e-3 * Vec3(normal(rng), normal(rng), normal(rng));
                    c.v_j = 1e-3 * Vec3(normal(rng), normal(rng), normal(rng));
                    c.w_i = 1e-3 * Vec3(normal(rng), normal(rng), normal(rng));
                    c.w_j = 1e-3 * Vec3(normal(rng), normal(rng), normal(rng));
                    c.history.touching = true;  // bonded, so the necks count as contacts
                    contacts.push_back(c);
                }
    return contacts;
}

Material scaled_material(const Material& si) { return ScaledUnits::for_particles(10e-6, si).scale(si); }

void run_bed(benchmark::State& state, ContactOptions options, Material si) {
    const ContactModel model(options, scaled_material(si));
    auto bed = make_bed(model, 42);
    const double dt = 0.02;  // in scaled time units: ~ the default Δt of this bed
    Vec3 total_force = Vec3::Zero();
    for (auto _ : state) {
        for (auto& c : bed) {
            const auto r = model.evaluate_pair(c.coefficients, c.separation, c.v_i, c.w_i, c.v_j, c.w_j, c.history, dt);
            total_force += r.force_i;
        }
        benchmark::DoNotOptimize(total_force);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bed.size()));
    state.counters["contacts"] = static_cast<double>(bed.size());
}

Material bed_material(double gamma) {
    Material m;  // E = 1e8, ν = 0.33, ρ = 2500 (reference §3.2)
    m.surface_energy = gamma;
    return m;
}

void BM_ContactsJkrFullModel(benchmark::State& state) { run_bed(state, ContactOptions{}, bed_material(0.015)); }

void BM_ContactsJkrSlidingOnly(benchmark::State& state) {
    ContactOptions o;
    o.twisting = "none";
    o.rolling = "none";
    run_bed(state, o, bed_material(0.015));
}

void BM_ContactsHertzSliding(benchmark::State& state) {
    ContactOptions o;
    o.normal = "hertz";
    o.twisting = "none";
    o.rolling = "none";
    run_bed(state, o, bed_material(0.0));
}

// Pair coefficients per polydisperse pair (two cube roots), if not cached per contact.
void BM_PairCoefficients(benchmark::State& state) {
    const ContactModel model(ContactOptions{}, scaled_material(bed_material(0.015)));
    Rng rng(7, 2);
    std::vector<double> radius(4096);
    for (auto& r : radius) r = sample_uniform(rng, 0.5, 1.5);
    double sum = 0;
    std::size_t k = 0;
    for (auto _ : state) {
        const double ri = radius[k & 4095], rj = radius[(k * 7 + 3) & 4095];
        sum += model.pair(ri, ri * ri * ri, rj, rj * rj * rj).critical_overlap;
        ++k;
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_ContactsJkrFullModel);
BENCHMARK(BM_ContactsJkrSlidingOnly);
BENCHMARK(BM_ContactsHertzSliding);
BENCHMARK(BM_PairCoefficients);
BENCHMARK_MAIN();
