// One frame of all the particles of a simulated bed, structure of arrays: what a snapshot
// source yields (snapshot_source.hpp) and what the solid-volume sums take (snapshot_sums.hpp),
// the same type on both sides, so a frame goes from the file to the sums without a copy.
#pragma once

#include <cstddef>
#include <vector>

namespace peptkit::fields {

struct ParticleFrame {
    double t = 0.0;                    // ms
    std::vector<double> x, y, z;       // mm (drum frame, after the source's transform)
    std::vector<double> diameter;      // mm
    std::vector<std::size_t> species;  // index into the source's (and the sums') species
    std::vector<double> vx, vy, vz;    // mm/ms; empty when the frame has no velocities

    std::size_t size() const { return x.size(); }
    bool has_velocity() const { return !vx.empty(); }
    void clear() {
        t = 0.0;
        for (auto* c : {&x, &y, &z, &diameter, &vx, &vy, &vz}) c->clear();
        species.clear();
    }
};

}  // namespace peptkit::fields
