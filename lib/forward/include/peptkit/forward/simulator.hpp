// The streaming driver of the scanner model: a track in, a synthetic LOR file (with its truth)
// out.
//
// Time is cut into chunks of fixed length (20 ms by default) counted from the track's first
// sample; chunk k is simulated from its own random streams (seed, term, k) by the scanner's
// event loop, so the result depends on the seed and the chunk length only, never on the number
// of threads or on how chunks are batched. The count rates of a chunk (count_rates.hpp: the
// singles, dead time and randoms) are evaluated at the tracers' positions at the chunk's mid
// time (a tracer moving 1 m/s goes 20 mm in a chunk, over which the singles efficiencies
// change by a few per cent at most near the centre; shorter chunks follow faster changes). The
// track is read in pieces and the placement applied as it arrives; a batch of chunks (8 per thread)
// is simulated in parallel (OpenMP) and written in order, then the samples no longer needed are
// dropped: memory stays bounded whatever the track's length. LORs come out in time order.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/core/track_reader.hpp"
#include "peptkit/forward/forward_writer.hpp"
#include "peptkit/forward/placement.hpp"
#include "peptkit/forward/scanner.hpp"

namespace peptkit::forward {

struct SimulationOptions {
    double activity_mbq = 10.0;  // per tracer
    // One activity per tracer (MBq), in place of activity_mbq for each; empty: activity_mbq for
    // every tracer. Needs as many values as the track has tracers.
    std::vector<double> tracer_activity_mbq;
    std::uint64_t seed = 1;
    double chunk_ms = 20.0;             // changes the random numbers, like the seed
    std::optional<double> duration_ms;  // simulate at most this long from the first sample
    // Without a duration, a track longer than this (24 h) is refused rather than simulated until
    // the disk fills (a time in seconds read as ms, a corrupt time); a longer duration is refused
    // by validate().
    double max_span_ms = 24 * 3.6e6;
    Placement placement;
    std::size_t batch_chunks = 0;        // chunks per parallel batch (0: 8 per thread)
    std::size_t read_samples = 1 << 16;  // track samples per read

    // Throws ParameterError for a non-positive activity, chunk length or duration.
    void validate() const;
    // The activity of every tracer together, for `tracers` tracers (MBq): activity_mbq times
    // the count, or the sum of tracer_activity_mbq (their product when they are all equal).
    double total_activity_mbq(std::size_t tracers) const;
};

// The activity of each of `tracers` tracers under these options (MBq). Throws ParameterError
// when tracer_activity_mbq does not hold one value per tracer.
std::vector<double> tracer_activities(const SimulationOptions& options, std::size_t tracers);

// The decay rates of `tracers` tracers under these options, all at the centre of the field of
// view (Scanner::emission_rates; the simulation evaluates them per chunk at the tracers'
// positions). Throws ParameterError as tracer_activities does, or when the total activity is
// beyond max_activity_mbq.
EmissionRates emission_rates(const Scanner& scanner, const SimulationOptions& options,
                             std::size_t tracers);

struct SimulationProgress {
    std::uint64_t done = 0, total = 0;  // of the track input (bytes or rows; total 0: unknown)
    double t_ms = 0.0;                  // simulated up to this time
    std::uint64_t lors = 0;
};

struct SimulationSummary {
    std::uint64_t lors = 0;
    std::uint64_t by_kind[3] = {0, 0, 0};  // LorKind
    std::uint64_t candidates = 0;
    std::uint64_t chunks = 0;
    std::uint64_t samples = 0;          // track samples read
    std::uint64_t samples_outside = 0;  // tracer positions outside the field of view
    std::size_t tracers = 1;
    double t_begin = 0.0, t_end = 0.0;  // simulated span (ms)

    double duration_s() const { return (t_end - t_begin) * 1e-3; }
    double lor_rate_per_s() const {
        return duration_s() > 0.0 ? static_cast<double>(lors) / duration_s() : 0.0;
    }
};

// Simulates the whole track. `stop`, polled between batches, throws peptkit::core::Interrupted when
// set (the writer is then not committed). Throws InputError for a bad track (or one with fewer
// than two samples), ParameterError for bad options. Does not commit the writer.
SimulationSummary simulate_stream(
    const Scanner& scanner, core::TrackReader& track, const SimulationOptions& options,
    ForwardWriter& out, const std::function<void(const SimulationProgress&)>& progress = {},
    const std::atomic<bool>* stop = nullptr);

// In memory: `track` in the track frame (the placement is applied), LORs and truth returned.
SimulationSummary simulate_track(const Scanner& scanner, const core::TrackSamples& track,
                                 const SimulationOptions& options, core::LorBlock& lors,
                                 TruthBlock& truth);

// Text recorded beside the output: program, track, seed, activity, placement, scanner terms.
std::string provenance(const Scanner& scanner, const SimulationOptions& options,
                       const std::string& track_name, std::size_t tracers);
// The same for a track combined from several files (one `input:` line each, in order).
std::string provenance(const Scanner& scanner, const SimulationOptions& options,
                       const std::vector<std::string>& track_names, std::size_t tracers);

}  // namespace peptkit::forward
