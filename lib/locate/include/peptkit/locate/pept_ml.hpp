// PEPT-ML: locating several tracers at once (Nicusan & Windows-Yule, "Positron emission particle
// tracking using machine learning", Rev. Sci. Instrum. 91 (2020) 013329), in the two passes of
// the `pept` library's recipe:
//
// 1. For each sample of LORs: its cutpoints (cutpoints.hpp), clustered with HDBSCAN
//    (hdbscan.hpp); each cluster's centroid is a location: t, x, y, z the means of its
//    cutpoints, error the population standard deviation of the cutpoints' distances from the
//    centroid (as pept's Centroids(error=True)), cluster_size their number.
// 2. Optionally, windows of `second.window` first-pass locations (in sample order), sliding by
//    `second.window - second.overlap`, clustered again with HDBSCAN; each cluster's centroid
//    (the means of every column, error included, as pept) is a location, cluster_size the
//    first-pass locations in it.
// Then the locations are separated into tracks, by their predicted motion (track_linking.hpp:
// tracers that cross keep their labels; the default) or as pept's Segregate does
// (segregate.hpp), and sorted by time. The locations of one sample (or one window) are a frame:
// the tracers seen at one time, numbered 0, 1, ... in the frame (so a frame starts at each 0).
//
// The clustering sizes follow pept's rule of thumb: a tracer's cluster holds at least
// true_fraction / max_tracers of the points clustered, so min_cluster_size = max(2,
// floor(true_fraction * n / max_tracers)) for n points, and min_samples the same unless given.
// pept finds a single cluster by adding an artificial cluster of random points to every sample;
// here a sample clustered into nothing is clustered again with allow_single_cluster
// (SingleCluster::when_none; the `hdbscan` package's allow_single_cluster = "auto" of pept's
// first versions), which is deterministic. At most max_tracers clusters (the largest) are kept
// per sample or window.
#pragma once

#include <atomic>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "peptkit/core/location_block.hpp"
#include "peptkit/core/lor_block.hpp"
#include "peptkit/locate/cutpoints.hpp"
#include "peptkit/locate/hdbscan.hpp"
#include "peptkit/locate/sample_stage.hpp"
#include "peptkit/locate/segregate.hpp"
#include "peptkit/locate/track_linking.hpp"

namespace peptkit::locate {

enum class SingleCluster { never, always, when_none };

enum class Separation { none, velocity, segregate };

// One HDBSCAN pass: how its sizes follow from the number of points.
struct ClusterPassOptions {
    double true_fraction = 0.15;
    std::optional<std::size_t> min_cluster_size;  // none: from true_fraction
    std::optional<std::size_t> min_samples;       // none: = min_cluster_size
    SingleCluster single = SingleCluster::when_none;

    // The HDBSCAN options for n points and at most `max_tracers` tracers.
    HdbscanOptions for_points(std::size_t n, std::size_t max_tracers) const;
    void validate(const char* pass) const;
};

struct SecondPassOptions {
    bool enabled = true;
    std::size_t window = 0;   // first-pass locations per window; 0: 30 x max_tracers
    std::size_t overlap = 0;  // 0 with window 0: window - 1
    ClusterPassOptions cluster{0.6, {}, {}, SingleCluster::when_none};
};

struct PeptMlOptions {
    std::size_t max_tracers = 1;
    std::size_t sample_size = 0;  // LORs per sample; 0: 200 x max_tracers
    std::size_t overlap = 0;      // 0 with sample_size 0: 150 x max_tracers
    CutpointOptions cutpoints;
    ClusterPassOptions first;
    SecondPassOptions second;
    Separation separation = Separation::velocity;
    TrackLinkingOptions linking;
    SegregateOptions segregate = auto_window();  // window 0: 20 x max_tracers
    // Polled within each sample's cutpoints and clustering (cutpoints.hpp, hdbscan.hpp), so
    // that a sample of seconds stops within a fraction of one: the passes then throw
    // Interrupted. Not owned; none: not polled.
    const std::atomic<bool>* stop = nullptr;

    static SegregateOptions auto_window() {
        SegregateOptions s;
        s.window = 0;
        return s;
    }

