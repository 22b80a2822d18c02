// Locations files, sim-tracer H5MD tracers and LIGGGHTS particles to tracer paths
// (field_inputs.hpp).
#include "peptkit/fields/field_inputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "h5md_species.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/location_reader.hpp"
#include "peptkit/core/text_items.hpp"
#include "peptkit/core/time_order.hpp"

namespace peptkit::fields {

namespace {

constexpr const char* tracer_position = "/particles/tracers/position";
constexpr const char* tracer_velocity = "/particles/tracers/velocity";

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
    throw InputError::in_file(r.file, "no tracer path of at least 2 locations (" + why + ")");
}

std::size_t default_species(std::optional<std::size_t> species, std::vector<std::string>& names) {
    return species ? *species : species_index(names, "tracer");
}

// The species of a label's tracer.
std::size_t label_species(std::int32_t label, std::optional<std::size_t> file_species,
                          std::vector<std::string>& names, const TracerInputOptions& o) {
    if (auto it = o.label_species.find(label); it != o.label_species.end()) {
        return species_index(names, it->second);
    }
    if (o.species_per_label) return species_index(names, "label " + std::to_string(label));
    return default_species(file_species, names);
}

// A locations file: streamed in blocks through the path splitter (one per label when labelled).
void read_locations(const std::string& path, std::optional<std::size_t> species,
                    std::vector<std::string>& names, const TracerInputOptions& o,
                    TracerInputReport& report, std::vector<TracerPath>& out) {
    auto reader = open_location_reader(path);
    std::map<std::int32_t, PathSplitter> splitters;
    std::map<std::int32_t, LocationBlock> parts;
    LocationBlock block;
    for (;;) {
        block.clear();
        if (reader->read(block, std::size_t{1} << 16) == 0) break;
        if (!reader->has_labels()) {
            auto it = splitters.find(0);
            if (it == splitters.end()) {
                it = splitters.try_emplace(0, o.filter, default_species(species, names)).first;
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
            throw InputError::in_file(path, "no location has the label " + std::to_string(l));
        }
    }
}

// sim-tracer's tracers: (T, P, 3) positions and velocities read in chunks of rows.
void read_h5md(const std::string& path, std::optional<std::size_t> species,
               std::vector<std::string>& names, const TracerInputOptions& o,
               TracerInputReport& report, std::vector<TracerPath>& out) {
    const h5::File file = h5::File::open(path);
    const H5mdSeriesShape pos = open_h5md_series(file, tracer_position, "mm");
    const std::size_t rows = pos.frames, particles = pos.particles;
    if (particles == 0) throw InputError::in_file(path, "the file holds no tracers");
    h5::Dataset velocity;
    const bool use_velocity =
        !o.refit_velocity && file.has(std::string(tracer_velocity) + "/value");
    if (use_velocity) {
        velocity = h5::Dataset::open(file, std::string(tracer_velocity) + "/value");
        if (velocity.shape() != pos.value.shape()) {
            throw InputError::in_file(path, velocity.path() + " has shape " +
                                                velocity.shape_text() + ", the positions " +
                                                pos.value.shape_text());
        }
        check_h5md_unit(velocity, "mm ms-1");
    }
    std::vector<std::size_t> chosen = o.tracers;
    if (chosen.empty()) {
        for (std::size_t k = 0; k < particles; ++k) chosen.push_back(k);
    }
    for (std::size_t k : chosen) {
        if (k >= particles) {
            throw InputError::in_file(path, "tracer " + std::to_string(k) +
                                                ": the file holds tracers 0.." +
                                                std::to_string(particles - 1));
        }
    }
    // Species of the tracers, mapped into the run's list.
    std::vector<std::size_t> species_of(particles, 0);
    if (species) {
        std::fill(species_of.begin(), species_of.end(), *species);
    } else {
        const H5mdSpecies s = read_h5md_species(file, "/particles/tracers", particles, "tracer");
        for (std::size_t k = 0; k < particles; ++k)
            species_of[k] = species_index(names, s.names[s.index[k]]);
    }
    std::vector<TracerPath> whole(chosen.size());
    for (std::size_t j = 0; j < chosen.size(); ++j) {
        whole[j].species = species_of[chosen[j]];
        whole[j].t.reserve(rows);
    }
    const std::size_t chunk = std::max<std::size_t>(1, (std::size_t{1} << 20) / (3 * particles));
    std::vector<double> p, v, t(chunk);
    TimeOrder times;
    for (std::size_t r0 = 0; r0 < rows; r0 += chunk) {
        const std::size_t m = std::min(chunk, rows - r0);
        p.resize(m * particles * 3);
        pos.value.read_rows(r0, m, p.data());
        pos.time.read_rows(r0, m, t.data());
        if (use_velocity) {
            v.resize(p.size());
            velocity.read_rows(r0, m, v.data());
        }
        for (std::size_t r = 0; r < m; ++r) {
            if (auto problem = times.check(t[r]); !problem.empty()) {
                throw InputError::in_file(
                    path, pos.time.path() + " row " + std::to_string(r0 + r) + ": " + problem);
            }
            for (std::size_t j = 0; j < chosen.size(); ++j) {
                const std::size_t at = (r * particles + chosen[j]) * 3;
                TracerPath& w = whole[j];
                for (int a = 0; a < 3; ++a) {
                    if (!std::isfinite(p[at + a]) || (use_velocity && !std::isfinite(v[at + a]))) {
                        throw InputError::in_file(path, "row " + std::to_string(r0 + r) +
                                                            ", tracer " +
                                                            std::to_string(chosen[j]) +
                                                            ": position or velocity is not finite");
                    }
                }
                w.t.push_back(t[r]);
                w.x.push_back(p[at]);
                w.y.push_back(p[at + 1]);
                w.z.push_back(p[at + 2]);
                if (use_velocity) {
                    w.vx.push_back(v[at]);
                    w.vy.push_back(v[at + 1]);
                    w.vz.push_back(v[at + 2]);
                }
            }
        }
    }
    report.tracers = chosen.size();
    for (TracerPath& w : whole) {
        for (TracerPath& piece : split_at_gaps(w, o.filter, &report.paths))
            out.push_back(std::move(piece));
        w = TracerPath{};
    }
}

// One particle of a LIGGGHTS dump.
void read_dump(const std::string& path, std::size_t species, const TracerInputOptions& o,
               TracerInputReport& report, std::vector<TracerPath>& out) {
    if (!o.particle_id) {
        throw InputError::in_file(path,
                                  "a LIGGGHTS dump as a tracer needs the id of the particle to "
                                  "follow");
    }
    LiggghtsDumpOptions d;
    d.timestep_s = o.dump_timestep_s;
    d.need_diameter = false;
    LiggghtsDumpReader reader(path, d);
    DumpFrame f;
    TracerPath w;
    w.species = species;
    bool velocity = true;
    while (reader.next(f)) {
        const std::ptrdiff_t row = f.find(*o.particle_id);
        if (row < 0) {
            if (w.empty()) continue;
            throw InputError::in_file(path, "the particle of id " + std::to_string(*o.particle_id) +
                                                " is missing from the frame of step " +
                                                std::to_string(f.step) + ", after it appeared");
        }
        const auto i = static_cast<std::size_t>(row);
        velocity = velocity && f.has_velocity;
        w.t.push_back(f.t);
        w.x.push_back(f.x[i]);
        w.y.push_back(f.y[i]);
        w.z.push_back(f.z[i]);
        if (velocity) {
            w.vx.push_back(f.vx[i]);
            w.vy.push_back(f.vy[i]);
            w.vz.push_back(f.vz[i]);
        }
    }
    if (w.empty()) {
        throw InputError::in_file(path, "no frame of the dump (" + std::to_string(reader.frames()) +
                                            " frames) holds the particle of id " +
                                            std::to_string(*o.particle_id));
    }
    if (!velocity) {  // some frame lacked them: fitted instead
        w.vx.clear();
        w.vy.clear();
        w.vz.clear();
    }
    report.tracers = 1;
    for (TracerPath& piece : split_at_gaps(w, o.filter, &report.paths))
        out.push_back(std::move(piece));
}

bool parse_share(std::string_view text, double& out) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end && !text.empty();
}

}  // namespace

