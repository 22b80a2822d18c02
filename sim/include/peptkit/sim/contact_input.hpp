// What the contact loop tells a contact model about one contact at one step, and what the model
// gives back (contact_model.hpp). SI units.
//
// For two beads i and j (the force is on i; j feels the opposite): n is the unit vector from j's
// centre to i's, delta = r_i + r_j - |x_i - x_j| > 0 the overlap, v the velocity of i's surface
// against j's at the middle of the overlap (lever arms a = r - delta/2), the reduced mass
// m_i m_j / (m_i + m_j) and the effective radius r_i r_j / (r_i + r_j). For a bead against a
// wall the wall is a partner of infinite mass and radius (reduced mass m_i, effective radius r_i)
// whose velocity at the contact point the loop subtracts (force_loop.hpp).
#pragma once

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

struct ContactInput {
    Vec3 normal;            // unit, from the partner to the particle
    double overlap;         // m, > 0
    Vec3 velocity;          // m/s, particle surface minus partner surface at the contact point
    Vec3 rolling_velocity;  // rad/s, w_i - w_j (w_i - w_wall): the relative angular velocity
    double reduced_mass;    // kg
    double radius;          // m, effective radius R* (r_i for a wall)
};

// The force on the particle (its partner feels the opposite) and the rolling torque on it (the
// partner feels the opposite); the loop adds the torque of the force about each centre.
struct ContactForce {
    Vec3 force = Vec3::Zero();
    Vec3 rolling_torque = Vec3::Zero();
};

}  // namespace peptkit::sim
