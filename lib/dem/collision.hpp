// Binary and particle–wall collisions: restitution, contact time, sticking (the `collide` physics).
#pragma once
#include <string>

#include "dem/contact_model.hpp"
#include "dem/time_step.hpp"

namespace sizetopo::dem {

/// One collision, in SI units. The bodies touch with the line of centres along x; the approach
/// velocity of 1 relative to 2 (or to the wall) makes `angle_deg` with it, in the x–y plane.
struct CollisionSetup {
    double radius_1 = 10e-6;
    double radius_2 = 10e-6;     ///< ignored when `wall`
    bool wall = false;
    Material material;           ///< both particles
    Material wall_material = Material::rigid(0.33);
    ContactOptions options;
    double speed = 0.1;          ///< relative approach speed, m/s
    double angle_deg = 0.0;      ///< 0 = head-on
    double spin = 0.0;           ///< angular velocity of particle 1 about z, rad/s
    double dt = 0.0;             ///< s; 0 = default_time_step()
    double max_time = 0.0;       ///< s; 0 = 2000 τ_C + 50 t_c (a contact still alive then is stuck)
};

/// What a collision gave, in SI units.
struct CollisionResult {
    double speed = 0;                 ///< impact speed |v_1 − v_2|
    double restitution = 0;           ///< e_n = −(v_out·n)/(v_in·n); 0 when stuck
    double tangential_restitution = 0;///< β = −(v_c,t,out·t)/|v_c,t,in| of the contact point; NaN if v_c,t,in = 0
    bool stuck = false;
    double contact_time = 0;          ///< s, first touch to rupture; +inf when stuck
    double max_overlap = 0;           ///< m
    TimeStep time_step;               ///< in s
    long steps = 0;
};

/// Runs one collision to rupture, or until it is bound (total energy in the centre-of-mass frame
/// below the rupture energy) or `max_time` passes.
CollisionResult run_collision(const CollisionSetup& setup);

/// The smallest impact speed that does not stick, by bisection to a relative width `tolerance`,
/// with one time step for every trial (that of the first upper bound). 0 without adhesion.
double find_sticking_velocity(const CollisionSetup& setup, double tolerance = 1e-4);

}  // namespace sizetopo::dem