const char* input_kind_name(InputKind kind) {
    switch (kind) {
        case InputKind::locations:
            return "locations";
        case InputKind::h5md_tracers:
            return "sim-tracer H5MD tracers";
        case InputKind::liggghts_dump:
            return "LIGGGHTS dump";
    }
    return "?";
}

InputKind input_kind(const std::string& path) {
    if (is_liggghts_dump(path)) return InputKind::liggghts_dump;
    const std::string ext = lower_extension(path);
    if (extension_matches(".csv .txt", ext)) return InputKind::locations;
    if (extension_matches(".h5 .hdf5", ext)) {
        const h5::File f = h5::File::open(path);
        if (f.has(std::string(tracer_position) + "/value")) return InputKind::h5md_tracers;
        if (f.has("/locations")) return InputKind::locations;
        throw InputError::in_file(
            path, "neither a sim-tracer H5MD file (no " + std::string(tracer_position) +
                      "/value) nor a pept-locate locations file (no /locations)");
    }
    throw InputError::in_file(path,
                              "unknown input: expected pept-locate locations (.csv, .txt, .h5 "
                              "with /locations), a sim-tracer H5MD file (.h5) or a LIGGGHTS dump "
                              "(.liggghts, .dump, .lammpstrj; first line 'ITEM: TIMESTEP')");
}

