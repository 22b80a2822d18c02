// The fields (field_set.hpp) from cell sums (cell_sums.hpp), over a 3D grid, a 2D projection
// or a 1D profile alike (projection.hpp sums the cells first; the fields come from the totals).
//
// With W_s the total weight of species s (inside the grid and out) and w_s,c its weight in
// cell c:
// - occupancy_c          = sum_s w_s,c / sum_s W_s            (sums to 1 with outside_fraction)
// - outside_fraction     = sum_s outside_s / sum_s W_s
// - species_occupancy_s,c = w_s,c / W_s                       (O_s, each species to its own total)
// - velocity_c = sum_s velocity_sum_s,c / sum_s w_s,c, speed_c likewise: the weight-weighted
//   means, NaN where sum_s samples_s,c < min_samples or the cell has no weight (and everywhere
//   when the sums have no velocities, CellSums::has_velocity);
// - phi_small_c, only with exactly two species, the first the small one:
//     tracer time:   phi_S = a_S O_S / (a_S O_S + a_L O_L), a the volume shares
//                    (CellSums::volume_share); by ergodicity one tracer's occupancy O is the
//                    probability density of any particle of its species, so a O is that
//                    species' solid volume density up to a common factor;
//     solid volume:  phi_S = V_S / (V_S + V_L), V each species' solid volume in the cell;
//   NaN where the denominator is 0 (neither species was seen). phi_S is not subject to
//   min_samples: a cell where one species alone was seen has phi_S 0 or 1.
#pragma once

#include <cstdint>

#include "peptkit/fields/cell_sums.hpp"
#include "peptkit/fields/field_set.hpp"

namespace peptkit::fields {

struct DeriveOptions {
    // Cells crossed by fewer segments (or particles, summed over species) than this get NaN
    // velocity and speed.
    std::uint64_t min_samples = 1;
};

// Throws ParameterError when the sums hold no weight at all (nothing to normalise by).
FieldSet derive_fields(const CellSums& sums, const DeriveOptions& options = {});

}  // namespace peptkit::fields
