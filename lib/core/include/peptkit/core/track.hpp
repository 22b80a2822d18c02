// Tracer tracks: where one or more tracers were at which time (the input of the scanner model,
// the output of the DEM).
//
// A track is a sequence of samples: time t (ms, non-decreasing) and, per tracer, a position
// (mm). Between samples a tracer moves linearly in time. Files of tracks (CSV t,x,y,z or H5MD)
// are read by track_reader.hpp.
#pragma once

#include <cstddef>
#include <vector>

namespace peptkit::core {

// Samples of a track, structure of arrays: tracer k at sample i is (x, y, z)[i * tracers + k].
struct TrackSamples {
    std::size_t tracers = 1;
    std::vector<double> t;
    std::vector<double> x, y, z;

    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
    void clear();
    // Appends one sample of a one-tracer track.
    void push_back(double t_, double x_, double y_, double z_);
    // Removes the first n samples.
    void erase_front(std::size_t n);
};

// Position of tracer k at time t, interpolated linearly; clamped to the first or last sample
// outside the track's span. `hint` speeds up increasing queries (start with 0).
void track_position_at(const TrackSamples& track, std::size_t k, double t, std::size_t& hint,
                       double& x, double& y, double& z);

}  // namespace peptkit::core
