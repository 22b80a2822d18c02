// How well located positions follow several known tracers at once: the score of a
// reconstruction that labels its locations by tracer (PEPT-ML: a `label` column) against the
// truth of a simulation of several tracers (`sim-tracer score LOCATIONS A.csv B.csv`).
//
// Locations and track in one frame (mm, ms); a location outside the track's span, or with a
// coordinate that is not finite, is skipped. p_k(t) is tracer k's position at time t (linear
// between samples, track.hpp), d_k = |l - p_k(t_l)|.
//
// - Nearest tracer of a location: the k of the least d_k (ties: the lower k).
// - Between tracers: a location whose least d_k exceeds between_mm (default 5 mm), i.e. near
//   no tracer: a ghost of two tracers' LORs mixed, or noise.
// - Labels: a label L >= 0 is matched to the tracer nearest to most of its locations (ties:
//   the lower k). Several labels may match one tracer (a tracer cut in parts); a tracer that
//   no label matches has no locations. Negative labels (-1) are noise and match no tracer.
//   Without a label column (labels_from_nearest), each location takes its nearest tracer as
//   its label: the score of the positions alone, identity left aside.
// - Per tracer k, over the locations of its labels: their number; rms = sqrt(mean d_k^2) and
//   per axis sqrt(mean (x - x_k)^2) (likewise y, z); how many are between tracers.
// - Coverage of tracer k: the track's span cut into bins of bin_ms (default 10 ms) from its
//   first sample (the last bin may be shorter); the fraction of the bins holding a location of
//   k's labels within between_mm of tracer k.
// - Label switches of tracer k: the locations whose nearest tracer is k and that lie within
//   between_mm of it, noise left out, taken in time order; the number of consecutive pairs
//   whose labels differ. A reconstruction that keeps each tracer's identity has none; two
//   tracers whose labels swap once, at a crossing, give one each.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "peptkit/core/location_block.hpp"
#include "peptkit/core/track.hpp"

namespace peptkit::studies {

struct MultiTrackScoreOptions {
    double between_mm = 5.0;
    double bin_ms = 10.0;
    bool labels_from_nearest = false;  // the file has no labels: each takes its nearest tracer
    // Throws ParameterError unless both lengths are > 0 and finite.
    void validate() const;
};

struct TracerScore {
    std::vector<std::int32_t> labels;  // the labels matched to this tracer, ascending
    std::size_t locations = 0;         // of those labels, within the track's span
    double coverage = 0.0;             // fraction of bins with a location of them near it
    double rms = std::numeric_limits<double>::quiet_NaN();  // mm; NaN without locations
    double rms_axis[3] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN()};
    std::size_t switches = 0;
    std::size_t between = 0;  // of its locations, those near no tracer
};

struct MultiTrackScore {
    std::vector<TracerScore> tracers;                       // one per tracer of the track
    std::size_t compared = 0;                               // locations within the track's span
    std::size_t skipped = 0;                                // outside it, or not finite
    std::size_t noise = 0;                                  // compared, with a negative label
    std::size_t between = 0;                                // compared, near no tracer (any label)
    std::size_t switches = 0;                               // over all tracers
    std::size_t labels = 0;                                 // labels matched to a tracer
    double rms = std::numeric_limits<double>::quiet_NaN();  // every matched location, mm
};

// Throws ParameterError for bad options or a track without tracers.
MultiTrackScore multi_track_score(const core::LocationBlock& locations,
                                  const core::TrackSamples& track,
                                  const MultiTrackScoreOptions& options = {});

}  // namespace peptkit::studies
