#include "peptkit/sim/particles.hpp"

#include <numbers>

namespace peptkit::sim {

void Particles::resize(std::size_t n) {
    const auto c = static_cast<Eigen::Index>(n);
    for (Eigen::Matrix3Xd* m : {&position, &velocity, &angular_velocity, &force, &torque}) {
        m->setZero(3, c);
    }
    for (Eigen::VectorXd* v : {&radius, &mass, &inv_mass, &inv_inertia}) v->setZero(c);
    species.assign(n, 0);
}

void Particles::set_sphere(std::size_t i, double radius_m, double density) {
    const auto k = static_cast<Eigen::Index>(i);
    const double m = density * 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m;
    radius[k] = radius_m;
    mass[k] = m;
    inv_mass[k] = 1.0 / m;
    inv_inertia[k] = 1.0 / (0.4 * m * radius_m * radius_m);
}

}  // namespace peptkit::sim
