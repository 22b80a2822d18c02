// Trajectory separation that keeps tracers apart where they cross: locations come in frames
// (the clusters PEPT-ML found in one sample or one window: each a different tracer), and each
// location joins the track whose predicted position it is nearest to.
//
// A track's prediction at time t is the least-squares straight line (position against time)
// through its locations of the last fit_time ms, evaluated at t: the line, not the last
// location, so that a location taken wrongly where two tracers meet moves the prediction by a
// fraction only; its slope only when those locations span at least half of fit_time (else
// their mean position), since the slope of a few locations close in time is noise. In each frame,
// the pairs (location, track) whose prediction lies nearer than cut_distance are taken nearest
// first, each location and each track at most once (so two locations of one frame never join one
// track); a location left over starts a track. Tracks not seen for max_time_interval end. Where two
// tracers cross, their locations meet and part again along their velocities, so each keeps its
// label, which pept's Segregate (segregate.hpp), joining locations by distance alone, cannot do:
// the two tracks become one. Tracks of fewer than min_trajectory_size locations are labelled -1;
// the others 0, 1, ... in the order of their first location.
//
// This is the multiple-target tracking of a nearest-neighbour filter with a constant-velocity
// model (Bar-Shalom & Fortmann, "Tracking and Data Association", Academic Press 1988, ch. 6),
// with the velocity from a sliding line fit instead of a Kalman gain.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include "peptkit/core/location_block.hpp"
#include "peptkit/locate/segregate.hpp"

namespace peptkit::locate {

struct TrackLinkingOptions {
    double cut_distance = 10.0;  // mm: the farthest a location may lie from a prediction
    double max_time_interval = std::numeric_limits<double>::infinity();  // ms: a track ends
    double fit_time = 20.0;               // ms of a track's latest locations in its fit
    std::size_t min_trajectory_size = 5;  // shorter tracks: -1

    // Throws ParameterError: cut_distance > 0, max_time_interval > 0, fit_time > 0.
    void validate() const;
};

// Sets locations.label. Frame f holds the locations [frame_starts[f], frame_starts[f + 1])
// (the last up to the end); the frames in time order (a location's own time may lie a little
// before the previous frame's: predictions use it as it is). Empty frame_starts: each location
// a frame of its own (the locations must then be in time order: InputError otherwise).
SegregateSummary link_tracks(core::LocationBlock& locations,
                             std::span<const std::size_t> frame_starts,
                             const TrackLinkingOptions& options);

}  // namespace peptkit::locate
