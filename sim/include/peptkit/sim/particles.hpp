// The particles of a DEM run, as structure-of-arrays: one contiguous column per field.
//
// Vector fields are 3 x N Eigen matrices (column i is particle i), so a loop over one field
// touches one array and `position.col(i)` is a Vector3d view. SI units throughout the DEM: m,
// m/s, rad/s, N, N m, kg. Particles are solid spheres: moment of inertia I = 2/5 m r^2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace peptkit::sim {

using Vec3 = Eigen::Vector3d;

struct Particles {
    Eigen::Matrix3Xd position, velocity, angular_velocity, force, torque;
    Eigen::VectorXd radius, mass, inv_mass, inv_inertia;
    std::vector<std::int32_t> species;

    std::size_t size() const { return static_cast<std::size_t>(radius.size()); }
    // Every field, once, for whatever handles them all (resize, checkpoints): f(name, field) for
    // each, with P = Particles or const Particles.
    template <class P, class F>
    static void for_each_field(P& p, F&& f) {
        f("position", p.position);
        f("velocity", p.velocity);
        f("angular_velocity", p.angular_velocity);
        f("force", p.force);
        f("torque", p.torque);
        f("radius", p.radius);
        f("mass", p.mass);
        f("inv_mass", p.inv_mass);
        f("inv_inertia", p.inv_inertia);
        f("species", p.species);
    }
    // n particles, every field zero.
    void resize(std::size_t n);
    // Sets the radius of particle i and its mass, 1/m and 1/I from the density (kg/m^3).
    void set_sphere(std::size_t i, double radius_m, double density);
};

}  // namespace peptkit::sim
