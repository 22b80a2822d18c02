// PEPT-ML over a whole LOR stream (pept_ml.hpp): the first pass runs in locate_stream's loop
// (chunks of LORs, samples in parallel, memory bounded in LORs); the second pass runs behind it
// over each chunk's first-pass locations (the windows complete so far; the locations from the
// next window's start on are kept for the next chunk), so the first pass's locations are never
// all held. The second pass's locations (up to max_tracers per window) are kept, then the sort
// by time and the separation into labelled tracks run over them, and the result is written.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/locate/locate_pipeline.hpp"
#include "peptkit/locate/pept_ml.hpp"

namespace peptkit::locate {

struct PeptMlSummary {
    LocateSummary stream;             // LORs read, samples, first-pass locations
    std::uint64_t first_pass = 0;     // locations of the first pass
    std::uint64_t second_pass = 0;    // of the second (0 when it is off)
    std::uint64_t samples_empty = 0;  // samples in which no tracer was found
    SegregateSummary tracks;          // of the separation (when on)
    std::uint64_t locations_written = 0;
};

// The labels to write: all (empty), or only these (-1: the locations in no track).
struct LabelSelection {
    std::vector<std::int32_t> labels;
    bool keeps(std::int32_t label) const;
};

// `options` unresolved (0 defaults are filled in here). The writer gets the locations in time
// order, labelled (by the separation; without it, by the cluster's number in its sample or
// window). Interrupts as locate_stream does.
PeptMlSummary pept_ml_stream(core::LorReader& reader, const PeptMlOptions& options,
                             core::LocationWriter& writer, const LabelSelection& selection = {},
                             const std::function<void(const LocateProgress&)>& progress = {},
                             const std::atomic<bool>* stop = nullptr, std::size_t chunk_lors = 0,
                             bool read_ahead = false);

}  // namespace peptkit::locate
