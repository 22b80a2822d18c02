#include "peptkit/sim/particles.hpp"

#include <numbers>
#include <type_traits>

namespace peptkit::sim {

void Particles::resize(std::size_t n) {
    const auto c = static_cast<Eigen::Index>(n);
    for_each_field(*this, [&](const char*, auto& field) {
        using Field = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<Field, Eigen::Matrix3Xd>) {
            field.setZero(3, c);
        } else if constexpr (std::is_same_v<Field, Eigen::VectorXd>) {
            field.setZero(c);
        } else {
            field.assign(n, 0);
        }
    });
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
