// The adhesive contact model: sub-models in fixed slots, pair coefficients, history, evaluation.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross products

#include "core/vec.hpp"
#include "dem/material.hpp"
#include "dem/periodic_box.hpp"

namespace sizetopo::dem {

/// Where a JKR contact breaks: Marshall's displacement-control point δ = −δ_C (F = −5/9 F_C), or
/// LAMMPS's force minimum δ = −9^{−1/3}δ_C (F = −F_C). Reference §1.3.
enum class Rupture { marshall, lammps };
/// Sliding limit: Marshall 2009 eq. 43 μ|F_ne + 2F_C|, or the seed's printed Eq. 2
/// μF_C|4x³ − x^{3/2} + 2| (reference §2.2 and §10.2: a misprint, kept for comparison).
enum class SlidingLimit { marshall, seed };
/// Rolling velocity: Marshall/Kuhn–Bagi 2004 with the size-asymmetry term, or Wang et al. 2015
/// without it (LAMMPS). Reference §2.1.
enum class RollingVelocity { marshall, wang };
/// Lever arm of the sliding force and of the contact-point velocity: the radius r (Marshall), the
/// distance to the contact plane r − δ/2 for both (exact angular-momentum balance), or LAMMPS's
/// mix (2021 pair granular): r in the contact-point velocity, r − δ/2 in the torques. §2.1, §5.2.
enum class LeverArm { radius, contact_point, lammps };

/// Every choice of the contact model; the defaults are reference dem-model.md's recommendations.
struct ContactOptions {
    std::string normal = "jkr";        ///< slot: hertz | jkr | dmt
    std::string damping = "marshall";  ///< slot: marshall (α√(m* k_N)) | none
    std::string sliding = "mindlin";   ///< slot: mindlin (k_T = 8G*a spring–dashpot–slider) | none
    std::string twisting = "marshall"; ///< slot: marshall (k_Q = k_T a²/2) | none
    std::string rolling = "marshall";  ///< slot: marshall (k_R = 4F_C x^{3/2}) | sds (LAMMPS) | none
    Rupture rupture = Rupture::marshall;
    SlidingLimit sliding_limit = SlidingLimit::marshall;
    RollingVelocity rolling_velocity = RollingVelocity::marshall;
    LeverArm lever_arm = LeverArm::contact_point;
    double twisting_prefactor = 3.0 * std::numbers::pi / 16.0;  ///< M_t,crit = c a F_s,crit (seed Eq. 3)
    double friction = 0.3;                 ///< μ_f (seed Table 1)
    double damping_alpha = 0.2;            ///< α of η_N = α√(m* k_N) (reference §3.2)
    double critical_rolling_angle = 0.01;  ///< θ_crit (seed: 0.6–1.0 %, Sumer & Sitti 2008)
    bool synchronized_history = false;     ///< springs from full-step velocities (reference §2.6)
    /// β of a rolling dashpot beside the rolling spring, c = β√(I* k_R/R) (0: none, as in the
    /// seed; contact_rolling.hpp says why a deposition needs one).
    double rolling_damping = 0.0;
    /// `rolling sds` (LAMMPS) coefficients in the model's units; NaN: derived (contact_rolling.hpp):
    /// k_roll = 12πγ = 4F_C/R (reference §5.1), γ_roll = β√(I* k_roll)/R per pair with β =
    /// rolling_damping, μ_roll = 2θ_crit.
    double rolling_stiffness = std::numeric_limits<double>::quiet_NaN();  ///< k_roll, force/length
    double rolling_gamma = std::numeric_limits<double>::quiet_NaN();      ///< γ_roll, force·time/length
    double rolling_friction = std::numeric_limits<double>::quiet_NaN();   ///< μ_roll
};

/// One line "key=value ..." naming every option, for provenance and CSV headers.
std::string describe(const ContactOptions& options);
Rupture parse_rupture(const std::string& s);
SlidingLimit parse_sliding_limit(const std::string& s);
RollingVelocity parse_rolling_velocity(const std::string& s);
LeverArm parse_lever_arm(const std::string& s);
const char* to_string(Rupture);
const char* to_string(SlidingLimit);
const char* to_string(RollingVelocity);
const char* to_string(LeverArm);

/// Per-contact state that must survive between steps (and neighbour-list rebuilds): keyed by the
/// particle pair by whoever stores it. Displacements are of i relative to j.
struct ContactHistory {
    Vec3 sliding = Vec3::Zero();  ///< ξ_s, accumulated tangential displacement
    Vec3 rolling = Vec3::Zero();  ///< ξ_L, accumulated rolling displacement
    double twist = 0.0;           ///< θ_t, accumulated twist angle
    double jkr_guess = 0.0;       ///< (a/a0)^{1/4} at the last evaluation: the JKR solver's warm start (0: none)
    bool touching = false;        ///< the contact has formed and not yet ruptured (JKR neck)
};

/// Everything about one pair (or particle–wall) that depends only on the two bodies: computed
/// once per pair type or per pair, then reused every step.
struct PairCoefficients {
    double radius_i = 0, radius_j = 0;  ///< r_i, r_j (r_j unused for a wall)
    double effective_radius = 0;        ///< R = r_i r_j/(r_i + r_j); r_i for a wall
    double effective_mass = 0;          ///< m* = m_i m_j/(m_i + m_j); m_i for a wall
    double effective_inertia = 0;       ///< I* = I_i I_j/(I_i + I_j), I = (2/5) m r²; I_i for a wall
    double sqrt_effective_mass = 0;     ///< √m*
    double sqrt_zero_load_stiffness = 0;  ///< √((4/3)E* a0): √k_N = this × x^{1/2}
    double sqrt_rolling_inertia = 0;    ///< 2√(I* F_C/R): √(I* k_R/R) = this × x^{3/4}
    double effective_modulus = 0;       ///< E*
    double effective_shear_modulus = 0; ///< G*
    double pulloff_force = 0;           ///< F_C = 3πγR (0 without adhesion)
    double zero_load_radius = 0;        ///< a0 = (9πγR²/E*)^{1/3}
    double critical_overlap = 0;        ///< δ_C = a0²/(2·6^{1/3}R)
    double inverse_critical_overlap = 0;  ///< 1/δ_C: D = δ/δ_C by a product
    double rupture_overlap = 0;         ///< the contact breaks when δ < −rupture_overlap
    double size_asymmetry = 0;          ///< (r_j − r_i)/(r_i + r_j); 1 for a wall (Kuhn–Bagi term)
    double rolling_gamma = 0;           ///< γ_roll of `rolling sds`
    bool wall = false;
};

/// A flat wall: the plane through `point` with unit `normal` pointing into the domain.
struct Wall {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ();
    Vec3 velocity = Vec3::Zero();
};

/// What a time step needs from one contact evaluation: force and torques on i, the torque on j;
/// the force on j is −force_i.
struct ContactForces {
    bool active = false;           ///< in contact (including a tensile JKR neck)
    Vec3 force_i = Vec3::Zero();
    Vec3 torque_i = Vec3::Zero();
    Vec3 torque_j = Vec3::Zero();
};

/// Everything one contact evaluation can report (for output, tests and energy balances).
struct ContactResult : ContactForces {
    double overlap = 0;            ///< δ
    double contact_radius = 0;     ///< a
    double normal_force = 0;       ///< F_n = F_ne + η_N v_R·n, positive repulsive
    double elastic_normal_force = 0;
    double sliding_force = 0;      ///< |F_s|
    double twisting_torque = 0;    ///< M_t (signed, along n)
    double rolling_torque = 0;     ///< |M_r|
    double normal_energy = 0;      ///< elastic energy of the normal law, 0 at δ = 0 (first touch)
    double spring_energy = 0;      ///< ½k_T|ξ_s|² + ½k_Q θ² + ½(k_R/R)|ξ_L|²
    /// Each slot's own word on whether it is at its cap (within 0.1 %, contact_state.hpp
    /// at_limit_fraction): the Coulomb slider, the twisting slider, the rolling cap (Marshall's
    /// |ξ_L| ≤ θ_crit R, or sds's |F_r| ≤ μ_roll F_n,crit).
    bool sliding_at_limit = false, twisting_at_limit = false, rolling_at_limit = false;
    bool at_limit() const { return sliding_at_limit || twisting_at_limit || rolling_at_limit; }
};

/// Scalar coefficients shared by every contact of a model (resolved from the options once).
struct ModelCoefficients {
    double friction, damping_alpha, critical_rolling_angle, twisting_prefactor, rolling_damping;
    double seed_limit_weight;      ///< 3 for the seed's Eq. 2, 0 for Marshall (see sliding)
    double kuhn_bagi_weight;       ///< 1 Marshall, 0 Wang
    double lever_shift_velocity;   ///< l = r − shift·δ in the contact-point velocity: 0 or ½
    double lever_shift_torque;     ///< the same in the sliding torques
    double rolling_stiffness, rolling_friction;  ///< k_roll, μ_roll of `rolling sds`
};

/// What validation needs to know of each sub-model (the registry, contact_registry.cpp, lists
/// the sub-model classes; their static members fill these).
struct NormalEntry {
    const char* keyword;
    bool cohesive;          ///< has F_C > 0 (needs a surface energy)
    double pulloff_factor;  ///< F_C = factor·πγR: 3 (JKR), 4 (DMT), 0
    bool radius_ratio;      ///< fills x = a/a0 (JKR)
};
struct DampingEntry { const char* keyword; };
struct SlidingEntry {
    const char* keyword;
    bool has_stiffness;
};
struct TwistingEntry {
    const char* keyword;
    bool needs_sliding_stiffness;
};
struct RollingEntry {
    const char* keyword;
    bool needs_radius_ratio;  ///< built on the JKR x = a/a0
};

/// One contact evaluation with the sub-models of a ContactOptions compiled into one function:
/// n is the unit normal from i to j (or into the wall), v_rel = v_i − v_j. Returns whether the
/// contact is active; when built for reports, `out` is a ContactResult and is filled whole.
using ContactKernel = bool (*)(const ModelCoefficients& c, const PairCoefficients& pc, const Vec3& n,
                               double overlap, const Vec3& v_rel, const Vec3& w_i, const Vec3& w_j,
                               ContactHistory& history, double dt, ContactForces& out);
/// The kernel for the slots named in `options` (keywords already validated).
ContactKernel select_kernel(const ContactOptions& options, bool report);

/// The pair contacts of a many-body system for one time step (pair_table.hpp).
struct PairBatch;
/// Evaluates contacts [begin, end) of a batch (forces only, as ContactKernel with Report = false).
using PairBatchKernel = void (*)(const ModelCoefficients& c, const PairBatch& batch, std::size_t begin,
                                 std::size_t end, double dt);
/// The batch kernel for the slots named in `options`.
PairBatchKernel select_batch_kernel(const ContactOptions& options);

/// The registries (one line per sub-model, in contact_registry.cpp).
const std::vector<NormalEntry>& normal_models();
const std::vector<DampingEntry>& damping_models();
const std::vector<SlidingEntry>& sliding_models();
const std::vector<TwistingEntry>& twisting_models();
const std::vector<RollingEntry>& rolling_models();

/// Relative kinematics of a contact (reference §2.1), exposed for tests.
struct ContactKinematics {
    Vec3 slip_velocity;     ///< v_s, tangential part of the contact-point velocity of i rel. to j
    Vec3 rolling_velocity;  ///< v_L
    double twist_rate;      ///< Ω_t = (Ω_i − Ω_j)·n
    double normal_velocity; ///< (v_i − v_j)·n, positive approaching
    double lever_i, lever_j;          ///< lever arms of the sliding torques
};

/// The contact law: one sub-model per slot, resolved once; evaluation is allocation-free.
class ContactModel {
public:
    /// Materials in the model's unit system. Throws usage_error when options are invalid.
    ContactModel(const ContactOptions& options, const Material& particle, const Material& wall);
    explicit ContactModel(const ContactOptions& options, const Material& particle)
        : ContactModel(options, particle, Material::rigid(particle.poisson_ratio)) {}

