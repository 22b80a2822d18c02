// How far located positions lie from a known track: the comparison of a reconstruction with
// its synthetic truth (sim-tracer score, the accuracy study, the end-to-end tests).
#pragma once

#include <cstddef>
#include <vector>

#include "peptkit/core/location_block.hpp"
#include "peptkit/core/track.hpp"

namespace peptkit::studies {

// How far located positions lie from a known track (both in the same frame).
struct TrackError {
    std::size_t compared = 0;  // locations within the track's time span
    std::size_t skipped = 0;   // locations outside it, or with non-finite coordinates
    double rms = 0.0;          // root mean square 3D distance (mm)
    double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
    double bias[3] = {0.0, 0.0, 0.0};      // mean of location - track per axis (mm)
    double rms_axis[3] = {0.0, 0.0, 0.0};  // root mean square of location - track per axis (mm)
};

// Compares each location with the track's position of tracer k at the location's time.
TrackError track_error(const core::LocationBlock& locations, const core::TrackSamples& track,
                       std::size_t k = 0);

}  // namespace peptkit::studies
