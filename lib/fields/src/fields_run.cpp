#include "peptkit/fields/fields_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "h5md_species.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/core/printf_text.hpp"
#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/derive_fields.hpp"
#include "peptkit/fields/field_maps.hpp"
#include "peptkit/fields/flowing_layer.hpp"
#include "peptkit/fields/mixing.hpp"
#include "peptkit/fields/snapshot_source.hpp"
#include "peptkit/fields/snapshot_sums.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"
#include "peptkit/fields/xdmf.hpp"

namespace peptkit::fields {

namespace {

void say(const std::function<void(const std::string&)>& progress, const std::string& line) {
    if (progress) progress(line);
}

void check_stop(const std::atomic<bool>* stop) {
    if (stop && stop->load()) throw core::Interrupted();
}

std::string number(double v) {
    return core::printf_text("%.6g", v);
}

// Moves species `first` to the front of the sums (the small one of phi_S), keeping the others'
// order.
void move_species_first(CellSums& sums, std::size_t first) {
    if (first == 0) return;
    std::rotate(sums.species.begin(), sums.species.begin() + first,
                sums.species.begin() + first + 1);
    std::rotate(sums.species_names.begin(), sums.species_names.begin() + first,
                sums.species_names.begin() + first + 1);
    std::rotate(sums.volume_share.begin(), sums.volume_share.begin() + first,
                sums.volume_share.begin() + first + 1);
}

// The index of the small species: `small` by name, else the smallest known diameter, else 0.
std::size_t small_species(const std::vector<std::string>& names, const std::string& small,
                          const std::map<std::string, double>& diameters) {
    if (!small.empty()) {
        for (std::size_t s = 0; s < names.size(); ++s)
            if (names[s] == small) return s;
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        throw core::ParameterError("the small species '" + small +
                                   "' is none of the species (they are " + known + ")");
    }
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    bool all_known = !names.empty();
    for (std::size_t s = 0; s < names.size(); ++s) {
        const auto it = diameters.find(names[s]);
        if (it == diameters.end()) {
            all_known = false;
            break;
        }
        if (it->second < best_d) {
            best_d = it->second;
            best = s;
        }
    }
    return all_known ? best : 0;
}

struct Gathered {
    CellSums sums;
    std::map<std::string, double> diameters;  // mm, by species, where known
    double particles_per_cell = 0.0;          // snapshots: the estimate of n
};

// The extent of the pieces' own samples.
class ExtentOf final : public PathSink {
  public:
    explicit ExtentOf(PieceSize size) : size_(size) {}
    PieceSize pieces() const override { return size_; }
    void take(PathPiece&& piece) override {
        const TracerPath& p = piece.path;
        for (std::size_t i = piece.begin; i <= piece.end && i < p.size(); ++i)
            extent.add(p.x[i], p.y[i], p.z[i]);
    }
    Extent extent;

  private:
    PieceSize size_;
};

// Pieces binned into sums over `grid`, which gain species as the readers name them; pieces are
// gathered until they hold about a piece's segments (everything, for whole paths), then binned
// together in the order they came.
class BinPieces final : public PathSink {
  public:
    BinPieces(const Grid& grid, const std::vector<std::string>& names, PieceSize size,
              const BinOptions& bin)
        : grid_(grid), names_(names), size_(size), bin_(bin) {}
    PieceSize pieces() const override { return size_; }
    void take(PathPiece&& piece) override {
        if (piece.path_start) ++paths_;
        numbers_.push_back(paths_ - 1);
        held_ += piece.end - piece.begin;
        locations_ += piece.end - piece.begin + (piece.path_end ? 1 : 0);
        pending_.push_back(std::move(piece));
        if (size_.segments > 0 && held_ >= size_.segments) flush();
    }
    void flush() {
        if (pending_.empty()) return;
        species_up_to(names_.size());
        std::vector<PathSegments> parts;
        parts.reserve(pending_.size());
        for (std::size_t k = 0; k < pending_.size(); ++k) {
            const PathPiece& p = pending_[k];
            parts.push_back({&p.path, p.begin, p.end, numbers_[k], p.first_sample});
        }
        binner_->add(parts);
        pending_.clear();
        numbers_.clear();
        held_ = 0;
    }
    // The sums, with every species named (shares 1 until the caller sets them).
    CellSums take_sums() {
        flush();
        species_up_to(names_.size());
        return std::move(*sums_);
    }
    std::size_t paths() const { return paths_; }
    std::size_t locations() const { return locations_; }

