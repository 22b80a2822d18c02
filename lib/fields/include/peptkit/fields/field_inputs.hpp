// The tracer inputs of pept-fields, read into tracer paths (tracer_path.hpp) in the drum frame
// with velocities and a species each.
//
// What an input is, and the reader that takes it, is its entry in the table of tracer inputs
// (tracer_input_formats.hpp):
// - a locations file of pept-locate (CSV or HDF5 /locations, location_reader.hpp), one tracer:
//   locations over max_error dropped, split at gaps over max_gap, paths shorter than
//   min_points dropped (path_filters.hpp), velocities fitted (velocity_fit.hpp); a labelled
//   file (PEPT-ML) is one tracer per label, its locations labelled -1 (in no track) dropped;
// - a sim-tracer H5MD file (docs/formats.md, "Simulation output"): every tracer of
//   /particles/tracers/position, or those chosen; species from /particles/tracers/species
//   named by /parameters/species_name; velocities from /particles/tracers/velocity when the
//   file has them (else, or with refit_velocity, fitted); split at gaps over max_gap;
// - a LIGGGHTS dump (liggghts_dump.hpp): the particle of the id chosen, times from the steps
//   and the timestep given; velocities from vx vy vz when present (else fitted).
// Then the rigid transform (frame_transform.hpp) takes positions and velocities to the drum
// frame. Order: filters, velocities, transform (the fit commutes with a rigid transform).
//
// Species: every path carries an index into the run's list of species names, which the
// readers extend (species_index): the species given for the file, or for H5MD tracers the
// file's own, or "tracer" for a locations file or a dump given without one. The tracers of a
// labelled file take the species their label is mapped to (label_species), else each its own
// ("label K") with species_per_label, else the file's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/fields/frame_transform.hpp"
#include "peptkit/fields/path_filters.hpp"
#include "peptkit/fields/path_piece.hpp"
#include "peptkit/fields/tracer_path.hpp"
#include "peptkit/fields/velocity_fit.hpp"

namespace peptkit::fields {

struct TracerInputFormat;  // tracer_input_formats.hpp

// A species input NAME=FILE[:VOLUME_SHARE] (pept-fields' --species): the share is taken from
// after the last ':' when that is a number (so FILE may hold ':'). Throws ParameterError naming
// `what` (a program names its option there) for an empty name or file, or a share that is not a
// positive finite number.
struct SpeciesOption {
    std::string name;
    std::string file;
    std::optional<double> volume_share;
};
SpeciesOption parse_species_option(const std::string& text, const std::string& what = "species");

// The index of `name` in `names`, appended when absent.
std::size_t species_index(std::vector<std::string>& names, const std::string& name);
// `species` when given, else the index of "tracer" (appended when absent).
std::size_t default_species(std::optional<std::size_t> species, std::vector<std::string>& names);

struct TracerInputOptions {
    PathFilterOptions filter;
    VelocityFitOptions fit;
    FrameTransform transform;
    std::vector<std::size_t> tracers;         // H5MD: 0-based tracers to read; empty: all
    std::optional<std::int64_t> particle_id;  // LIGGGHTS dump: the particle (needed)
    std::optional<double> dump_timestep_s;    // LIGGGHTS dump: s per step
    bool refit_velocity = false;              // fit even where the file has velocities
    std::vector<std::int32_t> labels;         // labelled locations: the labels read (empty: all)
    std::map<std::int32_t, std::string> label_species;  // labelled locations: label -> species
    bool species_per_label = false;  // labelled locations: an unmapped label is species "label K"
};

// The species of labels (pept-fields' --label-species): "each" (species_per_label), or
// LABEL=NAME items (comma-separated) into options.label_species. Throws ParameterError for
// anything else, naming `what` and the item.
void parse_label_species(const std::string& text, TracerInputOptions& options,
                         const std::string& what = "label species");

struct TracerInputReport {
    std::string file;
    const TracerInputFormat* format = nullptr;  // the input's entry (tracer_input_formats.hpp)
    std::size_t tracers = 0;            // tracers read from the file (labels of a labelled one)
    std::size_t unlabelled = 0;         // labelled locations files: locations in no track (-1)
    PathFilterReport paths;             // locations read, dropped, splits, paths kept
    VelocityFitReport fit;              // velocities fitted (0 when all came from the file)
    bool velocities_from_file = false;  // the file's velocities were used
};

// Reads one input and appends its paths to `paths`. `species`: the index (into
// `species_names`, which must hold it) every path gets; without it, H5MD tracers get their
// file's species and other inputs the species "tracer", looked up in (or appended to)
// `species_names`. Throws InputError for unknown or unreadable files, missing datasets, a file
// that yields no path of min_points locations, and ParameterError for bad options.
TracerInputReport read_tracer_paths(const std::string& path, std::optional<std::size_t> species,
                                    std::vector<std::string>& species_names,
                                    const TracerInputOptions& options,
                                    std::vector<TracerPath>& paths);

// The same, handing the paths to `sink` as they are made: whole, or in the sink's pieces (a
// locations file is cut as it is read, so that memory stays bounded whatever its length; other
// inputs are read whole and handed on whole), each piece with velocities at its own samples
// (the whole path's, bit for bit) and in the drum frame. With `velocities` false no velocity is
// fitted (a pass that needs the positions only, such as the grid's extent; the file's
// velocities, if any, are still transformed). The sink gets pieces in path order, several paths
// possibly interleaved (a labelled file's tracers). The pieces need context (PieceSize) of at
// least the velocity window less one: ParameterError otherwise. Errors as read_tracer_paths'
// (a file yielding no path throws after the sink has taken nothing).
TracerInputReport stream_tracer_paths(const std::string& path, std::optional<std::size_t> species,
                                      std::vector<std::string>& species_names,
                                      const TracerInputOptions& options, PathSink& sink,
                                      bool velocities = true);

}  // namespace peptkit::fields
