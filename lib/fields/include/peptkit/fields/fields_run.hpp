// pept-fields from end to end: inputs -> tracer paths (or all-particle frames) -> cell sums ->
// fields, projections, profiles and indices -> OUT.h5 with its .xdmf. The figures are drawn
// after it from the result (peptkit_fields_figures' field_figures.hpp), by the caller.
//
// Two sources, one at a time:
// - tracers: locations files from pept-locate, sim-tracer H5MD files (their tracers, species
//   and velocities) and LIGGGHTS dumps (one particle), each either of the species stated with
//   --species NAME=FILE[:SHARE] or, as a bare INPUT, of the species the file names (H5MD) or of
//   the species "tracer". Locations are filtered (--max-error), split at gaps (--max-gap),
//   moved into the drum frame (--origin, --rotate) and given velocities by the sliding
//   polynomial fit (velocity_fit.hpp); the tracer time is then spread over the cells crossed
//   (bin_paths.hpp);
// - snapshots (--snapshots): every particle of every frame of a sim-tracer H5MD file or of
//   LIGGGHTS dumps, each sphere's volume spread over the cells it overlaps (snapshot_sums.hpp).
// The grid: cells of `cell` mm over `bounds`, or over the data's extent (grid.hpp). The small
// species of phi_S is `small` when given; otherwise, for sources that state diameters (H5MD
// files, snapshots), the one of the smallest diameter; otherwise the first given. With two
// species the Lacey index needs n, the particles per cell: `lacey_particles`, or, for
// snapshots, the mean number of particles in the cells with solid (stated in the file).
//
// The outputs (OUT.h5 and OUT.xdmf) are written staged into an OutputGroup (core's
// output_group.hpp): they appear together, with whatever else the caller stages there (the
// figures), when the caller commits the group, after its last look at the stop flag, or not at
// all. Messages name parameters by their names here
// (cell size, output, inputs, species, snapshots); a program adds its flags.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/core/output_group.hpp"
#include "peptkit/fields/field_inputs.hpp"
#include "peptkit/fields/fields_file.hpp"
#include "peptkit/fields/grid.hpp"

namespace peptkit::fields {

// The binning's block of segments in a run (BinOptions::block_segments).
inline constexpr std::size_t bin_block_segments = 4096;

struct FieldsRunOptions {
    std::vector<std::string> inputs;      // bare tracer inputs
    std::vector<std::string> species;     // --species NAME=FILE[:VOLUME_SHARE] texts
    std::vector<std::string> snapshots;   // --snapshots files (then no tracer input)
    std::string output;                   // OUT.h5 (the .xdmf goes beside it)
    double cell = 2.0;                    // mm
    std::optional<Bounds> bounds;         // mm; otherwise the data's extent
    TracerInputOptions tracer;            // filters, velocity fit, frame, tracer choice
    std::vector<std::string> type_names;  // LIGGGHTS types 1, 2, ... for snapshots
    std::string small;                    // the small species' name (empty: see above)
    std::uint64_t min_samples = 1;        // below: velocity and speed NaN
    double lacey_particles = 0.0;         // n; 0: estimated for snapshots, else not computed
    int threads = 0;
    // Tracer inputs are binned as they are read, in pieces of this many segments (a multiple of
    // bin_block_segments), so that memory stays bounded whatever the recordings' length; without
    // bounds the inputs are then read twice (the first time for the grid's extent). 0: every
    // path held whole and the inputs read once. The sums are the same either way (bit for bit
    // for unlabelled inputs; a labelled file's tracers, interleaved, to rounding).
    std::size_t stream_segments = std::size_t{1} << 18;
    // Without bounds, tracer inputs whose files hold at most this many bytes in all are read
    // once and their paths held whole (as stream_segments = 0: about 55 bytes a location, some
    // 1.4 times an HDF5 locations file's size, so up to about 750 MB by default) rather than
    // read twice; larger ones are streamed. 0: always streamed.
    std::uintmax_t hold_bytes = std::uintmax_t{512} << 20;
    std::string provenance;  // the program's provenance text (core's provenance.hpp)
};

struct FieldsRunSummary {
    std::vector<TracerInputReport> inputs;  // one per tracer input
    std::size_t frames = 0;                 // snapshots
    std::size_t particles = 0;              // in the last frame
    FieldsFile result;                      // what was written (the figures' source)
    std::vector<std::string> files;         // everything written (final names, staged)
    std::vector<std::string> notes;         // what the user should know
    // Why two species have no Lacey index ("" when they have one, or there are not two): the
    // text ends asking the user to state the particles per cell (lacey_particles), which a
    // program names its own way (a flag).
    std::string lacey_missing;
};

// Writes the outputs into `outputs`, staged; the caller commits them. Throws ParameterError for
// bad options (naming them), InputError for bad inputs, OutputError when a file cannot be
// written (naming its final path). `progress` gets a line per stage (may be empty); `stop`,
// when set, ends the run with Interrupted (core's interrupt.hpp) between stages and frames. On any
// throw the group holds no complete set: discarding it (its destructor) leaves nothing.
FieldsRunSummary run_fields(const FieldsRunOptions& options, core::OutputGroup& outputs,
                            const std::function<void(const std::string&)>& progress = {},
                            const std::atomic<bool>* stop = nullptr);

}  // namespace peptkit::fields
