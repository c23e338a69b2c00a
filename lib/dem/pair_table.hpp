// The pair contacts of a many-body system as a structure of arrays: one array per coefficient,
// per history component and per result component, so that W consecutive contacts load into W
// lanes with one instruction each (contact_kernel.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include "core/aligned.hpp"
#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// The PairCoefficients fields a time step reads (contact_kernel.hpp loads exactly these).
#define SIZETOPO_STEP_COEFFICIENTS(X)                                                                   \
    X(radius_i) X(radius_j) X(effective_radius) X(sqrt_effective_mass) X(sqrt_zero_load_stiffness)     \
    X(sqrt_rolling_inertia) X(effective_modulus) X(effective_shear_modulus) X(pulloff_force)           \
    X(zero_load_radius) X(critical_overlap) X(inverse_critical_overlap) X(rupture_overlap) X(size_asymmetry)   \
    X(rolling_gamma)

/// Contacts k = 0 .. size()−1, each joining particles i[k] < j[k]. Arrays start on cache lines,
/// so threads evaluating chunks of a multiple of 8 contacts never write the same line.
struct PairTable {
    AlignedVector<std::uint32_t> i, j;
#define SIZETOPO_FIELD(name) AlignedVector<double> name;
    SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
    // ContactHistory by component; touching as 0/1 (after a step: 1 exactly for the contacts
    // that were active in it).
    AlignedVector<double> sliding_x, sliding_y, sliding_z, rolling_x, rolling_y, rolling_z, twist, jkr_guess, touching;
    // The last evaluation (zero for an inactive contact): force on i (on j: minus it), torques.
    AlignedVector<double> force_x, force_y, force_z, torque_i_x, torque_i_y, torque_i_z, torque_j_x, torque_j_y,
        torque_j_z;

    std::size_t size() const { return i.size(); }
    void clear() { resize(0); }
    /// Contacts 0 .. n−1 (new ones unset, not even zeroed: fill them with set() or copy()).
    void resize(std::size_t n) { for_each_array([n](auto& a) { a.resize(n); }); }
    /// Contact k joins pi < pj with these coefficients and history; results zero.
    void set(std::size_t k, std::uint32_t pi, std::uint32_t pj, const PairCoefficients& c, const ContactHistory& h) {
        i[k] = pi;
        j[k] = pj;
#define SIZETOPO_FIELD(name) name[k] = c.name;
        SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
        set_history(k, h);
        clear_results(k);
    }
    /// Contact k becomes contact `from` of `other`, history and last results included: a
    /// contact between two sleeping spheres is not evaluated again, and its force still counts
    /// in the test that wakes them (deposit/system.hpp).
    void copy(std::size_t k, const PairTable& other, std::size_t from) {
        for_each_array_pair(other, [k, from](auto& mine, const auto& theirs) { mine[k] = theirs[from]; });
    }
    void push_back(std::uint32_t pi, std::uint32_t pj, const PairCoefficients& c, const ContactHistory& h) {
        resize(size() + 1);
        set(size() - 1, pi, pj, c, h);
    }
    ContactHistory history(std::size_t k) const {
        ContactHistory h;
        h.sliding = Vec3(sliding_x[k], sliding_y[k], sliding_z[k]);
        h.rolling = Vec3(rolling_x[k], rolling_y[k], rolling_z[k]);
        h.twist = twist[k];
        h.jkr_guess = jkr_guess[k];
        h.touching = touching[k] != 0.0;
        return h;
    }
    void set_history(std::size_t k, const ContactHistory& h) {
        sliding_x[k] = h.sliding.x(), sliding_y[k] = h.sliding.y(), sliding_z[k] = h.sliding.z();
        rolling_x[k] = h.rolling.x(), rolling_y[k] = h.rolling.y(), rolling_z[k] = h.rolling.z();
        twist[k] = h.twist;
        jkr_guess[k] = h.jkr_guess;
        touching[k] = h.touching ? 1.0 : 0.0;
    }
    Vec3 force(std::size_t k) const { return Vec3(force_x[k], force_y[k], force_z[k]); }
    Vec3 torque_i(std::size_t k) const { return Vec3(torque_i_x[k], torque_i_y[k], torque_i_z[k]); }
    Vec3 torque_j(std::size_t k) const { return Vec3(torque_j_x[k], torque_j_y[k], torque_j_z[k]); }

private:
    void clear_results(std::size_t k) {
        force_x[k] = force_y[k] = force_z[k] = 0.0;
        torque_i_x[k] = torque_i_y[k] = torque_i_z[k] = torque_j_x[k] = torque_j_y[k] = torque_j_z[k] = 0.0;
    }
    template <class Fn> void for_each_array(Fn fn) {
        fn(i), fn(j);
#define SIZETOPO_FIELD(name) fn(name);
        SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
        for (auto* a : {&sliding_x, &sliding_y, &sliding_z, &rolling_x, &rolling_y, &rolling_z, &twist, &jkr_guess,
                        &touching, &force_x, &force_y, &force_z, &torque_i_x, &torque_i_y, &torque_i_z, &torque_j_x,
                        &torque_j_y, &torque_j_z})
            fn(*a);
    }
    /// Every array of this table beside `other`'s.
    template <class Fn> void for_each_array_pair(const PairTable& other, Fn fn) {
        fn(i, other.i), fn(j, other.j);
#define SIZETOPO_FIELD(name) fn(name, other.name);
        SIZETOPO_STEP_COEFFICIENTS(SIZETOPO_FIELD)
#undef SIZETOPO_FIELD
        fn(sliding_x, other.sliding_x), fn(sliding_y, other.sliding_y), fn(sliding_z, other.sliding_z);
        fn(rolling_x, other.rolling_x), fn(rolling_y, other.rolling_y), fn(rolling_z, other.rolling_z);
        fn(twist, other.twist), fn(jkr_guess, other.jkr_guess), fn(touching, other.touching);
        fn(force_x, other.force_x), fn(force_y, other.force_y), fn(force_z, other.force_z);
        fn(torque_i_x, other.torque_i_x), fn(torque_i_y, other.torque_i_y), fn(torque_i_z, other.torque_i_z);
        fn(torque_j_x, other.torque_j_x), fn(torque_j_y, other.torque_j_y), fn(torque_j_z, other.torque_j_z);
    }
};

/// One time step's pair contacts: the table (coefficients, history advanced, results written)
/// and the particles it indexes. Each contact writes only its own slots, so a range of contacts
/// can be evaluated by any thread and summed per particle in a fixed order.
struct PairBatch {
    PairTable* table = nullptr;
    const Vec3* position = nullptr;  ///< per particle
    const Vec3* velocity = nullptr;
    const Vec3* angular_velocity = nullptr;
    PeriodicBox box;                 ///< minimum image in x and y
};

}  // namespace sizetopo::dem
