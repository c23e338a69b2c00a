// ContactModel: slot resolution, validation, pair coefficients and the per-contact evaluation.
#include "dem/contact_model.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "dem/contact_kernel.hpp"
#include "dem/jkr.hpp"

namespace sizetopo::dem {

namespace {

template <class Entry>
const Entry* find_entry(const std::vector<Entry>& registry, const std::string& keyword, const char* slot) {
    for (const auto& e : registry)
        if (keyword == e.keyword) return &e;
    std::string known;
    for (const auto& e : registry) known += std::string(known.empty() ? "" : ", ") + e.keyword;
    usage_error(std::string("unknown ") + slot + " model '" + keyword + "' (known: " + known + ")");
}

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}


}  // namespace

const char* to_string(Rupture r) { return r == Rupture::marshall ? "marshall" : "lammps"; }
const char* to_string(SlidingLimit s) { return s == SlidingLimit::marshall ? "marshall" : "seed"; }
const char* to_string(RollingVelocity r) { return r == RollingVelocity::marshall ? "marshall" : "wang"; }
const char* to_string(LeverArm l) {
    return l == LeverArm::radius ? "radius" : l == LeverArm::contact_point ? "contact-point" : "lammps";
}

Rupture parse_rupture(const std::string& s) {
    if (s == "marshall") return Rupture::marshall;
    if (s == "lammps") return Rupture::lammps;
    usage_error("rupture must be 'marshall' or 'lammps', got '" + s + "'");
}
SlidingLimit parse_sliding_limit(const std::string& s) {
    if (s == "marshall") return SlidingLimit::marshall;
    if (s == "seed") return SlidingLimit::seed;
    usage_error("sliding limit must be 'marshall' or 'seed', got '" + s + "'");
}
RollingVelocity parse_rolling_velocity(const std::string& s) {
    if (s == "marshall") return RollingVelocity::marshall;
    if (s == "wang") return RollingVelocity::wang;
    usage_error("rolling velocity must be 'marshall' or 'wang', got '" + s + "'");
}
LeverArm parse_lever_arm(const std::string& s) {
    if (s == "radius") return LeverArm::radius;
    if (s == "contact-point") return LeverArm::contact_point;
    if (s == "lammps") return LeverArm::lammps;
    usage_error("lever arm must be 'radius', 'contact-point' or 'lammps', got '" + s + "'");
}

// describe(): contact_options.cpp (the option table).

void ContactModel::validate(const ContactOptions& o) {
    const auto* normal = find_entry(normal_models(), o.normal, "normal");
    find_entry(damping_models(), o.damping, "damping");
    const auto* sliding = find_entry(sliding_models(), o.sliding, "sliding");
    const auto* twisting = find_entry(twisting_models(), o.twisting, "twisting");
    const auto* rolling = find_entry(rolling_models(), o.rolling, "rolling");
    if (rolling->needs_radius_ratio && !normal->radius_ratio)
        usage_error(std::string("rolling model '") + rolling->keyword + "' (k_R = 4F_C x^{3/2}, x = a/a0) needs the "
                    "JKR normal model, but normal model '" + normal->keyword + "' has no x; use --rolling sds or none");
    if (twisting->needs_sliding_stiffness && !sliding->has_stiffness)
        usage_error(std::string("twisting model '") + twisting->keyword + "' (k_Q = k_T a²/2) needs a sliding "
                    "stiffness, but sliding model '" + sliding->keyword + "' has none; use --twisting none");
    if (!(o.friction >= 0.0) || !std::isfinite(o.friction))
        usage_error("friction coefficient must be >= 0, got " + fmt(o.friction));
    if (!(o.damping_alpha >= 0.0) || !std::isfinite(o.damping_alpha))
        usage_error("damping alpha must be >= 0, got " + fmt(o.damping_alpha));
    if (!(o.critical_rolling_angle > 0.0) || !std::isfinite(o.critical_rolling_angle))
        usage_error("critical rolling angle must be > 0, got " + fmt(o.critical_rolling_angle));
    if (!(o.twisting_prefactor > 0.0) || !std::isfinite(o.twisting_prefactor))
        usage_error("twisting prefactor must be > 0, got " + fmt(o.twisting_prefactor));
    if (!(o.rolling_damping >= 0.0) || !std::isfinite(o.rolling_damping))
        usage_error("rolling damping must be >= 0, got " + fmt(o.rolling_damping));
    // NaN: derived (ContactOptions); a given value must be a finite number in range.
    if (!std::isnan(o.rolling_stiffness) && !(o.rolling_stiffness > 0.0 && std::isfinite(o.rolling_stiffness)))
        usage_error("rolling stiffness k_roll must be > 0, got " + fmt(o.rolling_stiffness));
    if (!std::isnan(o.rolling_gamma) && !(o.rolling_gamma >= 0.0 && std::isfinite(o.rolling_gamma)))
        usage_error("rolling gamma must be >= 0, got " + fmt(o.rolling_gamma));
    if (!std::isnan(o.rolling_friction) && !(o.rolling_friction >= 0.0 && std::isfinite(o.rolling_friction)))
        usage_error("rolling friction mu_roll must be >= 0, got " + fmt(o.rolling_friction));
}

