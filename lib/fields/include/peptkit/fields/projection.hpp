// 2D projections and 1D profiles of cell sums: the sums added along one or two axes onto a
// grid with a single cell spanning the whole box along them, so that derive_fields.hpp gives
// the projected fields from the summed occupancies and velocity sums (the depth-averaged,
// weight-weighted means), never by averaging per-cell ratios.
//
// For summed axes A, the new cell (i, j, k) (index 0 on the axes of A) holds
//   weight'(i, j, k) = sum over the cells with the same indices off A of weight,
// and likewise velocity_sum, speed_sum and samples (the number of segment-cell or
// particle-cell crossings along the column); weight_total and weight_outside are unchanged, so
// occupancy' sums to 1 with the same outside fraction. The new grid keeps the origin; along A
// it has shape 1 and spacing the box's length. The array layout stays (nx, ny, nz), C order.
//
// Planes, named as the maps are drawn (horizontal axis first): xy sums along z (the drum's
// cross-section), zy along x (axial z against vertical y), xz along y. Profiles keep one axis
// and sum the other two.
#pragma once

#include <array>
#include <string>

#include "peptkit/fields/cell_sums.hpp"

namespace peptkit::fields {

enum class Plane { xy, zy, xz };

inline constexpr std::array<Plane, 3> planes{Plane::xy, Plane::zy, Plane::xz};

// "xy", "zy", "xz".
std::string plane_name(Plane plane);
// The axis a plane sums along: xy -> 2 (z), zy -> 0 (x), xz -> 1 (y).
int summed_axis(Plane plane);

// The sums added along the axes a with along[a] true.
CellSums sum_along(const CellSums& sums, const std::array<bool, 3>& along);
// The 2D projection onto `plane`.
CellSums project(const CellSums& sums, Plane plane);
// The 1D profile along `axis` (0 x, 1 y, 2 z): the other two axes summed. ParameterError for
// another axis.
CellSums profile(const CellSums& sums, int axis);

}  // namespace peptkit::fields
