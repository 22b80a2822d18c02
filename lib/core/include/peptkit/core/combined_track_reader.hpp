// Several track files read as one track of several tracers: what a camera records when the
// tracers of all the files move in its field of view at once (`sim-tracer lors A.csv B.csv`,
// `sim-tracer score LOCATIONS A.csv B.csv`).
//
// The tracers come in file order: the first file's tracers are 0, 1, ..., then the second
// file's, and so on (a CSV track is one tracer; an H5MD file adds all of its tracers).
//
// Time. A track's samples share one time column (track.hpp), but files tracked apart rarely
// do. The combined samples are taken at the union of the files' sample times (equal times
// merged), and a file without a sample at such a time gets its position there by linear
// interpolation between its samples before and after:
//
//     p(t) = p(t_a) + (t - t_a) / (t_b - t_a) (p(t_b) - p(t_a)),   t_a < t < t_b.
//
// A track moves linearly between its samples (track.hpp), and the union holds every sample of
// every file, so each tracer's path is kept exactly (up to rounding in the formula); files with
// the same time column are passed on unchanged. The combined track covers only the span common
// to all the files, from the latest first sample to the earliest last one (no file is held
// still or extrapolated outside its own span); samples outside it are dropped (trimmed() says
// whether any were). Files whose spans do not overlap are refused with an InputError naming
// both. Memory stays bounded: each file is read in blocks as the union advances.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "peptkit/core/track_reader.hpp"

namespace peptkit::core {

class CombinedTrackReader final : public TrackReader {
  public:
    // Throws ParameterError for no parts (or a null one), InputError for a part without
    // tracers.
    explicit CombinedTrackReader(std::vector<std::unique_ptr<TrackReader>> parts);
    ~CombinedTrackReader() override;

    std::size_t tracers() const override { return tracers_; }
    // Throws InputError for a file without samples and for files whose spans do not overlap;
    // the parts' own errors (bad rows, times going backwards) pass through.
    std::size_t read(TrackSamples& out, std::size_t max_samples) override;
    // The parts' sums (total 0 when a part's total is unknown).
    std::uint64_t done() const override;
    std::uint64_t total() const override;
    // "A.csv + B.csv".
    const std::string& name() const override { return name_; }

    std::size_t parts() const { return parts_.size(); }
    // The first tracer of part i (the tracers of part i follow it).
    std::size_t first_tracer(std::size_t i) const;
    // Once read to the end: whether samples of some file lay outside the common span (and were
    // dropped), and the span written (ms; NaN before the first sample).
    bool trimmed() const { return trimmed_; }
    double begin_ms() const { return begin_ms_; }
    double end_ms() const { return end_ms_; }

  private:
    struct Part;
    bool refill(Part& p, std::size_t block);
    [[noreturn]] void refuse_disjoint(const Part& ended, const Part& later) const;

    std::vector<std::unique_ptr<Part>> parts_;
    std::size_t tracers_ = 0;
    std::string name_;
    bool finished_ = false;
    bool trimmed_ = false;
    std::uint64_t written_ = 0;
    double begin_ms_, end_ms_;
};

// The files in order, each opened by open_track_reader with default options (every tracer of
// an H5MD file). Throws InputError for a LIGGGHTS dump (its particle must be chosen, which is
// done for a single file only: open_track_reader) and the readers' own errors.
std::unique_ptr<CombinedTrackReader> open_combined_track_reader(
    const std::vector<std::string>& paths);

}  // namespace peptkit::core
