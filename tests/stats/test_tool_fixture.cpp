// Reading packing.h5 + tess.h5 into cells (provenance and size checks), and the synthetic input
// files of the tool tests: with SIZETOPO_FIXTURE_DIR set, the files are left there for
// tests/tools/localstats.sh and fitparams.sh (tessellate-independent, every value known).
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/samplers.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "lattices.hpp"
#include "stats/local_stats.hpp"
#include "stats/tess_input.hpp"

using namespace sizetopo;
namespace fs = std::filesystem;

namespace {
const double r0 = 5e-6;  // m

fs::path fixture_dir() {
    if (const char* d = std::getenv("SIZETOPO_FIXTURE_DIR")) { fs::create_directories(d); return d; }
    const fs::path d = fs::temp_directory_path() / ("sizetopo_stats_fixture_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

// Writes the packing of `cells` with the given parameters; returns its SHA-256.
std::string write_packing(const stats::CellComplex& cells, const fs::path& path, double ad, std::uint64_t seed, bool with_contacts) {
    io::Packing p;
    p.edges = cells.edges;
    p.periodic = cells.periodic;
    p.position = cells.position;
    p.radius = cells.radius;
    p.id = cells.id;
    if (with_contacts)
        for (std::size_t i = 0; i < cells.size(); ++i)
            for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k)
                if (std::size_t(cells.neighbours[k]) > i && cells.gap[k] <= 0) {
                    p.contacts.pairs.push_back({std::int64_t(i), cells.neighbours[k]});
                    for (auto* v : {&p.contacts.overlap, &p.contacts.contact_radius, &p.contacts.normal_force,
                                    &p.contacts.tangential_force, &p.contacts.rolling_torque})
                        v->push_back(0.0);
                }
    p.parameters.set("ad", ad);
    p.parameters.set("r0", r0);
    p.parameters.set("sigma", 0.0);
    p.parameters.set("distribution", "mono");
    p.parameters.set("seed", double(seed));
    p.complete();
    io::write_packing(p, path.string(), io::Provenance());
    return io::sha256_hex(io::read_input(path.string()));
}

// Writes tess.h5 of `cells` in the agreed layout, with a tessellate record naming `packing_sha`.
void write_tess(const stats::CellComplex& c, const fs::path& path, const std::string& packing_sha, long drop_last = 0) {
    io::H5Out out;
    const std::size_t n = c.size() - drop_last;
    out.group("/cells");
    out.group("/faces");
    out.write("/cells/volume", std::vector<double>(c.cell_volume.begin(), c.cell_volume.begin() + n), "m^3");
    std::vector<double> phi(n);
    for (std::size_t i = 0; i < n; ++i) phi[i] = 4.0 / 3.0 * M_PI * std::pow(c.radius[i], 3) / c.cell_volume[i];
    out.write("/cells/phi_local", phi);
    out.write("/cells/status", std::vector<std::int32_t>(c.status.begin(), c.status.begin() + n));
    out.write("/cells/neighbour_offsets", std::vector<std::int64_t>(c.offsets.begin(), c.offsets.begin() + n + 1));
    const std::size_t k = c.offsets[n];
    out.write("/cells/neighbours", std::vector<std::int64_t>(c.neighbours.begin(), c.neighbours.begin() + k));
    out.write_table("/cells/image_shift", std::vector<std::int64_t>(3 * k, 0), 3);
    out.write("/faces/area", std::vector<double>(c.face_area.begin(), c.face_area.begin() + k), "m^2");
    out.write("/faces/gap", std::vector<double>(c.gap.begin(), c.gap.begin() + k), "m");
    out.group("/parameters");
    out.attr("/parameters", "method", "navigation");
    out.attr("/parameters", "area_threshold", 0.0);
    out.attr("/parameters", "n_particles", std::int64_t(n));
    out.group("/parameters/provenance/00_tessellate");
    out.attr("/parameters/provenance/00_tessellate", "tool", "tessellate");
    out.attr("/parameters/provenance/00_tessellate", "input.0.path", "packing.h5");
    out.attr("/parameters/provenance/00_tessellate", "input.0.sha256", packing_sha);
    out.commit(path.string());
}

// SC slab at spacing 2 r0 whose pairs are, per pair, in contact with probability p_contact
// (d_s = 0) or separated by a gap drawn from Rayleigh(scale) or U(0, upper) (in r0). The cells stay
// the lattice's cubes: a synthetic tessellation with a known gap law, not a geometric one.
stats::CellComplex random_gap_slab(std::uint64_t seed, double p_contact, bool rayleigh, double gap_parameter) {
    stats::CellComplex c = lattice::simple_cubic(6, 6, 16, 2 * r0, r0, r0);
    for (std::size_t i = 0; i < c.size(); ++i)
        for (auto k = c.offsets[i]; k < c.offsets[i + 1]; ++k) {
            const std::uint64_t a = std::min<std::uint64_t>(i, c.neighbours[k]), b = std::max<std::uint64_t>(i, c.neighbours[k]);
            Rng rng(seed, a * 1000003 + b);  // the same draw from both sides of the pair
            const bool touching = rng.uniform() < p_contact;
            const double g = rayleigh ? sample_rayleigh(rng, gap_parameter) : gap_parameter * rng.uniform_pos();
            c.gap[k] = touching ? 0.0 : g * r0;
        }
    return c;
}
}  // namespace

TEST(ToolFixture, WritesAndReadsBackSimpleCubic) {
    const fs::path dir = fixture_dir();
    const stats::CellComplex sc = lattice::simple_cubic(6, 6, 16, 2 * r0, r0, r0);
    const std::string sha = write_packing(sc, dir / "sc_packing.h5", 12, 1, true);
    write_tess(sc, dir / "sc_tess.h5", sha);
    write_tess(sc, dir / "sc_tess_other.h5", std::string(64, 'a'));
    write_tess(sc, dir / "sc_tess_short.h5", sha, 36);
    const stats::CellComplex thin = lattice::simple_cubic(4, 4, 4, 2 * r0, r0, r0);
    write_tess(thin, dir / "thin_tess.h5", write_packing(thin, dir / "thin_packing.h5", 12, 1, false));

    const io::Packing packing = io::read_packing((dir / "sc_packing.h5").string());
    stats::CellInputInfo info;
    const stats::CellComplex cells = stats::read_cells(packing, io::read_tessellation((dir / "sc_tess.h5").string()), {}, info);
    EXPECT_EQ(info.r0_source, "packing /parameters r0");
    EXPECT_DOUBLE_EQ(cells.r0, r0);
    EXPECT_TRUE(cells.has_dem_contacts);
    stats::LocalStatsOptions o;
    o.bulk.margin_over_r0 = 5;
    const stats::LocalStats s = stats::compute_local_stats(cells, o, "sc");
    for (double phi : s.bulk_values("phi_local")) ASSERT_NEAR(phi, M_PI / 6, 1e-12);
    for (double z : s.bulk_values("z_dem")) ASSERT_EQ(z, 6);

    try {
        stats::read_cells(packing, io::read_tessellation((dir / "sc_tess_other.h5").string()), {}, info);
        FAIL() << "foreign tessellation accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("was not made from"), std::string::npos);
    }
    stats::CellInputOptions unchecked;
    unchecked.check_provenance = false;
    EXPECT_NO_THROW(stats::read_cells(packing, io::read_tessellation((dir / "sc_tess_other.h5").string()), unchecked, info));
    try {
        stats::read_cells(packing, io::read_tessellation((dir / "sc_tess_short.h5").string()), {}, info);
        FAIL() << "short tessellation accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::bad_data);
        EXPECT_NE(std::string(e.what()).find("sc_tess_short.h5"), std::string::npos) << e.what();
    }
}

TEST(ToolFixture, WritesRandomGapRuns) {
    // Five adhesion numbers x two seeds; Rayleigh(1.28) gaps (the paper's Ad = 12 law) and contact
    // probability 0.5 for Ad > 0.48 (so <Z> = 3 > z_min = 2 with n_b = 6), U(0, 1) gaps and 0.41 (the
    // non-adhesive p_c) otherwise.
    const fs::path dir = fixture_dir();
    for (double ad : {0.0, 0.015, 0.48, 2.4, 12.0})
        for (std::uint64_t seed : {1u, 2u}) {
            const bool adhesive = ad > 0.48;
            const stats::CellComplex c = random_gap_slab(seed * 100 + std::uint64_t(ad * 1000), adhesive ? 0.5 : 0.41, adhesive,
                                                         adhesive ? 1.28 : 1.0);
            const std::string stem = "run_ad" + io::format_double(ad) + "_seed" + std::to_string(seed);
            write_tess(c, dir / (stem + "_tess.h5"), write_packing(c, dir / (stem + "_packing.h5"), ad, seed, false));
        }
    EXPECT_TRUE(fs::exists(dir / "run_ad12_seed2_tess.h5"));
    if (!std::getenv("SIZETOPO_FIXTURE_DIR")) fs::remove_all(dir);
}
