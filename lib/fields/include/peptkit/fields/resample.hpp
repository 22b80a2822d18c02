// A field set moved onto another grid by the volumes in which the cells of the two grids
// overlap (for compare.hpp: B onto A's grid when the grids differ).
//
// With V(t, s) the volume common to target cell t and source cell s, and V(s) the volume of s:
//   - occupancy and each species' occupancy are fractions of the total weight per cell
//     (extensive): T(t) = sum_s O(s) V(t, s) / V(s), conservative: whatever of the source
//     grid lies inside the target grid keeps its total (first-order conservative remapping;
//     Jones, Mon. Weather Rev. 127 (1999) 2204, for the idea);
//   - velocity, speed and phi_small are means (intensive): T(t) = sum_s f(s) V(t, s) /
//     sum_s V(t, s), over the source cells where f is finite (the overlap-volume weighted mean;
//     not weighted by the occupancy, so that a NaN-free source gives the plain volume mean).
// A target cell that overlaps no source cell is NaN in every field (the source knows nothing
// there); an intensive field is also NaN where no overlapping source cell has a finite value.
// The overlap is separable: V(t, s) is the product of the overlaps of the cell intervals on x,
// y and z. Along a `whole_axes` axis (both grids one cell: the summed axis of a projection or a
// profile) every source cell counts whole, whatever the two extents.
//
// outside_fraction becomes the source's plus the occupancy of the source cells outside the
// target grid.
#pragma once

#include <array>

#include "peptkit/fields/field_set.hpp"

namespace peptkit::fields {

FieldSet resample(const FieldSet& source, const Grid& target,
                  const std::array<bool, 3>& whole_axes = {false, false, false});

}  // namespace peptkit::fields
