#include "peptkit/studies/record_tracks.hpp"

#include "peptkit/core/combined_track_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/forward/forward_writer.hpp"

namespace peptkit::studies {

RecordedTracks record_tracks(
    const forward::Scanner& scanner, core::TrackReader& track,
    const std::vector<std::string>& track_names, const forward::SimulationOptions& options,
    const std::string& output,
    const std::function<void(const forward::SimulationProgress&)>& progress,
    const std::atomic<bool>* stop) {
    options.validate();
    const std::size_t tracers = track.tracers();
    // One activity per tracer, and the total within the bound, before anything is written.
    (void)forward::emission_rates(scanner, options, tracers);
    auto writer = forward::open_forward_writer(
        output, track_names.size() == 1
                    ? forward::provenance(scanner, options, track_names.front(), tracers)
                    : forward::provenance(scanner, options, track_names, tracers));
    RecordedTracks r;
    r.simulation = forward::simulate_stream(scanner, track, options, *writer, progress, stop);
    if (stop != nullptr && stop->load()) throw core::Interrupted();
    writer->commit();
    if (const auto* combined = dynamic_cast<const core::CombinedTrackReader*>(&track);
        combined != nullptr && combined->trimmed()) {
        r.trimmed = true;
        r.shared_begin_ms = combined->begin_ms();
        r.shared_end_ms = combined->end_ms();
    }
    return r;
}

}  // namespace peptkit::studies
