// Filling a drum with its particles before settling (scenario keys particles.*).
//
// The particles go on a cubic lattice inside the drum, so none overlaps another or a wall
// whatever the drum's shape (analytic or a mesh): a site is kept where a sphere of half the
// spacing fits (no wall contact, centre inside). The spacing is 1.02 times the largest diameter
// when the drum has enough such sites; otherwise it shrinks until it has (down to half), the
// particles start at the same fraction of their size and grow to it while the bed settles
// (dem.hpp, grow_radii). Sites are drawn at random (seeded), then the species at random over
// them, each particle's diameter uniform in d (1 +- spread), and a jitter within the free space
// of its site; particles are numbered in the lattice's order (z, then y, then x), which keeps
// neighbours close in memory. Each species' tracers are a seeded random sample of its
// particles (anywhere in the bed).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim {

struct BedFilling {
    Particles particles;                // at their starting size (masses of the final size)
    Eigen::VectorXd final_radius;       // m
    double start_scale = 1.0;           // starting size / final size
    std::vector<std::int64_t> tracers;  // particle indices, by species then index
};

// `fits(c, r)`: whether a sphere of radius r at c (drum frame, m) lies inside the drum without
// touching a wall. `period` > 0: the drum is periodic along z over [0, period).
// Throws ParameterError if the particles cannot be placed even at half their size.
BedFilling fill_bed(const Scenario& s, const std::vector<std::int64_t>& counts,
                    const Vec3& bounds_min, const Vec3& bounds_max, double period,
                    const std::function<bool(const Vec3&, double)>& fits);

}  // namespace peptkit::sim
