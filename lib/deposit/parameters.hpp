// Parameters of a deposition (SI at this interface), their defaults, validation and record.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/size_distribution.hpp"
#include "dem/contact_model.hpp"
#include "dem/contact_options.hpp"
#include "dem/material.hpp"

namespace sizetopo::io { class ParameterSet; }

namespace sizetopo::deposit {

/// The DEM core's defaults plus a rolling dashpot β = 0.5, a quarter of critical (not in the
/// seed; contact_rolling.hpp: without one a deposited bed never comes to rest). The difference
/// is stated in the option table's row (dem/contact_options.cpp).
inline dem::ContactOptions deposition_contact_options() { return dem::contact_defaults(dem::ContactTool::deposit); }

/// When the settling damping starts (Parameters::settling_gate).
enum class SettlingGate { fill, network };
const char* to_string(SettlingGate);
/// "fill" or "network"; anything else is a usage error naming `where`.
SettlingGate parse_settling_gate(const std::string& word, const std::string& where);

/// Defaults: seed Table 1 (N, ρ, γ, μ_f, θ_crit, footprint) and the choices of docs/deposit.md for what the seed does not give
/// (E, ν, α, insertion gap, feed, rest thresholds).
struct Parameters {
    std::int64_t n = 5000;                 ///< spheres to insert
    SizeDistribution sizes{};              ///< r/r_p0 distribution (kind, σ, truncation window)
    double r0 = 10e-6;                     ///< mean radius r_p0, m
    double u0 = 1.0;                       ///< insertion speed U0, m/s
    double ad = 0;                         ///< adhesion number γ/(ρ U0² r_p0) (derived when not given)
    dem::Material material{};              ///< E, ν, γ, ρ of the spheres
    dem::ContactOptions contact = deposition_contact_options();  ///< the DEM core's model options (μ_f, α, θ_crit, β_roll, ...)
    double wall_modulus = std::numeric_limits<double>::infinity();  ///< floor E (inf: rigid)
    bool floor = true;                     ///< an adhesive flat floor at z = 0
    std::string floor_normal;              ///< the floor's normal sub-model (empty: the pairs', contact.normal)
    double footprint = 20;                 ///< Lx = Ly, in r_p0 (seed: 20 r_p0)
    double gravity = 9.81;                 ///< m/s², along −z
    double dt = 0;                         ///< s; 0: the DEM core's default criterion
    bool force_dt = false;                 ///< accept a dt above the stability bound
    double skin = 0.3;                     ///< Verlet skin, in r_p0
    double insertion_gap = 20;             ///< insertion plane above the bed top, in r_p0 (§4.1)
    double lid_gap = 60;                   ///< elastic lid above the insertion plane, in r_p0 (inf: none)
    double feed_fraction = 0.005;          ///< volume flux as a solid fraction φ_feed = Q V̄_p/(A U0) (§4.3)
    double feed_rate = 0;                  ///< particles per second (overrides feed_fraction when > 0)
    /// The dilute limit of the feed: each sphere is released only once nothing is awake and
    /// nothing falls (the bed asleep again, tested at the checks); needs sleeping. Overrides
    /// feed_fraction and feed_rate.
    bool feed_one_at_a_time = false;
    int check_every = 1000;                ///< steps between rest checks and observable samples
    int observable_samples = 2000;         ///< at most this many samples of the observables in the packing (every k-th and the last; 0: all)
    int rest_checks = 10;                  ///< consecutive passing checks that mean "at rest" (§4.5)
    double rest_kinetic = 1e-8;            ///< KE < this × N ½ m̄ U0²
    double rest_speed = 1e-4;              ///< max |v| < this × U0
    /// λ of Cundall's local damping (dem::Integrator::local_damping) applied from settling_gate
    /// on, until rest (0: none, the model's own dissipation only).
    /// Not in the seed: the bed's slowest collective modes (the whole bed swaying on its floor
    /// contacts, stiffened by the rolling springs) have damping ratios ~4e-3 in the contact
    /// model, so they ring for tens of ms (docs/deposit.md, "Settling"). 0.7 is PFC's default
    /// for static equilibrium.
    double settling_damping = 0.7;
    /// When the settling damping starts (docs/deposit.md, "Settling"):
    /// "fill" (default): as soon as every sphere is inserted and the last one has reached the bed,
    /// on every sphere touching something (spheres still aloft fly undamped and are damped from
    /// their next impact on); "network": once everything landed and the contact network has
    /// been fixed (same contact count, none at a sliding, twisting or rolling limit) for
    /// rest_checks checks, so the damping cannot change which contacts exist, after an undamped
    /// sway of tens of ms in a 5000-sphere bed (measured: Z 0.010 higher, φ the same, at N = 1000).
    SettlingGate settling_gate = SettlingGate::fill;
    /// Paying only for the spheres that move (docs/deposit.md, "What sleeps, what wakes"), from
    /// the first insertion on: a sphere of the bed that has been below the rest speed (rest_speed
    /// U0, for v and for Ω r) for rest_checks consecutive checks, with every sphere within
    /// sleep_hops contacts of it, stops being integrated; spheres aloft stay awake. A sleeper
    /// wakes when a contact of it with an awake sphere forms or breaks, an awake sphere touching
    /// it is faster than wake_speed U0, or its contact force moves by more than wake_force of its
    /// capacity (System::set_wake_force). With it, released spheres fall in closed form until
    /// they come within the Verlet reach of something (flight.hpp), and time in which nothing is
    /// awake is skipped to the next event. Off: every sphere is integrated at every step.
    bool sleeping = true;
    /// During the fill a sphere is quiet below sleep_speed U0 (v and Ω r); once the last sphere
    /// has reached the bed everything wakes and spheres sleep below rest_speed. The default is
    /// the rest speed: a faster threshold (1e-2, above the bed's recoil from each arrival) lets
    /// the bed sleep early in the fill but freezes the ringing that compacts it (measured at
    /// Ad = 12: φ 0.292 against 0.346; docs/notes/2026-12-21-paying-for-what-moves.md).
    double sleep_speed = 1e-4;
    /// With sleeping: λ of the local damping from the first insertion on, on spheres of the bed
    /// none of whose contacts formed or broke within rest_checks × check_every steps
    /// (System::set_quiet_damping), so that the bed in place stops ringing and can sleep while
    /// the fill goes on (0: none).
    double fill_damping = 0.0;  ///< 0.7 with sleep_speed 1e-2: fast, but a looser bed (above)
    int sleep_hops = 3;
    double wake_speed = 1e-2;              ///< in U0
    double wake_force = 1e-2;              ///< fraction of a sleeper's force capacity
    double max_time = std::numeric_limits<double>::infinity();       ///< simulated seconds
    double max_wall = std::numeric_limits<double>::infinity();       ///< wall-clock seconds
    std::int64_t max_steps = 1000000000000000000;  ///< 1e18: unlimited
    std::uint64_t seed = 1;
    double bulk_margin = 5;                ///< bulk slab excludes this many r_p0 at floor and top (§4.6)

