// A small deterministic deposition against the LAMMPS side-by-side's measured values
// (docs/deposit.md, "Beside LAMMPS": N = 1000, three seeds, LAMMPS φ = 0.5427 ± 0.0111 and
// Z = 3.959 ± 0.055, mean ± run-to-run SD; deposit 0.5422 ± 0.0070 and 3.868 ± 0.076).
//
// The case is that protocol (deposit's LAMMPS-compatible mode, Ad = 0.6, Gaussian σ = 0.4 in
// [0.2, 1.8] r_p0, dt = 1e-8 s, φ_feed = 0.05, to t = 6 ms, no settling damping) with N = 300 on
// a 10 r_p0 footprint, so it runs in seconds; the bulk slab (5 r_p0 margins) then holds ~210
// spheres instead of ~660.
// The tolerance: one run of this size scatters about the mean with the run-to-run SD, which
// scales as 1/√(bulk spheres): LAMMPS's SDs × √(660/210) ≈ 1.8 give 0.020 in φ and 0.10 in Z
// (measured here for seeds 1–3: φ 0.548, 0.498, 0.534, SD 0.026; Z 4.02, 3.84, 4.04, SD 0.11).
// Three of those SDs, φ ± 0.06 and Z ± 0.3, bound a single run with 99.7 % probability; the
// mean of the three small runs (φ 0.526 ± 0.015, Z 3.96 ± 0.06, ± standard error) shows no
// finite-size shift beyond that. It fails on any change of the bed's φ or Z larger than three SDs
// of one run, which issue 5's ordering-only physics check (Ad = 12 looser than Ad = 0.015) does not.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "deposit/deposition.hpp"

using namespace sizetopo;
using namespace sizetopo::deposit;

TEST(DepositReference, SmallLammpsModeRunMatchesTheSideBySide) {
    Parameters p;
    p.n = 300;
    p.footprint = 10;
    p.sizes.kind = SizeKind::gaussian;
    p.sizes.sigma = 0.4;
    p.sizes.r_min = 0.2;
    p.sizes.r_max = 1.8;
    p.r0 = 1e-5;
    p.u0 = 1;
    p.resolve_adhesion(false, true, true);  // Ad = γ/(ρ U0² r_p0) = 0.6
    p.dt = 1e-8;
    p.feed_fraction = 0.05;
    p.max_time = 6e-3;
    p.settling_damping = 0;  // LAMMPS has none
    p.contact.rupture = dem::Rupture::lammps;
    p.contact.lever_arm = dem::LeverArm::lammps;
    p.contact.rolling_velocity = dem::RollingVelocity::wang;
    p.contact.twisting_prefactor = 2.0 / 3.0;
    p.contact.rolling = "sds";
    p.contact.rolling_stiffness = 12 * std::numbers::pi * p.material.surface_energy;  // k_roll = 12πγ
    p.contact.rolling_friction = 2 * p.contact.critical_rolling_angle;                // μ_roll = 2θ_crit
    p.floor_normal = "dmt";
    p.seed = 1;
    ASSERT_NEAR(p.ad, 0.6, 1e-12);
    Deposition d(p);
    d.run(RunControl{});
    const BulkMeasure bulk = d.bulk();
    EXPECT_GT(bulk.bulk_particles, 150);
    EXPECT_NEAR(bulk.phi, 0.5427, 0.06) << "bulk particles " << bulk.bulk_particles;
    EXPECT_NEAR(bulk.z_mean, 3.959, 0.3) << "bulk particles " << bulk.bulk_particles;
}