  private:
    void species_up_to(std::size_t n) {
        if (!sums_) {
            sums_.emplace(grid_, WeightKind::tracer_time,
                          std::vector<std::string>(names_.begin(), names_.begin() + n),
                          std::vector<double>(n, 1.0));
            binner_.emplace(*sums_, bin_);
        }
        while (sums_->species.size() < n) sums_->add_species(names_[sums_->species.size()], 1.0);
    }

    Grid grid_;
    const std::vector<std::string>& names_;
    PieceSize size_;
    BinOptions bin_;
    std::optional<CellSums> sums_;
    std::optional<PathBinner> binner_;
    std::vector<PathPiece> pending_;
    std::vector<std::size_t> numbers_;  // the path number of each pending piece
    std::size_t held_ = 0, paths_ = 0, locations_ = 0;
};

// Reads every tracer input into `sink` (names and the volume shares of --species first, then
// the bare inputs); `reports` and `diameters` get what the readers say when given.
void read_tracer_inputs(const FieldsRunOptions& o, std::vector<std::string>& names,
                        std::vector<double>& shares, PathSink& sink, bool velocities,
                        std::vector<TracerInputReport>* reports,
                        std::map<std::string, double>* diameters, const std::string& doing,
                        const std::function<void(const std::string&)>& progress,
                        const std::atomic<bool>* stop) {
    auto share_of = [&](std::size_t s, std::optional<double> share) {
        if (shares.size() < names.size()) shares.resize(names.size(), 1.0);
        if (share) shares[s] = *share;
    };
    for (const std::string& text : o.species) {
        const SpeciesOption sp = parse_species_option(text);
        const std::size_t s = species_index(names, sp.name);
        share_of(s, sp.volume_share);
        say(progress, doing + " " + sp.file + " (species " + sp.name + ")");
        TracerInputReport r = stream_tracer_paths(sp.file, s, names, o.tracer, sink, velocities);
        if (reports) reports->push_back(std::move(r));
        check_stop(stop);
    }
    for (const std::string& file : o.inputs) {
        say(progress, doing + " " + file);
        TracerInputReport r =
            stream_tracer_paths(file, std::nullopt, names, o.tracer, sink, velocities);
        if (diameters && r.format->name == "h5md")
            for (const auto& [n, d] : h5md_species_diameters(file)) diameters->emplace(n, d);
        if (reports) reports->push_back(std::move(r));
        check_stop(stop);
    }
    share_of(0, std::nullopt);
}

// The bytes of the tracer inputs' files (a file that cannot be sized counts as none: its reader
// reports it).
std::uintmax_t tracer_input_bytes(const FieldsRunOptions& o) {
    std::uintmax_t total = 0;
    auto add = [&](const std::string& file) {
        std::error_code error;
        const std::uintmax_t bytes = std::filesystem::file_size(file, error);
        if (!error) total += bytes;
    };
    for (const std::string& text : o.species) add(parse_species_option(text).file);
    for (const std::string& file : o.inputs) add(file);
    return total;
}

// Tracer inputs binned as they are read, in pieces of o.stream_segments segments (so memory is
// bounded by about a piece whatever the recordings' length). Without bounds the grid's extent
// comes from a first pass over the inputs (positions only, no velocity fit), unless the inputs
// are small enough (o.hold_bytes) to be read once and held whole.
Gathered gather_tracers(const FieldsRunOptions& o, FieldsRunSummary& summary,
                        const std::function<void(const std::string&)>& progress,
                        const std::atomic<bool>* stop) {
    Gathered g;
    if (o.stream_segments % bin_block_segments != 0) {
        throw core::ParameterError("stream segments: " + std::to_string(o.stream_segments) +
                                   " is not a multiple of " + std::to_string(bin_block_segments));
    }
    const bool hold = !o.bounds && o.hold_bytes > 0 && tracer_input_bytes(o) <= o.hold_bytes;
    const std::size_t segments = hold ? 0 : o.stream_segments;
    const PieceSize size{segments, segments > 0 ? o.tracer.fit.window : 0};
    const BinOptions bin{o.threads, bin_block_segments};
    std::vector<std::string> names;
    std::vector<double> shares;
    Grid grid;
    if (!o.bounds && size.segments == 0) {
        // Whole paths, held: the grid from their extent, then all binned at once.
        std::vector<TracerPath> paths;
        CollectPaths collect(paths);
        read_tracer_inputs(o, names, shares, collect, true, &summary.inputs, &g.diameters,
                           "reading", progress, stop);
        Extent e;
        for (const TracerPath& p : paths)
            for (std::size_t i = 0; i < p.size(); ++i) e.add(p.x[i], p.y[i], p.z[i]);
        grid = make_grid(e.bounds(o.cell, "the tracer inputs"), o.cell);
        BinPieces binned(grid, names, size, bin);
        for (TracerPath& p : paths) binned.take(whole_piece(std::move(p)));
        say(progress, "binning " + std::to_string(binned.locations()) + " locations in " +
                          std::to_string(binned.paths()) + " paths on " +
                          std::to_string(grid.cells()) + " cells");
        g.sums = binned.take_sums();
    } else {
        if (o.bounds) {
            grid = make_grid(*o.bounds, o.cell);
        } else {
            ExtentOf extent(size);
            std::vector<std::string> first_names;
            std::vector<double> first_shares;
            read_tracer_inputs(o, first_names, first_shares, extent, false, nullptr, nullptr,
                               "reading for the grid's extent", progress, stop);
            grid = make_grid(extent.extent.bounds(o.cell, "the tracer inputs"), o.cell);
        }
        say(progress,
            "binning on " + std::to_string(grid.cells()) + " cells as the inputs are read");
        BinPieces binned(grid, names, size, bin);
        read_tracer_inputs(o, names, shares, binned, true, &summary.inputs, &g.diameters,
                           "reading and binning", progress, stop);
        g.sums = binned.take_sums();
        say(progress, "binned " + std::to_string(binned.locations()) + " locations in " +
                          std::to_string(binned.paths()) + " paths");
    }
    g.sums.volume_share = shares;
    return g;
}

Gathered gather_snapshots(const FieldsRunOptions& o, FieldsRunSummary& summary,
                          const std::function<void(const std::string&)>& progress,
                          const std::atomic<bool>* stop) {
    Gathered g;
    SnapshotSourceOptions so;
    so.transform = o.tracer.transform;
    so.dump_timestep_s = o.tracer.dump_timestep_s;
    so.type_names = o.type_names;
    ParticleFrame frame;
    Grid grid;
    if (o.bounds) {
        grid = make_grid(*o.bounds, o.cell);
    } else {
        say(progress, "reading the snapshots for their extent");
        auto first = open_snapshot_source(o.snapshots, so);
        Extent e;
        while (first->next(frame)) {
            for (std::size_t i = 0; i < frame.size(); ++i)
                e.add(frame.x[i], frame.y[i], frame.z[i], 0.5 * frame.diameter[i]);
            check_stop(stop);
        }
        grid = make_grid(e.bounds(o.cell, o.snapshots.front()), o.cell);
    }
    auto source = open_snapshot_source(o.snapshots, so);
    const std::vector<std::string> names = source->species_names();
    g.sums =
        CellSums(grid, WeightKind::solid_volume, names, std::vector<double>(names.size(), 1.0));
    std::vector<double> diameter_sum(names.size(), 0.0), count(names.size(), 0.0);
    double particle_volume_sum = 0.0, particles = 0.0;
    const SnapshotOptions add{8, o.threads};
    while (source->next(frame)) {
        add_snapshot(g.sums, frame, add);
        for (std::size_t i = 0; i < frame.size(); ++i) {
            const double r = 0.5 * frame.diameter[i];
            diameter_sum[frame.species[i]] += frame.diameter[i];
            count[frame.species[i]] += 1.0;
            particle_volume_sum += 4.0 / 3.0 * std::numbers::pi * r * r * r;
            particles += 1.0;
        }
        ++summary.frames;
        summary.particles = frame.size();
        if (summary.frames % 20 == 0)
            say(progress, std::to_string(summary.frames) + " frames of " +
                              std::to_string(source->frames_total()) + " added");
        check_stop(stop);
    }
    if (summary.frames == 0) throw core::InputError(source->name() + ": no frame of particles");
    for (std::size_t s = 0; s < names.size(); ++s)
        if (count[s] > 0) g.diameters[names[s]] = diameter_sum[s] / count[s];
    g.particles_per_cell =
        snapshot_particles_per_cell(g.sums, summary.frames, particle_volume_sum, particles);
    return g;
}

}  // namespace

FieldsRunSummary run_fields(const FieldsRunOptions& o, core::OutputGroup& outputs,
                            const std::function<void(const std::string&)>& progress,
                            const std::atomic<bool>* stop) {
    if (o.output.empty()) throw core::ParameterError("output: the output file is needed");
    if (!(o.cell > 0.0) || !std::isfinite(o.cell))
        throw core::ParameterError("cell size " + number(o.cell) + " mm: must be > 0 mm");
    const bool tracers = !o.inputs.empty() || !o.species.empty();
    if (tracers && !o.snapshots.empty())
        throw core::ParameterError(
            "give either tracer inputs (inputs, species) or snapshots, not both (compare the "
            "fields of each instead)");
    if (!tracers && o.snapshots.empty())
        throw core::ParameterError(
            "no input: give tracer inputs (locations or tracks: inputs, species) or snapshots");
    if (o.lacey_particles != 0.0 && !(o.lacey_particles > 1.0))
        throw core::ParameterError("particles per cell for the Lacey index " +
                                   number(o.lacey_particles) + ": must be > 1");

    FieldsRunSummary summary;
    Gathered g = tracers ? gather_tracers(o, summary, progress, stop)
                         : gather_snapshots(o, summary, progress, stop);
    CellSums& sums = g.sums;
    if (sums.species.size() >= 2)
        move_species_first(sums, small_species(sums.species_names, o.small, g.diameters));
    else if (!o.small.empty())
        small_species(sums.species_names, o.small, g.diameters);  // an unknown name: an error
    check_stop(stop);

    say(progress, "deriving the fields, projections and profiles");
    FieldsFile& f = summary.result;
    f = field_maps(sums, DeriveOptions{o.min_samples});
    f.provenance = o.provenance;
    if (sums.has_velocity) {
        if (const auto layer = flowing_layer(f.projections.at("xy")))
            f.indices.flowing_layer_angle =
                layer->descends_towards_plus_x ? layer->angle_deg : -layer->angle_deg;
    }

    double n = o.lacey_particles;
    if (n == 0.0 && !tracers && g.particles_per_cell > 1.0) n = g.particles_per_cell;
    const MixingIndices m = mixing_indices(sums, MixingOptions{n, o.min_samples});
    f.indices.axial_centre_of_mass = m.axial_centre;
    if (sums.species.size() == 2) {
        if (std::isfinite(m.intensity)) f.indices.intensity_of_segregation = m.intensity;
        if (n > 1.0 && std::isfinite(m.lacey)) {
            f.indices.lacey = m.lacey;
            f.indices.lacey_particles_per_sample = n;
        } else if (n == 0.0 && !tracers) {
            summary.lacey_missing = "no Lacey index: the cells hold " +
                                    number(g.particles_per_cell) +
                                    " particles on average, too few for a mixture's sample; use "
                                    "larger cells or state the particles per cell";
        } else if (n == 0.0) {
            summary.lacey_missing =
                "no Lacey index: it needs the particles per cell, which a tracer cannot tell; "
                "state the particles per cell";
        }
    }
    if (f.fields.outside_fraction > 0.0)
        summary.notes.push_back(number(100.0 * f.fields.outside_fraction) + " % of the " +
                                (tracers ? "tracer time" : "solid volume") +
                                " fell outside the grid (not in any cell)");
    check_stop(stop);

    // Staged: nothing appears under these names until the caller commits `outputs`.
    outputs.write([&] {
        say(progress, "writing " + o.output);
        const std::string h5 = outputs.stage(o.output);
        write_fields_file(h5, f);
        summary.files.push_back(o.output);
        check_stop(stop);
        const std::string xdmf = xdmf_path_for(o.output);
        write_xdmf(outputs.stage(xdmf), h5, f.fields);
        summary.files.push_back(xdmf);
    });
    check_stop(stop);
    return summary;
}

}  // namespace peptkit::fields
