// Trajectory separation: locations of several tracers grouped into one track per tracer by
// their proximity in space and time, as the `pept` library's Segregate does (pept.tracking.
// Segregate; Nicusan & Windows-Yule, Rev. Sci. Instrum. 91 (2020) 013329).
//
// The locations are taken in time order. Each is joined to the next `window` locations by an
// edge weighted by their distance in space (mm), or by +infinity when their times differ by more
// than max_time_interval. pept builds the minimum spanning tree of this graph and cuts the edges
// of at least cut_distance; the pieces are the tracks. Cutting a minimum spanning tree at a
// weight leaves the same connected pieces as keeping the graph's edges lighter than that weight,
// so the tracks here are the connected components of the edges shorter than cut_distance (found
// with a union-find, O(n window)); the same partition as pept's, without building the tree.
// Tracks of fewer than min_trajectory_size locations are labelled -1. The others are numbered
// 0, 1, ... in the order of their first location in time (pept numbers them in the order of its
// union-find's roots, which says nothing to a user).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "peptkit/core/location_block.hpp"

namespace peptkit::locate {

struct SegregateOptions {
    std::size_t window = 20;     // each location is joined to this many after it
    double cut_distance = 10.0;  // mm
    std::size_t min_trajectory_size = 5;
    double max_time_interval = std::numeric_limits<double>::infinity();  // ms

    // Throws ParameterError: window >= 1, cut_distance > 0, max_time_interval > 0.
    void validate() const;
};

struct SegregateSummary {
    std::size_t tracks = 0;      // labelled tracks
    std::size_t unlabelled = 0;  // locations in tracks too short (label -1)
};

// Sets locations.label (the locations must be in time order: InputError otherwise).
SegregateSummary segregate(core::LocationBlock& locations, const SegregateOptions& options);

// Sorts the locations by time, stably (the order segregate() needs).
void sort_by_time(core::LocationBlock& locations);

}  // namespace peptkit::locate