ContactModel::ContactModel(const ContactOptions& options, const Material& particle, const Material& wall)
    : options_(options), particle_(particle), wall_(wall) {
    validate(options);
    auto check_material = [](const Material& m, const char* what, bool may_be_rigid) {
        if (!(m.youngs_modulus > 0.0) || (!may_be_rigid && !std::isfinite(m.youngs_modulus)))
            usage_error(std::string(what) + " Young's modulus must be > 0, got " + fmt(m.youngs_modulus));
        if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
            usage_error(std::string(what) + " Poisson ratio must lie in (-1, 0.5), got " + fmt(m.poisson_ratio));
        if (!(m.surface_energy >= 0.0) || !std::isfinite(m.surface_energy))
            usage_error(std::string(what) + " surface energy must be >= 0, got " + fmt(m.surface_energy));
    };
    check_material(particle, "particle", false);
    check_material(wall, "wall", true);
    if (!(particle.density > 0.0) || !std::isfinite(particle.density))
        usage_error("particle density must be > 0, got " + fmt(particle.density));
    const auto* normal = find_entry(normal_models(), options.normal, "normal");
    cohesive_ = normal->cohesive;
    pulloff_factor_ = normal->pulloff_factor;
    step_kernel_ = select_kernel(options, false);
    report_kernel_ = select_kernel(options, true);
    batch_kernel_ = select_batch_kernel(options);
    if (!step_kernel_ || !report_kernel_ || !batch_kernel_)  // validate() rejects what the registry omits
        internal_error("no contact kernel for " + describe(options));
    if (cohesive_ && !(particle.surface_energy > 0.0))
        usage_error("normal model '" + options.normal + "' needs a surface energy > 0; use --normal hertz");
    coeffs_.friction = options.friction;
    coeffs_.damping_alpha = options.damping_alpha;
    coeffs_.critical_rolling_angle = options.critical_rolling_angle;
    coeffs_.twisting_prefactor = options.twisting_prefactor;
    coeffs_.rolling_damping = options.rolling_damping;
    coeffs_.seed_limit_weight = options.sliding_limit == SlidingLimit::seed ? 3.0 : 0.0;
    coeffs_.kuhn_bagi_weight = options.rolling_velocity == RollingVelocity::marshall ? 1.0 : 0.0;
    coeffs_.lever_shift_velocity = options.lever_arm == LeverArm::contact_point ? 0.5 : 0.0;
    coeffs_.lever_shift_torque = options.lever_arm == LeverArm::radius ? 0.0 : 0.5;
    // `rolling sds` defaults (reference §5.1): k_roll = 12πγ = 4F_C/R, μ_roll = 2θ_crit.
    coeffs_.rolling_stiffness = std::isnan(options.rolling_stiffness)
                                    ? 12.0 * std::numbers::pi * particle.surface_energy
                                    : options.rolling_stiffness;
    coeffs_.rolling_friction =
        std::isnan(options.rolling_friction) ? 2.0 * options.critical_rolling_angle : options.rolling_friction;
    if (options.rolling == "sds" && !(coeffs_.rolling_stiffness > 0.0))
        usage_error("rolling model 'sds' needs k_roll > 0: give --rolling-stiffness or a surface energy > 0");
}

PairCoefficients ContactModel::make_pair(double r_eff, double m_eff, double e_eff, double g_eff) const {
    PairCoefficients p;
    p.effective_radius = r_eff;
    p.effective_mass = m_eff;
    p.sqrt_effective_mass = std::sqrt(m_eff);
    p.effective_modulus = e_eff;
    p.effective_shear_modulus = g_eff;
    if (cohesive_) {
        const double gamma = particle_.surface_energy;
        p.pulloff_force = pulloff_factor_ * std::numbers::pi * gamma * r_eff;  // F_C = 3πγR (JKR, §1.1), 4πγR (DMT)
        p.zero_load_radius = std::cbrt(9.0 * std::numbers::pi * gamma * r_eff * r_eff / e_eff);  // a0, §1.1
        p.critical_overlap = p.zero_load_radius * p.zero_load_radius / (2.0 * std::cbrt(6.0) * r_eff);
        p.inverse_critical_overlap = 1.0 / p.critical_overlap;
        p.sqrt_zero_load_stiffness = std::sqrt(4.0 / 3.0 * e_eff * p.zero_load_radius);
        p.rupture_overlap = options_.rupture == Rupture::marshall
                                ? p.critical_overlap
                                : -jkr::overlap_ratio_force_minimum * p.critical_overlap;
    }
    return p;
}