void parse_label_species(const std::string& text, TracerInputOptions& o, const std::string& what) {
    if (text == "each") {
        o.species_per_label = true;
        return;
    }
    for (std::string_view item : split_items(text)) {
        const std::size_t eq = item.find('=');
        std::int32_t label = -1;
        const char* end = item.data() + (eq == std::string_view::npos ? item.size() : eq);
        const auto [p, ec] = std::from_chars(item.data(), end, label);
        if (eq == std::string_view::npos || eq + 1 >= item.size() || ec != std::errc() ||
            p != end || label < 0) {
            throw ParameterError(what +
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
        throw ParameterError(what + ": expected NAME=FILE[:VOLUME_SHARE], got '" + text + "'");
    }
    SpeciesOption s;
    s.name = text.substr(0, eq);
    s.file = text.substr(eq + 1);
    const std::size_t colon = s.file.rfind(':');
    double share = 0.0;
    if (colon != std::string::npos &&
        parse_share(std::string_view(s.file).substr(colon + 1), share)) {
        if (!(std::isfinite(share) && share > 0.0)) {
            throw ParameterError(what + " " + s.name + ": the volume share must be a positive " +
                                 "number, got " + s.file.substr(colon + 1));
        }
        s.volume_share = share;
        s.file.resize(colon);
    }
    if (s.file.empty()) {
        throw ParameterError(what + ": no file for species '" + s.name +
                             "' (expected NAME=FILE[:VOLUME_SHARE])");
    }
    return s;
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
        throw ParameterError("species index " + std::to_string(*species) + " for " + path +
                             ": only " + std::to_string(species_names.size()) + " species named");
    }
    TracerInputReport report;
    report.file = path;
    report.kind = input_kind(path);
    std::vector<TracerPath> mine;
    switch (report.kind) {
        case InputKind::locations:
            read_locations(path, species, species_names, options, report, mine);
            break;
        case InputKind::h5md_tracers:
            read_h5md(path, species, species_names, options, report, mine);
            break;
        case InputKind::liggghts_dump:
            read_dump(path, default_species(species, species_names), options, report, mine);
            break;
    }
    require_paths(mine, report);
    finish_paths(mine, options, report);
    for (TracerPath& p : mine) paths.push_back(std::move(p));
    return report;
}

}  // namespace peptkit::fields
