// Synthetic LORs with known truth, for tests: lines through a point with a given blur, plus
// random coincidences, between two parallel planes.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "peptkit/core/lor_block.hpp"

namespace peptkit::testing {

struct PlatesGeometry {
    double z1 = -300.0, z2 = 300.0;  // plane positions (mm)
    double half_x = 250.0, half_y = 250.0;
};

// Appends n LORs from `source`: each passes through source + N(0, blur) per axis, with an
// isotropic direction restricted to those crossing both planes; a fraction `randoms` are
// replaced by lines between uniform points on the two planes. Times advance by dt.
inline void add_source_lors(core::LorBlock& out, const Eigen::Vector3d& source, std::size_t n,
                            double blur, double randoms, std::mt19937_64& rng, double t0 = 0.0,
                            double dt = 0.02, PlatesGeometry g = {}) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        double t = t0 + dt * static_cast<double>(i);
        if (uni(rng) < randoms) {
            out.push_back(t, g.half_x * (2 * uni(rng) - 1), g.half_y * (2 * uni(rng) - 1), g.z1,
                          g.half_x * (2 * uni(rng) - 1), g.half_y * (2 * uni(rng) - 1), g.z2);
            continue;
        }
        Eigen::Vector3d p = source + blur * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
        Eigen::Vector3d u;
        do {
            u = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
        } while (std::abs(u.z()) < 0.4);
        Eigen::Vector3d a = p + u * ((g.z1 - p.z()) / u.z());
        Eigen::Vector3d b = p + u * ((g.z2 - p.z()) / u.z());
        out.push_back(t, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    }
}

}  // namespace peptkit::testing
