// Recording a track through the scanner model into a LOR file: the second half of the chain
// from a DEM run (or any track) to what a camera would record. `sim-tracer lors` is this call
// over track files; `sim-tracer run --lors` is sim::run_scenario followed by this call over the
// run's H5MD file (the run is in peptkit_sim, which lib/ never depends on; docs/architecture.md).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "peptkit/core/track_reader.hpp"
#include "peptkit/forward/scanner.hpp"
#include "peptkit/forward/simulator.hpp"

namespace peptkit::studies {

struct RecordedTracks {
    forward::SimulationSummary simulation;
    // Several track files: they were recorded over the span they share (ms), and `trimmed`
    // says that some file's samples outside it were left out.
    bool trimmed = false;
    double shared_begin_ms = 0.0, shared_end_ms = 0.0;
};

// Records `track` (its tracers at once, `track_names` its files, for the provenance) through
// `scanner` into the LOR file `output` (.csv with its .truth.csv and .provenance.txt, or .h5
// with /truth; forward::forward_output_paths), committed only when the whole track is done.
// Before any output: the options are validated, the activities are one for all tracers or
// one per tracer, and their total is within the scanner model's bound (ParameterError
// otherwise). `stop` set throws core::Interrupted and leaves no output. Throws InputError for
// a bad track, OutputError when the output cannot be written.
RecordedTracks record_tracks(
    const forward::Scanner& scanner, core::TrackReader& track,
    const std::vector<std::string>& track_names, const forward::SimulationOptions& options,
    const std::string& output,
    const std::function<void(const forward::SimulationProgress&)>& progress = {},
    const std::atomic<bool>* stop = nullptr);

}  // namespace peptkit::studies
