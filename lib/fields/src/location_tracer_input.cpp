// A pept-locate locations file (CSV or HDF5, location_reader.hpp) as tracer paths
// (tracer_input_formats.hpp): streamed in blocks through the path splitter (path_filters.hpp),
// which drops locations over the max error, splits at gaps over the max gap and drops paths
// shorter than the minimum, and hands the paths to the sink whole or, as they grow, in its
// pieces (path_piece.hpp); one tracer, or for a labelled file (PEPT-ML) one per label, its
// locations labelled -1 (in no track) left out and counted.
#include <algorithm>
#include <map>

#include "peptkit/core/error.hpp"
#include "peptkit/core/location_reader.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"

namespace peptkit::fields {

namespace {

// The species of a label's tracer.
std::size_t label_species(std::int32_t label, std::optional<std::size_t> file_species,
                          std::vector<std::string>& names, const TracerInputOptions& o) {
    if (auto it = o.label_species.find(label); it != o.label_species.end()) {
        return species_index(names, it->second);
    }
    if (o.species_per_label) return species_index(names, "label " + std::to_string(label));
    return default_species(file_species, names);
}

}  // namespace

// Streamed in blocks through the path splitter, one per label when labelled.
void read_location_tracers(const std::string& path, std::optional<std::size_t> species,
                           std::vector<std::string>& names, const TracerInputOptions& o,
                           TracerInputReport& report, PathSink& out) {
    auto reader = core::open_location_reader(path);
    std::map<std::int32_t, PathSplitter> splitters;
    std::map<std::int32_t, core::LocationBlock> parts;
    core::LocationBlock block;
    for (;;) {
        block.clear();
        if (reader->read(block, std::size_t{1} << 16) == 0) break;
        if (!reader->has_labels()) {
            auto it = splitters.find(0);
            if (it == splitters.end()) {
                it = splitters.try_emplace(0, o.filter, default_species(species, names)).first;
                // One tracer: its paths take the rest of the file (a hint, when it tells).
                it->second.expect(block.size() +
                                  static_cast<std::size_t>(reader->locations_left()));
            }
            it->second.add(block, out);
            continue;
        }
        for (auto& [label, part] : parts) part.clear();
        for (std::size_t i = 0; i < block.size(); ++i) {
            const std::int32_t label = block.label[i];
            if (label < 0) {
                ++report.unlabelled;
                continue;
            }
            if (!o.labels.empty() &&
                std::find(o.labels.begin(), o.labels.end(), label) == o.labels.end()) {
                continue;
            }
            parts[label].push_back(block.at(i));
        }
        for (auto& [label, part] : parts) {
            if (part.empty()) continue;
            auto it = splitters.find(label);
            if (it == splitters.end()) {
                it = splitters.try_emplace(label, o.filter, label_species(label, species, names, o))
                         .first;
            }
            it->second.add(part, out);
        }
    }
    for (auto& [label, s] : splitters) {
        s.finish(out);
        report.paths += s.report();
    }
    report.tracers = std::max<std::size_t>(1, splitters.size());
    for (auto l : o.labels) {
        if (reader->has_labels() && splitters.find(l) == splitters.end()) {
            throw core::InputError::in_file(path, "no location has the label " + std::to_string(l));
        }
    }
}

}  // namespace peptkit::fields
