// The kinds of tracer input pept-fields reads: one entry each (format_table.hpp), read by
// everything that tells inputs apart (read_tracer_paths, the message for an unknown input,
// pept-fields' --help). A new kind of input is one entry here (in tracer_input_formats.cpp) and
// one file with its reader.
//
// A file is of the first entry that recognises it whatever its name (a LIGGGHTS dump by its
// first line), else of the first entry whose extensions match its name and whose content probe
// (if it has one) accepts it: an .h5 file is sim-tracer's H5MD tracers if it has
// /particles/tracers/position/value, else locations if it has /locations.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "peptkit/fields/field_inputs.hpp"
#include "peptkit/fields/path_piece.hpp"
#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

// Reads the tracer paths of one file into `sink` (whole, or in the sink's pieces where the
// reader streams), before the velocities and the transform (read_tracer_paths does those):
// `species` and `species_names` as read_tracer_paths takes them; counts what it read into
// `report`.
using ReadTracerInput = void (*)(const std::string& path, std::optional<std::size_t> species,
                                 std::vector<std::string>& species_names,
                                 const TracerInputOptions& options, TracerInputReport& report,
                                 PathSink& sink);

struct TracerInputFormat {
    std::string_view name;         // "h5md", "locations", "liggghts"
    std::string_view extensions;   // the file names it is looked for under (format_table.hpp)
    std::string_view description;  // as a run's summary names an input of it
    std::string_view expected;     // as --help and the message for an unknown input list it
    ReadTracerInput read;
    // Whether the file is of this format whatever its name (nullptr: known by the name only).
    bool (*recognise)(const std::string& path) = nullptr;
    // For a file whose extension matches: whether it holds this format (nullptr: the name is
    // enough); may throw InputError for a file that cannot be read. `lacking` says what a file
    // it refuses lacks, for the message when no entry takes it.
    bool (*holds)(const std::string& path) = nullptr;
    std::string_view lacking = {};
};

std::span<const TracerInputFormat> tracer_input_formats();

// The entry of the table that takes `path` (above). Throws InputError naming the file: for a
// name no entry knows (listing the table's `expected`), for a file that the entries of its
// extension all refuse (listing what it lacks for each), or for one that cannot be read.
const TracerInputFormat& tracer_input_format_for(const std::string& path);

// The entry named `name`, or nullptr.
const TracerInputFormat* tracer_input_format_named(std::string_view name);

// "A, B or C" of the entries' `expected`, for --help and messages.
std::string tracer_input_choices();

// The readers of the table.
// sim-tracer's H5MD tracers, whole paths (h5md_tracer_input.cpp).
void read_h5md_tracers(const std::string& path, std::optional<std::size_t> species,
                       std::vector<std::string>& species_names, const TracerInputOptions& options,
                       TracerInputReport& report, PathSink& sink);
// pept-locate's locations, one tracer or one per label, streamed (location_tracer_input.cpp).
void read_location_tracers(const std::string& path, std::optional<std::size_t> species,
                           std::vector<std::string>& species_names,
                           const TracerInputOptions& options, TracerInputReport& report,
                           PathSink& sink);
// One particle of a LIGGGHTS dump, whole paths (liggghts_tracer_input.cpp).
void read_liggghts_tracer(const std::string& path, std::optional<std::size_t> species,
                          std::vector<std::string>& species_names,
                          const TracerInputOptions& options, TracerInputReport& report,
                          PathSink& sink);

}  // namespace peptkit::fields
