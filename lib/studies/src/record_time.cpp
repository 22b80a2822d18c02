#include "peptkit/studies/record_time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/printf_text.hpp"
#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/field_maps.hpp"

namespace peptkit::studies {

namespace {

// One recording's paths and its first time.
struct Recording {
    std::size_t species = 0;
    std::vector<fields::TracerPath> paths;
    double t0 = 0.0, t1 = 0.0;  // ms: its first and last time
};

// `path` up to time `end` (its velocities with it); empty when fewer than two points remain.
fields::TracerPath cut(const fields::TracerPath& path, double end) {
    const auto stop = std::upper_bound(path.t.begin(), path.t.end(), end);
    const auto n = static_cast<std::size_t>(stop - path.t.begin());
    fields::TracerPath out;
    if (n < 2) return out;
    out.species = path.species;
    auto head = [n](const std::vector<double>& v) {
        return std::vector<double>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
    };
    out.t = head(path.t);
    out.x = head(path.x);
    out.y = head(path.y);
    out.z = head(path.z);
    if (path.has_velocity()) {
        out.vx = head(path.vx);
        out.vy = head(path.vy);
        out.vz = head(path.vz);
    }
    return out;
}

std::vector<std::size_t> default_counts(std::size_t most) {
    std::vector<std::size_t> k;
    for (std::size_t c = 1; c < most; c *= 2) k.push_back(c);
    k.push_back(most);
    return k;
}

}  // namespace

const fields::FieldDifference* RecordTimePoint::find(const std::string& field) const {
    for (const fields::FieldDifference& d : fields)
        if (d.field == field) return &d;
    return nullptr;
}

RecordTimeStudy record_time(const fields::FieldsFile& reference, const RecordTimeOptions& o,
                            const std::function<void(const std::string&)>& progress,
                            const std::atomic<bool>* stop) {
    auto say = [&](const std::string& line) {
        if (progress) progress(line);
    };
    if (o.recordings.empty())
        throw core::ParameterError("recordings: none given (one file per tracer, NAME=FILE)");
    RecordTimeStudy study;
    // The species in the order named, the small one first.
    std::vector<std::string> names;
    if (!o.small.empty()) names.push_back(o.small);
    for (const fields::SpeciesOption& r : o.recordings) fields::species_index(names, r.name);
    if (!o.small.empty() &&
        std::none_of(o.recordings.begin(), o.recordings.end(),
                     [&](const fields::SpeciesOption& r) { return r.name == o.small; }))
        throw core::ParameterError("small species '" + o.small + "': no recording of that species");
    std::vector<double> shares(names.size(), 1.0);
    for (const fields::SpeciesOption& r : o.recordings)
        if (r.volume_share) shares[fields::species_index(names, r.name)] = *r.volume_share;

    std::vector<Recording> recordings;
    for (const fields::SpeciesOption& r : o.recordings) {
        Recording rec;
        rec.species = fields::species_index(names, r.name);
        say("reading " + r.file + " (species " + r.name + ")");
        fields::read_tracer_paths(r.file, rec.species, names, o.tracer, rec.paths);
        rec.t0 = std::numeric_limits<double>::infinity();
        rec.t1 = -rec.t0;
        for (const fields::TracerPath& p : rec.paths) {
            rec.t0 = std::min(rec.t0, p.t.front());
            rec.t1 = std::max(rec.t1, p.t.back());
        }
        recordings.push_back(std::move(rec));
        if (stop && stop->load()) throw core::Interrupted();
    }
    study.species = names;
    study.recordings.assign(names.size(), 0);
    for (const Recording& r : recordings) ++study.recordings[r.species];
    const std::size_t most = *std::max_element(study.recordings.begin(), study.recordings.end());

    study.tracer_counts = o.tracer_counts.empty() ? default_counts(most) : o.tracer_counts;
    std::sort(study.tracer_counts.begin(), study.tracer_counts.end());
    study.tracer_counts.erase(std::unique(study.tracer_counts.begin(), study.tracer_counts.end()),
                              study.tracer_counts.end());
    for (std::size_t k : study.tracer_counts) {
        if (k == 0) throw core::ParameterError("tracer counts: 0 is not a count of tracers (>= 1)");
        if (k > most)
            throw core::ParameterError(core::printf_text(
                "tracer counts: %zu tracers of a species, but no species has more than %zu "
                "recordings",
                k, most));
    }
    for (std::size_t s = 0; s < names.size(); ++s)
        if (study.recordings[s] < study.tracer_counts.back())
            study.notes.push_back(core::printf_text(
                "species %s has %zu recordings: counts above that use all of them",
                names[s].c_str(), study.recordings[s]));

    double span = std::numeric_limits<double>::infinity();
    for (const Recording& r : recordings) span = std::min(span, r.t1 - r.t0);
    if (o.durations_ms.empty()) {
        for (int j = 5; j >= 0; --j) study.durations_ms.push_back(span / std::ldexp(1.0, j));
    } else {
        study.durations_ms = o.durations_ms;
        std::sort(study.durations_ms.begin(), study.durations_ms.end());
        study.durations_ms.erase(std::unique(study.durations_ms.begin(), study.durations_ms.end()),
                                 study.durations_ms.end());
        for (double t : study.durations_ms)
            if (!(t > 0.0) || !std::isfinite(t))
                throw core::ParameterError(
                    core::printf_text("durations: %g ms is not a time > 0", t));
        if (study.durations_ms.back() > span)
            study.notes.push_back(core::printf_text(
                "the longest duration, %g s, is longer than the shortest recording (%g s): "
                "that recording is used whole there",
                study.durations_ms.back() / 1000.0, span / 1000.0));
    }

    const fields::Grid& grid = reference.fields.grid;
    // The reference's finite cells per field: the cells of its comparison with itself.
    std::map<std::string, std::size_t> reference_cells;
    for (const fields::FieldDifference& d :
         fields::compare_fields(reference, reference, "reference", "reference").fields)
        reference_cells[d.field] = d.cells;
    for (std::size_t k : study.tracer_counts) {
        for (double duration : study.durations_ms) {
            std::vector<fields::TracerPath> paths;
            std::vector<std::size_t> taken(names.size(), 0);
            for (const Recording& r : recordings) {
                if (taken[r.species] == k) continue;
                ++taken[r.species];
                for (const fields::TracerPath& p : r.paths) {
                    fields::TracerPath c = cut(p, r.t0 + duration);
                    if (!c.empty()) paths.push_back(std::move(c));
                }
            }
            RecordTimePoint point;
            point.tracers = k;
            point.duration_ms = duration;
            for (const fields::TracerPath& p : paths) point.locations += p.size();
            say(core::printf_text("%zu tracers a species, %g s: %zu locations", k,
                                  duration / 1000.0, point.locations));
            const fields::CellSums sums =
                fields::bin_paths(grid, names, shares, paths, fields::BinOptions{o.threads});
            const fields::FieldsFile maps =
                fields::field_maps(sums, fields::DeriveOptions{o.min_samples});
            point.fields =
                fields::compare_fields(reference, maps, "reference", "recordings").fields;
            for (const fields::FieldDifference& d : point.fields) {
                const auto r = reference_cells.find(d.field);
                point.coverage.push_back(r == reference_cells.end() || r->second == 0
                                             ? 0.0
                                             : static_cast<double>(d.cells) /
                                                   static_cast<double>(r->second));
            }
            study.points.push_back(std::move(point));
            if (stop && stop->load()) throw core::Interrupted();
        }
    }
    return study;
}

std::optional<double> time_below(const RecordTimeStudy& study, const std::string& field,
                                 std::size_t tracers, double threshold, double min_coverage) {
    std::optional<double> since;
    for (const RecordTimePoint& p : study.points) {
        if (p.tracers != tracers) continue;
        const fields::FieldDifference* d = p.find(field);
        if (d == nullptr || !std::isfinite(d->l1)) return std::nullopt;
        const auto i = static_cast<std::size_t>(d - p.fields.data());
        const double coverage = i < p.coverage.size() ? p.coverage[i] : 1.0;
        if (d->l1 < threshold && coverage >= min_coverage) {
            if (!since) since = p.duration_ms;
        } else {
            since.reset();
        }
    }
    return since;
}

std::string record_time_table(const RecordTimeStudy& study) {
    std::string out =
        "tracers\tduration_s\ttracer_time_s\tlocations\tfield\tunit\tl1\tl2\tcorrelation\tcells\t"
        "coverage\n";
    for (const RecordTimePoint& p : study.points)
        for (std::size_t i = 0; i < p.fields.size(); ++i) {
            const fields::FieldDifference& d = p.fields[i];
            out += core::printf_text(
                "%zu\t%.6g\t%.6g\t%zu\t%s\t%s\t%.6g\t%.6g\t%.6g\t%zu\t%.4g\n", p.tracers,
                p.duration_ms / 1000.0, static_cast<double>(p.tracers) * p.duration_ms / 1000.0,
                p.locations, d.field.c_str(), d.unit.c_str(), d.l1, d.l2, d.correlation, d.cells,
                i < p.coverage.size() ? p.coverage[i] : 1.0);
        }
    return out;
}

plot::Chart record_time_chart(const RecordTimeStudy& study, const std::string& field,
                              double threshold) {
    plot::Chart chart;
    chart.title = "How long to record: " + field + " against the reference";
    chart.x.label = "recorded time (s)";
    chart.x.log = true;
    std::string unit;
    for (std::size_t k : study.tracer_counts) {
        plot::Series s{core::printf_text("%zu tracer%s a species", k, k == 1 ? "" : "s"), {}, {}};
        for (const RecordTimePoint& p : study.points) {
            const fields::FieldDifference* d = p.find(field);
            if (p.tracers != k || d == nullptr || !std::isfinite(d->l1)) continue;
            s.x.push_back(p.duration_ms / 1000.0);
            s.y.push_back(d->l1);
            unit = d->unit;
        }
        if (!s.x.empty()) chart.add(std::move(s));
    }
    if (chart.series.empty())
        throw core::ParameterError("field " + field + ": not compared at any point of the study");
    chart.y.label = "L1 difference" + (unit.empty() || unit == "1" ? "" : " (" + unit + ")");
    chart.y.min = 0.0;
    if (threshold > 0.0 && !study.durations_ms.empty()) {
        plot::Series t{core::printf_text("threshold %g", threshold),
                       {study.durations_ms.front() / 1000.0, study.durations_ms.back() / 1000.0},
                       {threshold, threshold}};
        t.markers = false;
        chart.add(std::move(t));
    }
    return chart;
}

}  // namespace peptkit::studies
