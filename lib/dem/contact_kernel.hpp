// The contact law of seed Eq. 1–3 as one inlined body per combination of sub-models, written on
// lanes (lanes.hpp): instantiated for one contact (the report path, the floor, tests) and for W
// contacts of a PairTable at once (the time step's pairs). The registry (contact_registry.cpp)
// instantiates every combination; ContactModel picks one by keyword at construction, so the slots
// inline into each other and the energies only a report needs are never computed in a step.
#pragma once
#include <cstddef>

#include "dem/contact_model.hpp"
#include "dem/contact_state.hpp"
#include "dem/pair_table.hpp"

namespace sizetopo::dem {

/// Relative kinematics of a contact (docs/dem-model.md, "Kinematics"; Marshall 2009).
template <class T>
SIZETOPO_LANE KinematicsLanes<T> contact_kinematics(const ModelCoefficients& c, const CoefficientLanes<T>& pc, const V3<T>& n,
                                                    T overlap, const V3<T>& v_rel, const V3<T>& w_i, const V3<T>& w_j) {
    using namespace lanes;
    KinematicsLanes<T> k;
    // Lever arms: r, or the distance to the contact plane (half the overlap from each centre;
    // for a wall the plane is the wall itself).
    const T velocity_lever_i = pc.radius_i - pc.wall_factor * c.lever_shift_velocity * overlap;
    const T velocity_lever_j = pc.radius_j - c.lever_shift_velocity * overlap;
    k.lever_i = pc.radius_i - pc.wall_factor * c.lever_shift_torque * overlap;
    k.lever_j = pc.radius_j - c.lever_shift_torque * overlap;
    // v_c = (v_i − v_j) + (l_i Ω_i + l_j Ω_j) × n (reference §2.1).
    const V3<T> contact_velocity = v_rel + cross(velocity_lever_i * w_i + velocity_lever_j * w_j, n);
    k.normal_velocity = dot(v_rel, n);
    k.slip_velocity = contact_velocity - dot(contact_velocity, n) * n;
    const V3<T> w_rel = w_i - w_j;
    k.twist_rate = dot(w_rel, n);
    // v_L = −R(Ω_i − Ω_j) × n + ½((r_j − r_i)/(r_i + r_j)) v_s (Kuhn & Bagi 2004 via Marshall
    // 2009; the second term is dropped for Wang et al. 2015). Reference §2.1.
    k.rolling_velocity = -pc.effective_radius * cross(w_rel, n) +
                         ((0.5 * c.kuhn_bagi_weight) * pc.size_asymmetry) * k.slip_velocity;
    return k;
}

/// Forces and torques of a contact: force on i (on j: −force_i), torques on i and on j.
template <class T> struct ForceLanes {
    V3<T> force_i, torque_i, torque_j;
};
/// What only a report needs (scalar).
struct ContactReportValues {
    double contact_radius, normal_force, elastic_normal_force, sliding_force, twisting_torque, rolling_torque,
        normal_energy, spring_energy;
    bool sliding_at_limit, twisting_at_limit, rolling_at_limit;
};

/// The contact law: n is the unit normal from i to j (or into the wall), v_rel = v_i − v_j.
/// Returns the lanes in contact; in the others the history is cleared (it was already clear,
/// or the contact ruptured) and the forces are zero. With a report, fills it (scalar only).
template <class Normal, class Damping, class Sliding, class Twisting, class Rolling, class T>
SIZETOPO_LANE Mask<T> contact_law(const ModelCoefficients& c, const CoefficientLanes<T>& pc, const V3<T>& n, T overlap,
                                  const V3<T>& v_rel, const V3<T>& w_i, const V3<T>& w_j, HistoryLanes<T>& history,
                                  double dt, ForceLanes<T>& out, ContactReportValues* report = nullptr) {
    using namespace lanes;
    NormalState<T> normal;
    const auto active = Normal::evaluate(pc, overlap, history, normal);
    const T zero = splat<T>(0.0);
    const V3<T> zero3{zero, zero, zero};
    if (!any(active)) {
        history = {zero3, zero3, zero, zero, active};
        out = {zero3, zero3, zero3};
        return active;
    }
    const KinematicsLanes<T> k = contact_kinematics(c, pc, n, overlap, v_rel, w_i, w_j);
    const T eta = Damping::coefficient(c, pc, normal);
    const T normal_force = normal.elastic_force + eta * k.normal_velocity;  // seed Eq. 1
    SlidingState<T> sliding;
    Sliding::evaluate(c, pc, normal, eta, n, k.slip_velocity, dt, history.sliding, sliding);
    T twist_energy, roll_energy;
    Mask<T> twist_at_limit, roll_at_limit;
    const T twist_torque =
        Twisting::evaluate(c, normal, sliding, k.twist_rate, dt, history.twist, twist_energy, twist_at_limit);
    const V3<T> roll_torque =
        Rolling::evaluate(c, pc, normal, n, k.rolling_velocity, dt, history.rolling, roll_energy, roll_at_limit);

    // Assembly (reference §2.5): force on i is −F_n n + F_s; sliding torques l_i n×F_s and
    // l_j n×F_s; twisting ±M_t n; rolling ±M_r.
    const V3<T> n_cross_fs = cross(n, sliding.force);
    out.force_i = select(active, -normal_force * n + sliding.force, zero3);
    out.torque_i = select(active, k.lever_i * n_cross_fs + twist_torque * n + roll_torque, zero3);
    out.torque_j = select(active, k.lever_j * n_cross_fs - twist_torque * n - roll_torque, zero3);
    history.sliding = select(active, history.sliding, zero3);
    history.rolling = select(active, history.rolling, zero3);
    history.twist = select(active, history.twist, zero);
    history.jkr_guess = select(active, history.jkr_guess, zero);
    if constexpr (std::is_same_v<T, double>) {
        if (report) {
            report->contact_radius = normal.contact_radius;
            report->normal_force = normal_force;
            report->elastic_normal_force = normal.elastic_force;
            report->sliding_force = std::sqrt(norm2(sliding.force));
            report->twisting_torque = twist_torque;
            report->rolling_torque = std::sqrt(norm2(roll_torque));
            report->normal_energy = normal.energy;
            report->spring_energy = sliding.energy + twist_energy + roll_energy;
            report->sliding_at_limit = sliding.at_limit;
            report->twisting_at_limit = twist_at_limit;
            report->rolling_at_limit = roll_at_limit;
        }
    }
    return active;
}

/// ContactKernel's contract for one contact (Report: fill the whole ContactResult).
template <class Normal, class Damping, class Sliding, class Twisting, class Rolling, bool Report>
[[gnu::flatten]] bool evaluate_contact(const ModelCoefficients& c, const PairCoefficients& pc, const Vec3& n, double overlap,
                                       const Vec3& v_rel, const Vec3& w_i, const Vec3& w_j, ContactHistory& history,
                                       double dt, ContactForces& out) {
    auto h = history_lanes(history);
    ForceLanes<double> f;
    ContactReportValues values;
    const bool active = contact_law<Normal, Damping, Sliding, Twisting, Rolling>(
        c, coefficient_lanes(pc), lanes::from(n), overlap, lanes::from(v_rel), lanes::from(w_i), lanes::from(w_j), h, dt,
        f, Report ? &values : nullptr);
    history = to_history(h);
    out.active = active;
    out.force_i = lanes::to_vec(f.force_i);
    out.torque_i = lanes::to_vec(f.torque_i);
    out.torque_j = lanes::to_vec(f.torque_j);
    if constexpr (Report) {
        if (active) {
            auto& r = static_cast<ContactResult&>(out);
            r.overlap = overlap;
            r.contact_radius = values.contact_radius;
            r.normal_force = values.normal_force;
            r.elastic_normal_force = values.elastic_normal_force;
            r.sliding_force = values.sliding_force;
            r.twisting_torque = values.twisting_torque;
            r.rolling_torque = values.rolling_torque;
            r.normal_energy = values.normal_energy;
            r.spring_energy = values.spring_energy;
            r.sliding_at_limit = values.sliding_at_limit;
            r.twisting_at_limit = values.twisting_at_limit;
            r.rolling_at_limit = values.rolling_at_limit;
        }
    }
    return active;
}

/// The two particles of W contacts, by lane.
template <class T> struct ParticleLanes {
    V3<T> xi, xj, vi, vj, wi, wj;
};
/// Contacts k .. k+W−1's particles, gathered lane by lane (core/simd.hpp's levels with hardware
/// gathers use gather_x86.hpp instead; the values are the same).
template <class T> SIZETOPO_LANE ParticleLanes<T> gather_particles(const PairBatch& b, std::size_t k) {
    using lanes::gather3;
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "gather3 reads Vec3 arrays as packed triples");
    const std::uint32_t *ii = b.table->i.data() + k, *jj = b.table->j.data() + k;
    return {gather3<T>(b.position, ii), gather3<T>(b.position, jj), gather3<T>(b.velocity, ii),
            gather3<T>(b.velocity, jj), gather3<T>(b.angular_velocity, ii), gather3<T>(b.angular_velocity, jj)};
}