    // The options with every 0 default filled in from max_tracers.
    PeptMlOptions resolved() const;
    // Throws ParameterError (after resolved()): among others a sample of at most
    // max_sample_size LORs, Birmingham's bound (a sample's cutpoints grow as its square).
    void validate() const;
    static constexpr std::size_t max_sample_size = 1'000'000;
    std::size_t step() const { return sample_size - overlap; }
};

// Scratch memory for one thread (cutpoints and clustering). Movable, not copyable.
class PeptMlWorkspace {
  public:
    PeptMlWorkspace();
    ~PeptMlWorkspace();
    PeptMlWorkspace(PeptMlWorkspace&&) noexcept;
    PeptMlWorkspace& operator=(PeptMlWorkspace&&) noexcept;

    // The first pass over one sample: appends its centroids (label = the cluster's number in
    // the sample), in the order of their times. Returns the number of cutpoints.
    std::size_t locate(const core::LorView& sample, const PeptMlOptions& resolved,
                       core::LocationBlock& out);

  private:
    struct Scratch;
    std::unique_ptr<Scratch> scratch_;
};

// The first pass as a stage over samples of LORs (sample_stage.hpp): a sample's centroids
// (PeptMlWorkspace::locate); a sample in which no tracer is found is counted as skipped.
struct PeptMlFirstPass {
    using Input = core::LorView;
    using Workspace = PeptMlWorkspace;
    using Output = core::LocationBlock;
    static constexpr std::size_t max_grain = 4;

    const PeptMlOptions* resolved = nullptr;  // not owned

    SampleSplit split() const { return {resolved->sample_size, resolved->step()}; }
    void run(Workspace& workspace, const core::LorView& sample, core::LocationBlock& found) const {
        workspace.locate(sample, *resolved, found);
    }
    std::size_t append(const core::LocationBlock& found, core::LocationBlock& out) const {
        out.append(found);
        return found.size();
    }
};

// A window of first-pass locations, the second pass's input (read-only: a LocationBlock's
// t, x, y, z and error).
struct LocationWindow {
    const double *t = nullptr, *x = nullptr, *y = nullptr, *z = nullptr, *error = nullptr;
    std::size_t size = 0;

    static LocationWindow of(const core::LocationBlock& l) {
        return {l.t.data(), l.x.data(), l.y.data(), l.z.data(), l.error.data(), l.size()};
    }
    LocationWindow sub(std::size_t first, std::size_t count) const {
        return {t + first, x + first, y + first, z + first, error + first, count};
    }
};

// The second pass as a stage over windows of first-pass locations (in sample order): one
// location per cluster of a window.
struct PeptMlSecondPass {
    using Input = LocationWindow;
    struct Workspace {
        HdbscanWorkspace clustering;
        HdbscanResult result;
    };
    using Output = std::vector<core::Location>;
    static constexpr std::size_t max_grain = 16;

    const PeptMlOptions* resolved = nullptr;  // not owned

    SampleSplit split() const {
        return {resolved->second.window, resolved->second.window - resolved->second.overlap};
    }
    void run(Workspace& workspace, const LocationWindow& window,
             std::vector<core::Location>& found) const;
    std::size_t append(const std::vector<core::Location>& found, core::LocationBlock& out) const {
        for (const core::Location& l : found) out.push_back(l);
        return found.size();
    }
};

// The first pass over every complete sample of `lors` (sample k covers [k step, k step +
// sample_size)), in parallel with OpenMP (run_samples), appended in sample order. Returns the
// number of samples in which no tracer was found.
std::size_t pept_ml_first_pass(const core::LorView& lors, const PeptMlOptions& resolved,
                               core::LocationBlock& out);

// The second pass over first-pass locations (in sample order): one location per cluster per
// window, in window order.
core::LocationBlock pept_ml_second_pass(const core::LocationBlock& first,
                                        const PeptMlOptions& resolved);

// Where the frames of a pass's output start: at each location numbered 0.
std::vector<std::size_t> frame_starts(const core::LocationBlock& pass_output);

// The separation chosen, in place; then the locations are sorted by time.
SegregateSummary separate_tracks(core::LocationBlock& pass_output, const PeptMlOptions& resolved);

}  // namespace peptkit::locate