    /// Rejects unknown keywords, bad values and incompatible slot combinations (naming both).
    static void validate(const ContactOptions& options);

    /// Coefficients of the pair (r_i, m_i)–(r_j, m_j), both of the particle material.
    PairCoefficients pair(double radius_i, double mass_i, double radius_j, double mass_j) const;
    /// Coefficients of a particle against the wall material.
    PairCoefficients wall(double radius_i, double mass_i) const;

    /// Contact of i with j; `separation` = x_j − x_i (minimum image), v/w velocities and angular
    /// velocities. Updates the history; returns forces, torques and everything else reported.
    ContactResult evaluate_pair(const PairCoefficients& pc, const Vec3& separation, const Vec3& v_i,
                                const Vec3& w_i, const Vec3& v_j, const Vec3& w_j,
                                ContactHistory& history, double dt) const;
    /// Contact of particle i (centre x_i) with a flat wall.
    ContactResult evaluate_wall(const PairCoefficients& pc, const Wall& wall, const Vec3& x_i,
                                const Vec3& v_i, const Vec3& w_i, ContactHistory& history,
                                double dt) const;

    /// The time step's path: contacts [begin, end) of `batch`, as evaluate_pair with only forces
    /// and torques computed (no energies or reports) and no square root for a pair that is
    /// neither bonded nor overlapping. One call per range, so the kernel inlines into the loop.
    void pair_forces(const PairBatch& batch, std::size_t begin, std::size_t end, double dt) const {
        batch_kernel_(coeffs_, batch, begin, end, dt);
    }
    /// The same for a particle and a flat wall.
    bool wall_forces(const PairCoefficients& pc, const Wall& wall, const Vec3& x_i, const Vec3& v_i,
                     const Vec3& w_i, ContactHistory& history, double dt, ContactForces& out) const {
        const double overlap = pc.radius_i - (x_i - wall.point).dot(wall.normal);
        if (!history.touching && overlap < 0.0) return out.active = false;
        return step_kernel_(coeffs_, pc, -wall.normal, overlap, v_i - wall.velocity, w_i, Vec3::Zero(), history, dt,
                            out);
    }

    ContactKinematics kinematics(const PairCoefficients& pc, const Vec3& n, double overlap,
                                 const Vec3& v_rel, const Vec3& w_i, const Vec3& w_j) const;

    const ContactOptions& options() const { return options_; }
    const Material& particle_material() const { return particle_; }
    const Material& wall_material() const { return wall_; }
    const ModelCoefficients& coefficients() const { return coeffs_; }
    bool cohesive() const { return cohesive_; }

private:
    PairCoefficients make_pair(double r_eff, double m_eff, double e_eff, double g_eff) const;
    double rolling_gamma(const PairCoefficients& p) const;  ///< γ_roll of `rolling sds` for this pair

    ContactOptions options_;
    Material particle_, wall_;
    ModelCoefficients coeffs_{};
    bool cohesive_ = false;
    double pulloff_factor_ = 0;
    ContactKernel step_kernel_ = nullptr;    ///< forces only
    ContactKernel report_kernel_ = nullptr;  ///< fills a whole ContactResult
    PairBatchKernel batch_kernel_ = nullptr; ///< the time step's pairs
};

}  // namespace sizetopo::dem
