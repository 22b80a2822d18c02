// Tracer inputs to tracer paths (field_inputs.hpp): the reader of the input's entry in the table
// (tracer_input_formats.hpp), then velocities and the transform; pept-fields' species options.
#include "peptkit/fields/field_inputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"

namespace peptkit::fields {

namespace {

// Velocities (fitted unless the paths have them and may keep them), then the transform.
void finish_paths(std::vector<TracerPath>& new_paths, const TracerInputOptions& o,
                  TracerInputReport& report) {
    bool from_file = !new_paths.empty();
    for (TracerPath& p : new_paths) {
        if (o.refit_velocity || !p.has_velocity()) from_file = false;
    }
    if (!from_file) report.fit = fit_velocities(new_paths, o.fit);
    report.velocities_from_file = from_file;
    for (TracerPath& p : new_paths) o.transform.apply(p);
}

void require_paths(const std::vector<TracerPath>& p, const TracerInputReport& r) {
    if (!p.empty()) return;
    const PathFilterReport& f = r.paths;
    std::string why = std::to_string(f.locations) + " locations read";
    if (f.dropped_error > 0) {
        why += ", " + std::to_string(f.dropped_error) + " with an error over the max error";
    }
    if (f.splits > 0) why += ", " + std::to_string(f.splits) + " gaps over the max gap";
    if (f.dropped_short > 0) {
        why += ", " + std::to_string(f.dropped_short) + " in " + std::to_string(f.short_paths) +
               " paths too short";
    }
    throw core::InputError::in_file(r.file, "no tracer path of at least 2 locations (" + why + ")");
}

bool parse_share(std::string_view text, double& out) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace

void parse_label_species(const std::string& text, TracerInputOptions& o, const std::string& what) {
    if (text == "each") {
        o.species_per_label = true;
        return;
    }
    for (std::string_view item : core::split_items(text)) {
        const std::size_t eq = item.find('=');
        std::int32_t label = -1;
        const char* end = item.data() + (eq == std::string_view::npos ? item.size() : eq);
        const auto [p, ec] = std::from_chars(item.data(), end, label);
        if (eq == std::string_view::npos || eq + 1 >= item.size() || ec != std::errc() ||
            p != end || label < 0) {
            throw core::ParameterError(what +
                                       ": expected 'each' or LABEL=NAME items (label 0, 1, ...), "
                                       "got '" +
                                       std::string(item) + "'");
        }
        o.label_species[label] = std::string(item.substr(eq + 1));
    }
}

SpeciesOption parse_species_option(const std::string& text, const std::string& what) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
        throw core::ParameterError(what + ": expected NAME=FILE[:VOLUME_SHARE], got '" + text +
                                   "'");
    }
    SpeciesOption s;
    s.name = text.substr(0, eq);
    s.file = text.substr(eq + 1);
    const std::size_t colon = s.file.rfind(':');
    double share = 0.0;
    if (colon != std::string::npos &&
        parse_share(std::string_view(s.file).substr(colon + 1), share)) {
        if (!(std::isfinite(share) && share > 0.0)) {
            throw core::ParameterError(what + " " + s.name +
                                       ": the volume share must be a positive " + "number, got " +
                                       s.file.substr(colon + 1));
        }
        s.volume_share = share;
        s.file.resize(colon);
    }
    if (s.file.empty()) {
        throw core::ParameterError(what + ": no file for species '" + s.name +
                                   "' (expected NAME=FILE[:VOLUME_SHARE])");
    }
    return s;
}

std::size_t default_species(std::optional<std::size_t> species, std::vector<std::string>& names) {
    return species ? *species : species_index(names, "tracer");
}

std::size_t species_index(std::vector<std::string>& names, const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
    names.push_back(name);
    return names.size() - 1;
}

TracerInputReport read_tracer_paths(const std::string& path, std::optional<std::size_t> species,
                                    std::vector<std::string>& species_names,
                                    const TracerInputOptions& options,
                                    std::vector<TracerPath>& paths) {
    options.filter.validate();
    options.fit.validate();
    if (species && *species >= species_names.size()) {
        throw core::ParameterError("species index " + std::to_string(*species) + " for " + path +
                                   ": only " + std::to_string(species_names.size()) +
                                   " species named");
    }
    TracerInputReport report;
    report.file = path;
    report.format = &tracer_input_format_for(path);
    std::vector<TracerPath> mine;
    report.format->read(path, species, species_names, options, report, mine);
    require_paths(mine, report);
    finish_paths(mine, options, report);
    for (TracerPath& p : mine) paths.push_back(std::move(p));
    return report;
}

}  // namespace peptkit::fields
