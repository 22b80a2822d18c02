// The fields pept-fields writes (docs/formats.md, "Fields"), derived from cell sums
// (cell_sums.hpp, derive_fields.hpp) over a 3D grid, a 2D projection or a 1D profile (a grid
// with one cell along the axes summed over).
//
// - occupancy: the fraction of the total weight in each cell (sums to 1 over the grid plus the
//   outside; for tracers, the fraction of the total tracer time);
// - velocity (3 components) and speed: the weighted means; NaN where the cell has fewer than
//   the minimum samples;
// - phi_small: phi_S = w_S O_S / (w_S O_S + w_L O_L), O each species' occupancy normalised to
//   its own total (tracers; by ergodicity one tracer's occupancy is the probability density of
//   any particle of its species), w its share of the solid volume; for snapshots O is the
//   species' solid volume and w = 1. NaN where neither was seen; present only with two species
//   (the first one given is the small one).
// - per species occupancy, kept for the indices (mixing.hpp) and the comparison.
#pragma once

#include <string>
#include <vector>

#include "peptkit/fields/grid.hpp"

namespace peptkit::fields {

struct FieldSet {
    Grid grid;
    std::vector<std::string> species_names;
    std::vector<double> occupancy;                       // per cell
    std::vector<double> velocity;                        // 3 per cell
    std::vector<double> speed;                           // per cell
    std::vector<double> phi_small;                       // per cell; empty with one species
    std::vector<std::vector<double>> species_occupancy;  // per species, per cell
    double outside_fraction = 0.0;                       // of the total weight, outside the grid
};

}  // namespace peptkit::fields