    /// Ad, r0, u0: fills the one not given from the other two (Ad = γ/(ρ U0² r_p0), seed
    /// Methodology); all three given must agree to 1e-6. Throws usage errors.
    void resolve_adhesion(bool ad_given, bool r0_given, bool u0_given);
    /// deposit --from: continuing a packing of spheres with radii `radii` (m). r_p0 is their mean
    /// unless given; Ad and U0 then follow as resolve_adhesion's (r_p0 known); the settling
    /// damping is off unless given, so a continuation runs the contact physics as it is.
    void resolve_continuation(const std::vector<double>& radii, bool r0_given, bool ad_given, bool u0_given,
                              bool settling_given);
    /// A table distribution fixes r_p0 as its number-mean radius: sets r0 to it, or checks a
    /// given --r0 against it (usage error when they differ). Returns r0_given || the table did.
    bool take_table_r0(bool r0_given);
    /// The floor's contact options: the pairs' with the normal sub-model floor_normal.
    dem::ContactOptions floor_contact() const {
        dem::ContactOptions o = contact;
        if (!floor_normal.empty()) o.normal = floor_normal;
        return o;
    }
    /// Range checks with one clear message each (usage errors).
    void validate() const;
    /// Every value, given or defaulted, as /parameters attributes.
    void record(io::ParameterSet& out) const;
    /// Rebuilds the parameters from a record (checkpoints, --from): the inverse of record().
    static Parameters from_record(const io::ParameterSet& in, const std::string& where);
};

/// Adhesion number Ad = γ/(ρ U0² r_p0) (seed, Methodology).
inline double adhesion_number(double gamma, double rho, double u0, double r0) { return gamma / (rho * u0 * u0 * r0); }

}  // namespace sizetopo::deposit
