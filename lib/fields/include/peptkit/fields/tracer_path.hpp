// One tracer's path as pept-fields uses it: a run of positions without gaps, with the
// velocity at each (from the velocity fit, velocity_fit.hpp, or from the simulation), and the
// species it belongs to.
//
// Times in ms, positions in mm, velocities in mm/ms, in the drum frame (after the rigid
// transform, frame_transform.hpp). Between samples the tracer is taken to move in a straight
// line at constant speed: the time between samples i and i + 1 is spread over the cells that
// segment crosses (traversal.hpp).
#pragma once

#include <cstddef>
#include <vector>

namespace peptkit::fields {

struct TracerPath {
    std::size_t species = 0;  // index into the run's species list
    std::vector<double> t;    // ms, increasing
    std::vector<double> x, y, z;
    std::vector<double> vx, vy, vz;  // empty until velocities are known

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    bool has_velocity() const { return vx.size() == t.size() && !t.empty(); }
};

}  // namespace peptkit::fields
