// What every field is derived from: per cell and per species, the sums accumulated over the
// tracer time (or, for snapshots, over the solid volume) that falls in the cell.
//
// For tracer paths the weight of a cell is the time (ms) the tracer spent in it; for
// all-particle snapshots it is the solid volume (mm^3) in the cell summed over frames. The
// velocity sums are weight-weighted: sum of w * v, so the mean velocity of a cell is
// velocity_sum / weight. Projections and profiles (projection.hpp) add these sums along axes
// and derive the fields from the totals, never averaging ratios.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "peptkit/fields/grid.hpp"

namespace peptkit::fields {

// What the weights are.
enum class WeightKind {
    tracer_time,   // ms of tracer time (normalised per species when deriving occupancy)
    solid_volume,  // mm^3 of solid, summed over snapshot frames
};

// The sums of one species over a grid.
struct SpeciesSums {
    std::vector<double> weight;          // per cell
    std::vector<double> velocity_sum;    // per cell, 3 components (grid.hpp)
    std::vector<double> speed_sum;       // per cell
    std::vector<std::uint64_t> samples;  // per cell: segments (or particles) that touched it
    double weight_outside = 0.0;         // weight that fell outside the grid
    double weight_total = 0.0;           // all the weight, inside and out
};

struct CellSums {
    Grid grid;
    WeightKind kind = WeightKind::tracer_time;
    std::vector<std::string> species_names;  // one per entry of `species`
    std::vector<double> volume_share;        // w of phi_S per species (tracer_time only)
    std::vector<SpeciesSums> species;

    // Zeroed sums for the given species over `grid`.
    CellSums(Grid grid_, WeightKind kind_, std::vector<std::string> names,
             std::vector<double> shares);
    CellSums() = default;
    // Appends a species with zeroed sums (a reader that meets species as it goes); `share` as
    // the constructor checks it.
    void add_species(std::string name, double share);
    // Adds another set of sums over the same grid and species (ParameterError otherwise).
    void add(const CellSums& other);

    // Whether the velocity sums hold data: false for snapshot frames without velocities, in
    // which case derive_fields.hpp gives NaN velocity and speed everywhere.
    bool has_velocity = true;

  private:
    void zero(SpeciesSums& s) const;  // sized to the grid, all 0
};

}  // namespace peptkit::fields
