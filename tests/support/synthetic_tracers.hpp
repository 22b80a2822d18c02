// Synthetic recordings of several tracers with known truth, for tests: each LOR comes from one
// tracer (chosen at random, equally often) at its position at the LOR's time, blurred, with an
// isotropic direction between two parallel planes; a fraction are random coincidences.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "peptkit/core/lor_block.hpp"
#include "synthetic_lors.hpp"

namespace peptkit::testing {

// A tracer's position (mm) at time t (ms).
using TracerMotion = std::function<Eigen::Vector3d(double t)>;

struct SyntheticRecording {
    core::LorBlock lors;
    std::vector<int> tracer;  // per LOR: the tracer, or -1 for a random coincidence
};

// n LORs, dt ms apart, from the tracers; the plates of the ADAC Forte at 712 mm by default.
inline SyntheticRecording record_tracers(const std::vector<TracerMotion>& tracers, std::size_t n,
                                         double dt, double blur, double randoms, std::uint64_t seed,
                                         PlatesGeometry g = {0.0, 712.0, 300.0, 250.0}) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::uniform_int_distribution<int> which(0, static_cast<int>(tracers.size()) - 1);
    SyntheticRecording r;
    r.lors.reserve(n);
    r.tracer.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = dt * static_cast<double>(i);
        if (uni(rng) < randoms) {
            r.lors.push_back(t, g.half_x * (2 * uni(rng) - 1) + g.half_x,
                             g.half_y * (2 * uni(rng) - 1) + g.half_y, g.z1,
                             g.half_x * (2 * uni(rng) - 1) + g.half_x,
                             g.half_y * (2 * uni(rng) - 1) + g.half_y, g.z2);
            r.tracer.push_back(-1);
            continue;
        }
        const int k = which(rng);
        const Eigen::Vector3d p = tracers[static_cast<std::size_t>(k)](t) +
                                  blur * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
        Eigen::Vector3d u;
        do {
            u = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
        } while (std::abs(u.z()) < 0.5);
        const Eigen::Vector3d a = p + u * ((g.z1 - p.z()) / u.z());
        const Eigen::Vector3d b = p + u * ((g.z2 - p.z()) / u.z());
        r.lors.push_back(t, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
        r.tracer.push_back(k);
    }
    return r;
}

// A tracer standing still, or moving at a constant velocity (mm/ms) from p0.
inline TracerMotion still(Eigen::Vector3d p) {
    return [p](double) { return p; };
}
inline TracerMotion moving(Eigen::Vector3d p0, Eigen::Vector3d v) {
    return [p0, v](double t) { return Eigen::Vector3d(p0 + v * t); };
}

}  // namespace peptkit::testing