/// Contacts k .. k+W−1 of a batch (W = width<T>), their particles gathered: loads the table's
/// lanes, evaluates the law and stores history and results (PairBatchKernel's contract).
template <class Normal, class Damping, class Sliding, class Twisting, class Rolling, class T>
SIZETOPO_LANE void pair_block(const ModelCoefficients& c, const PairBatch& b, std::size_t k, double dt,
                              const ParticleLanes<T>& particles) {
    using namespace lanes;
    PairTable& t = *b.table;
    auto load = [k](const auto& a) {
        T v;
        __builtin_memcpy(&v, a.data() + k, sizeof v);
        return v;
    };
    auto store = [k](auto& a, T v) { __builtin_memcpy(a.data() + k, &v, sizeof v); };
    const auto& [xi, xj, vi, vj, wi, wj] = particles;
    CoefficientLanes<T> pc;
#define SIZETOPO_FIELD(name) pc.name = load(t.name);
    SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
    pc.wall_factor = splat<T>(1.0);
    HistoryLanes<T> h{{load(t.sliding_x), load(t.sliding_y), load(t.sliding_z)},
                      {load(t.rolling_x), load(t.rolling_y), load(t.rolling_z)},
                      load(t.twist),
                      load(t.jkr_guess),
                      load(t.touching) != 0.0};
    // Minimum image in x and y (PeriodicBox::separation, lane-wise).
    V3<T> d = xj - xi;
    const double lx = b.box.lx, ly = b.box.ly;
    d.x = select(d.x > 0.5 * lx, d.x - lx, select(d.x < -0.5 * lx, d.x + lx, d.x));
    d.y = select(d.y > 0.5 * ly, d.y - ly, select(d.y < -0.5 * ly, d.y + ly, d.y));
    const T reach = pc.radius_i + pc.radius_j, distance2 = norm2(d);
    // Far apart and not bonded in every lane: nothing to compute, no square root.
    const auto candidate = either(h.touching, negate(distance2 > reach * reach));
    ForceLanes<T> f;
    if (any(candidate)) {
        const T distance = lanes::sqrt(distance2);
        const auto active = contact_law<Normal, Damping, Sliding, Twisting, Rolling>(
            c, pc, d * (1.0 / distance), reach - distance, vi - vj, wi, wj, h, dt, f);
        store(t.sliding_x, h.sliding.x), store(t.sliding_y, h.sliding.y), store(t.sliding_z, h.sliding.z);
        store(t.rolling_x, h.rolling.x), store(t.rolling_y, h.rolling.y), store(t.rolling_z, h.rolling.z);
        store(t.twist, h.twist), store(t.jkr_guess, h.jkr_guess);
        store(t.touching, select(active, splat<T>(1.0), splat<T>(0.0)));  // = active, read by the sums
    } else {
        const T zero = splat<T>(0.0);
        f = {{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}};
    }
    store(t.force_x, f.force_i.x), store(t.force_y, f.force_i.y), store(t.force_z, f.force_i.z);
    store(t.torque_i_x, f.torque_i.x), store(t.torque_i_y, f.torque_i.y), store(t.torque_i_z, f.torque_i.z);
    store(t.torque_j_x, f.torque_j.x), store(t.torque_j_y, f.torque_j.y), store(t.torque_j_z, f.torque_j.z);
}

/// Contacts [begin, end) in blocks of W lanes, the remainder one by one (same bits either way).
template <class Normal, class Damping, class Sliding, class Twisting, class Rolling, int W>
SIZETOPO_LANE void pair_range(const ModelCoefficients& c, const PairBatch& b, std::size_t begin, std::size_t end,
                              double dt) {
    std::size_t k = begin;
    if constexpr (W > 1)
        for (; k + W <= end; k += W)
            pair_block<Normal, Damping, Sliding, Twisting, Rolling>(c, b, k, dt, gather_particles<lanes::Lanes<W>>(b, k));
    for (; k < end; ++k) pair_block<Normal, Damping, Sliding, Twisting, Rolling>(c, b, k, dt, gather_particles<double>(b, k));
}

}  // namespace sizetopo::dem
