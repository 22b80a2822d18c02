// The table of tracer inputs, and finding the entry that takes a file.
#include "peptkit/fields/tracer_input_formats.hpp"

#include <array>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/liggghts_dump.hpp"

namespace peptkit::fields {

namespace {

// The content probes of the HDF5 entries.
bool holds_h5md_tracers(const std::string& path) {
    return core::h5::File::open(path).has("/particles/tracers/position/value");
}

// A locations file: a text one by its name, an HDF5 one by /locations.
bool holds_locations(const std::string& path) {
    return !core::extension_matches(".h5 .hdf5", core::lower_extension(path)) ||
           core::h5::File::open(path).has("/locations");
}

// sim-tracer's tracers come before locations: an .h5 file with both is the tracers.
constexpr std::array<TracerInputFormat, 3> tracer_input_format_table{{
    {"h5md", ".h5 .hdf5", "sim-tracer H5MD tracers",
     "a sim-tracer H5MD file (.h5, .hdf5 with /particles/tracers/position)", read_h5md_tracers,
     nullptr, holds_h5md_tracers, "a sim-tracer H5MD file (no /particles/tracers/position/value)"},
    {"locations", ".csv .txt .h5 .hdf5", "locations",
     "pept-locate locations (.csv, .txt, or .h5, .hdf5 with /locations)", read_location_tracers,
     nullptr, holds_locations, "a pept-locate locations file (no /locations)"},
    {"liggghts",
     ".liggghts .dump .lammpstrj",
     "LIGGGHTS dump",
     "a LIGGGHTS dump (.liggghts, .dump, .lammpstrj; first line 'ITEM: TIMESTEP')",
     read_liggghts_tracer,
     core::is_liggghts_dump,
     nullptr,
     {}},
}};

// "not A", "neither A nor B", "none of A, B or C".
std::string none_of(const std::vector<std::string>& items) {
    if (items.size() == 1) return "not " + items[0];
    if (items.size() == 2) return "neither " + items[0] + " nor " + items[1];
    return "none of " + core::join_alternatives(items);
}

}  // namespace

std::span<const TracerInputFormat> tracer_input_formats() {
    return tracer_input_format_table;
}

const TracerInputFormat& tracer_input_format_for(const std::string& path) {
    for (const TracerInputFormat& f : tracer_input_formats()) {
        if (f.recognise != nullptr && f.recognise(path)) return f;
    }
    const std::string ext = core::lower_extension(path);
    std::vector<std::string> lacking;
    for (const TracerInputFormat& f : tracer_input_formats()) {
        if (!core::extension_matches(f.extensions, ext)) continue;
        if (f.holds == nullptr || f.holds(path)) return f;
        lacking.emplace_back(f.lacking);
    }
    if (!lacking.empty()) throw core::InputError::in_file(path, none_of(lacking));
    throw core::InputError::in_file(path, "unknown input: expected " + tracer_input_choices());
}

const TracerInputFormat* tracer_input_format_named(std::string_view name) {
    return core::format_by_name(tracer_input_formats(), name);
}

std::string tracer_input_choices() {
    std::vector<std::string> all;
    for (const TracerInputFormat& f : tracer_input_formats()) all.emplace_back(f.expected);
    return core::join_alternatives(all);
}

}  // namespace peptkit::fields
