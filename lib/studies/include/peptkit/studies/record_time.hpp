// How long must one record? The maps of a PEPT experiment (pept-fields' fields from located
// tracers) against a reference made of the same flow (the Eulerian truth: a simulation's
// all-particle snapshots, or its true tracks), for growing recording times and tracer counts.
//
// The inputs are recordings, one file per tracer (pept-locate locations, or anything
// pept-fields reads as one tracer), each of a species. For a tracer count k and a recorded
// time T, the map is made from the first k recordings of every species (all of a species
// that has fewer), each cut to [t0, t0 + T] with t0 its own first time: k tracers recorded
// together for T. Paths are read once (filters, velocity fit and the frame as pept-fields
// applies them, field_inputs.hpp); cutting keeps a path's points with t <= t0 + T (its
// velocities with them) and drops what is left with fewer than two. Each map is binned on the
// reference's 3D grid, so no resampling is needed, and compared with it (compare.hpp: L1, L2,
// correlation per field over the cells where both are finite).
//
// Defaults: the tracer counts 1, 2, 4, ... up to the largest species' recordings (and that
// count); the times T_max / 32, / 16, ..., T_max with T_max the shortest recording's span.
//
// L1 is taken over the cells where both maps are finite; a short recording leaves cells of the
// reference unvisited, which L1 alone does not see: each entry also has its coverage, the
// cells compared over the reference's own finite cells of that field.
//
// The answer per field and tracer count: the shortest T of the study from which L1 stays
// below a threshold and the coverage at or above a minimum (at that T and every longer one), or
// none.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/fields/compare.hpp"
#include "peptkit/fields/field_inputs.hpp"
#include "peptkit/fields/fields_file.hpp"
#include "peptkit/plot/chart.hpp"

namespace peptkit::studies {

struct RecordTimeOptions {
    std::vector<fields::SpeciesOption> recordings;  // one tracer each, NAME=FILE[:SHARE]
    fields::TracerInputOptions tracer;              // filters, velocity fit, frame
    std::vector<std::size_t> tracer_counts;         // per species; empty: the defaults
    std::vector<double> durations_ms;               // recorded times T; empty: the defaults
    std::string small;              // phi_S's small species (empty: the first named)
    std::uint64_t min_samples = 1;  // below: velocity and speed NaN (derive_fields.hpp)
    int threads = 0;
};

// One map of the study against the reference.
struct RecordTimePoint {
    std::size_t tracers = 0;    // per species (k)
    double duration_ms = 0.0;   // T
    std::size_t locations = 0;  // binned, all species
    std::vector<fields::FieldDifference> fields;
    std::vector<double> coverage;  // per entry of `fields`: its cells / the reference's
    // The entry of `field` ("fields/phi_small", "profiles/z/phi_small", ...), or nullptr.
    const fields::FieldDifference* find(const std::string& field) const;
};

struct RecordTimeStudy {
    std::vector<std::string> species;        // as binned, the small one first
    std::vector<std::size_t> recordings;     // per species
    std::vector<std::size_t> tracer_counts;  // as run, ascending
    std::vector<double> durations_ms;        // as run, ascending
    std::vector<RecordTimePoint> points;     // for each count, each duration
    std::vector<std::string> notes;          // what the user should know
};

// Runs the study against `reference`. Throws ParameterError for bad options (naming them:
// recordings, tracer counts, durations), InputError for unreadable recordings; Interrupted
// (core's interrupt.hpp) between maps when `stop` is set.
RecordTimeStudy record_time(const fields::FieldsFile& reference, const RecordTimeOptions& options,
                            const std::function<void(const std::string&)>& progress = {},
                            const std::atomic<bool>* stop = nullptr);

// The shortest duration of the study for `tracers` (ms) from which the L1 of `field` stays below
// `threshold` with a coverage of at least `min_coverage`, or nothing: never, or the field was
// not compared.
std::optional<double> time_below(const RecordTimeStudy& study, const std::string& field,
                                 std::size_t tracers, double threshold, double min_coverage = 0.9);

// Tab-separated, a header line then one line per point and field compared: tracers,
// duration_s, tracer_time_s (k T, per species), locations, field, unit, l1, l2, correlation,
// cells, coverage.
std::string record_time_table(const RecordTimeStudy& study);

// L1 of `field` against the recorded time (s, log axis), one series per tracer count, and the
// threshold as a line of its own (no markers) when > 0. Throws ParameterError when no point
// compared the field.
plot::Chart record_time_chart(const RecordTimeStudy& study, const std::string& field,
                              double threshold);

}  // namespace peptkit::studies
