// From a tracer's locations (pept-locate's output, in time order) to tracer paths: the filters
// users need before binning.
//
// 1. A location whose `error` (mm, the Birmingham method's spatial error) exceeds max_error is
//    dropped (counted); the path goes on over it (the gap test below sees the gap it leaves).
// 2. Where the time between two kept locations exceeds max_gap (ms) the path is split: the
//    tracer is not taken to have moved in a straight line across the gap (counted).
// 3. A path needs at least min_points locations (>= 2: one segment); shorter ones are dropped,
//    their locations counted.
// Without max_error / max_gap nothing is dropped or split for that reason. Locations arrive in
// blocks (the streaming reader's chunks); a path continues from one block into the next.
// Given to a sink that asks for pieces (path_piece.hpp), a path is handed on in pieces as it
// grows, once it holds min_points locations, so that only about one piece of it is held; the
// pieces are those of the whole path (the same samples, path by path in the same order).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "peptkit/core/location_block.hpp"
#include "peptkit/fields/path_piece.hpp"
#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

struct PathFilterOptions {
    std::optional<double> max_error;  // mm; > 0
    std::optional<double> max_gap;    // ms; > 0
    std::size_t min_points = 2;       // >= 2
    // Throws ParameterError naming the parameter (max error, max gap, min_points).
    void validate() const;
};

struct PathFilterReport {
    std::size_t locations = 0;      // read
    std::size_t dropped_error = 0;  // over max_error
    std::size_t splits = 0;         // gaps over max_gap
    std::size_t dropped_short = 0;  // locations in paths shorter than min_points
    std::size_t short_paths = 0;    // such paths
    std::size_t paths = 0;          // paths kept
    std::size_t kept = 0;           // locations in them
    PathFilterReport& operator+=(const PathFilterReport& o);
};

class PathSplitter {
  public:
    // Every path made gets `species`. Validates the options.
    PathSplitter(const PathFilterOptions& options, std::size_t species);
    // Takes the locations of `block` (times not before the previous block's); appends the paths
    // that are complete to `out`.
    void add(const core::LocationBlock& block, std::vector<TracerPath>& out);
    // Ends the last path (appended to `out` if long enough).
    void finish(std::vector<TracerPath>& out);
    // The same, handing paths to `sink`: whole, or in its pieces (cut as the path grows). One
    // splitter feeds one sink.
    void add(const core::LocationBlock& block, PathSink& sink);
    void finish(PathSink& sink);
    // A hint: about `locations` more will be added (a reader that knows its length). A path
    // started then reserves room for all of them, so that one long path is not copied as its
    // columns grow; a path that used much less of it gives the rest back when it closes.
    void expect(std::size_t locations) { expected_ = locations; }
    const PathFilterReport& report() const { return report_; }

  private:
    void close_path(PathSink& sink);
    void cut_pieces(PathSink& sink);

    PathFilterOptions options_;
    std::size_t species_;
    TracerPath current_;    // the path's samples from `base_` on
    std::size_t base_ = 0;  // the path's index of current_'s sample 0
    std::size_t next_ = 0;  // the first segment of the next piece (0: none cut yet)
    PathFilterReport report_;
    std::size_t expected_ = 0;  // locations still to come (the hint), 0 when unknown
};

// All of `locations` at once.
std::vector<TracerPath> split_into_paths(const core::LocationBlock& locations, std::size_t species,
                                         const PathFilterOptions& options,
                                         PathFilterReport* report = nullptr);

// Splits a path at the gaps over max_gap and drops pieces shorter than min_points (for
// tracks that carry no error: simulated tracers, LIGGGHTS particles). Velocities, when the path
// has them, follow their positions.
std::vector<TracerPath> split_at_gaps(const TracerPath& path, const PathFilterOptions& options,
                                      PathFilterReport* report = nullptr);

}  // namespace peptkit::fields
