// A small all-pairs DEM system (a few spheres and flat walls): collisions, tests, calibration.
#pragma once
#include <cstddef>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/integrator.hpp"
#include "dem/particles.hpp"

namespace sizetopo::dem {

/// Every pair and every particle–wall combination is a permanent contact slot (O(N²), meant for
/// N ≲ 100). All quantities in the model's units.
class FewBodySystem {
public:
    FewBodySystem(const ContactModel& model, double dt, const Vec3& gravity);

    /// Adds a sphere of the model's particle material; mass from its density.
    std::size_t add_particle(const Vec3& x, const Vec3& v, const Vec3& w, double radius, bool fixed = false);
    std::size_t add_wall(const Wall& wall);

    /// Computes the forces of the initial state; call after adding bodies, before step().
    void start();
    /// One velocity-Verlet step.
    void step();

    double time() const { return time_; }
    Particles& particles() { return particles_; }
    const Particles& particles() const { return particles_; }
    const ContactModel& model() const { return model_; }
    const Integrator& integrator() const { return integrator_; }

    /// The last evaluation and the history of the contact of i < j, or of particle i with wall w.
    const ContactResult& pair_contact(std::size_t i, std::size_t j) const;
    ContactHistory& pair_history(std::size_t i, std::size_t j);
    const PairCoefficients& pair_coefficients(std::size_t i, std::size_t j) const;
    const ContactResult& wall_contact(std::size_t i, std::size_t w) const;
    std::size_t active_contacts() const;

    double kinetic_energy() const;           ///< translational + rotational, fixed bodies excluded
    double contact_energy() const;           ///< Σ normal and spring energies of active contacts
    double potential_energy() const;         ///< −Σ m g·x of free particles
    Vec3 momentum() const;
    Vec3 angular_momentum() const;           ///< about the origin, orbital + spin

private:
    struct PairSlot {
        std::size_t i, j;
        PairCoefficients coefficients;
        ContactHistory history;
        ContactResult result;
    };
    struct WallSlot {
        std::size_t i, w;
        PairCoefficients coefficients;
        ContactHistory history;
        ContactResult result;
    };
    void compute_forces();
    std::size_t pair_index(std::size_t i, std::size_t j) const;

    ContactModel model_;
    Integrator integrator_;
    Particles particles_;
    std::vector<Wall> walls_;
    std::vector<PairSlot> pairs_;
    std::vector<WallSlot> wall_slots_;
    std::vector<Vec3> sync_v_, sync_w_;
    double time_ = 0.0;
    bool started_ = false;
};

}  // namespace sizetopo::dem