PairCoefficients ContactModel::pair(double radius_i, double mass_i, double radius_j, double mass_j) const {
    auto p = make_pair(radius_i * radius_j / (radius_i + radius_j), mass_i * mass_j / (mass_i + mass_j),
                       effective_modulus(particle_, particle_), effective_shear_modulus(particle_, particle_));
    p.radius_i = radius_i;
    p.radius_j = radius_j;
    const double inertia_i = 0.4 * mass_i * radius_i * radius_i, inertia_j = 0.4 * mass_j * radius_j * radius_j;
    p.effective_inertia = inertia_i * inertia_j / (inertia_i + inertia_j);  // I = (2/5) m r², reference §2.5
    p.sqrt_rolling_inertia = 2.0 * std::sqrt(p.effective_inertia * p.pulloff_force / p.effective_radius);
    p.size_asymmetry = (radius_j - radius_i) / (radius_i + radius_j);
    p.rolling_gamma = rolling_gamma(p);
    return p;
}

PairCoefficients ContactModel::wall(double radius_i, double mass_i) const {
    auto p = make_pair(radius_i, mass_i, effective_modulus(particle_, wall_), effective_shear_modulus(particle_, wall_));
    p.radius_i = radius_i;
    p.radius_j = 0.0;
    p.effective_inertia = 0.4 * mass_i * radius_i * radius_i;
    p.sqrt_rolling_inertia = 2.0 * std::sqrt(p.effective_inertia * p.pulloff_force / p.effective_radius);
    p.size_asymmetry = 1.0;  // limit r_j → ∞ of (r_j − r_i)/(r_i + r_j)
    p.wall = true;
    p.rolling_gamma = rolling_gamma(p);
    return p;
}

double ContactModel::rolling_gamma(const PairCoefficients& p) const {
    // γ_roll = β√(I* k_roll)/R: the sds torque is R²(k_roll θ + γ_roll θ') for a rolling angle θ =
    // |ξ_L|/R, so this is β/2 of critical damping of I*θ'' = −R²k_roll θ, the same fraction as
    // RollingMarshall's dashpot (and its coefficient at x = 1 for the default k_roll).
    if (!std::isnan(options_.rolling_gamma)) return options_.rolling_gamma;
    return options_.rolling_damping * std::sqrt(p.effective_inertia * coeffs_.rolling_stiffness) / p.effective_radius;
}

ContactKinematics ContactModel::kinematics(const PairCoefficients& pc, const Vec3& n, double overlap,
                                           const Vec3& v_rel, const Vec3& w_i, const Vec3& w_j) const {
    const auto k = contact_kinematics(coeffs_, coefficient_lanes(pc), lanes::from(n), overlap, lanes::from(v_rel),
                                      lanes::from(w_i), lanes::from(w_j));
    return {lanes::to_vec(k.slip_velocity), lanes::to_vec(k.rolling_velocity), k.twist_rate, k.normal_velocity,
            k.lever_i, k.lever_j};
}

ContactResult ContactModel::evaluate_pair(const PairCoefficients& pc, const Vec3& separation, const Vec3& v_i,
                                          const Vec3& w_i, const Vec3& v_j, const Vec3& w_j,
                                          ContactHistory& history, double dt) const {
    ContactResult r;
    const double distance = separation.norm();
    r.overlap = pc.radius_i + pc.radius_j - distance;
    // Far apart and not bonded: nothing to compute (also avoids n = 0/0 for coincident centres).
    if (!history.touching && r.overlap < 0.0) return r;
    report_kernel_(coeffs_, pc, separation * (1.0 / distance), r.overlap, v_i - v_j, w_i, w_j, history, dt, r);
    return r;
}

ContactResult ContactModel::evaluate_wall(const PairCoefficients& pc, const Wall& wall, const Vec3& x_i,
                                          const Vec3& v_i, const Vec3& w_i, ContactHistory& history,
                                          double dt) const {
    ContactResult r;
    r.overlap = pc.radius_i - (x_i - wall.point).dot(wall.normal);
    if (!history.touching && r.overlap < 0.0) return r;
    // n points from the particle towards the wall.
    report_kernel_(coeffs_, pc, -wall.normal, r.overlap, v_i - wall.velocity, w_i, Vec3::Zero(), history, dt, r);
    return r;
}

}  // namespace sizetopo::dem
