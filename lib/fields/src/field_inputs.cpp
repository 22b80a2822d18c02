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

// Pieces to the sink after their velocities (fitted unless they have them and may keep them)
// and the transform. Pieces are gathered until they hold about a piece's samples (all of them
// when the sink takes whole paths), so that many short paths are fitted in parallel as one long
// one is; handed on in the order they came.
class FitAndTransform final : public PathSink {
  public:
    FitAndTransform(PathSink& sink, const TracerInputOptions& o, TracerInputReport& report,
                    bool velocities)
        : sink_(sink), o_(o), report_(report), velocities_(velocities) {
        const PieceSize size = sink.pieces();
        if (size.segments > 0 && size.context + 1 < o.fit.window) {
            throw core::ParameterError(
                "pieces of paths need a context of at least the velocity window less one (" +
                std::to_string(o.fit.window - 1) + " samples), got " +
                std::to_string(size.context));
        }
        batch_ = size.segments > 0 ? size.segments : std::size_t(-1);
    }
    PieceSize pieces() const override { return sink_.pieces(); }
    void take(PathPiece&& piece) override {
        held_ += piece.path.size();
        pending_.push_back(std::move(piece));
        if (held_ >= batch_) flush();
    }
    // Hands on what is held.
    void flush() {
        std::vector<FitRange> ranges;
        for (PathPiece& p : pending_) {
            const bool keep = !o_.refit_velocity && p.path.has_velocity();
            if (!keep) from_file_ = false;
            if (keep || !velocities_ || p.path.empty()) continue;
            const std::size_t own_end = std::min(p.end + 1, p.path.size());  // its last sample's
            ranges.push_back({&p.path, p.begin, own_end, p.path_end ? own_end : p.end});
        }
        if (!ranges.empty()) {
            const VelocityFitReport r = fit_velocities(ranges, o_.fit);
            report_.fit.points += r.points;
            report_.fit.degenerate += r.degenerate;
            report_.fit.fallback += r.fallback;
        }
        for (PathPiece& p : pending_) {
            o_.transform.apply(p.path);
            sink_.take(std::move(p));
        }
        pending_.clear();
        held_ = 0;
    }
    // Whether every piece kept the file's velocities.
    bool velocities_from_file() const { return from_file_; }

  private:
    PathSink& sink_;
    const TracerInputOptions& o_;
    TracerInputReport& report_;
    bool velocities_;
    std::size_t batch_ = 0, held_ = 0;
    std::vector<PathPiece> pending_;
    bool from_file_ = true;
};

[[noreturn]] void require_paths(const TracerInputReport& r) {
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

TracerInputReport stream_tracer_paths(const std::string& path, std::optional<std::size_t> species,
                                      std::vector<std::string>& species_names,
                                      const TracerInputOptions& options, PathSink& sink,
                                      bool velocities) {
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
    FitAndTransform fit(sink, options, report, velocities);
    report.format->read(path, species, species_names, options, report, fit);
    if (report.paths.paths == 0) require_paths(report);
    fit.flush();
    report.velocities_from_file = fit.velocities_from_file();
    return report;
}

TracerInputReport read_tracer_paths(const std::string& path, std::optional<std::size_t> species,
                                    std::vector<std::string>& species_names,
                                    const TracerInputOptions& options,
                                    std::vector<TracerPath>& paths) {
    std::vector<TracerPath> mine;
    CollectPaths sink(mine);
    TracerInputReport report =
        stream_tracer_paths(path, species, species_names, options, sink, true);
    for (TracerPath& p : mine) paths.push_back(std::move(p));
    return report;
}

}  // namespace peptkit::fields
