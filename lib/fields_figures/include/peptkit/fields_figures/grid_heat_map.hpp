// A plane of a fields grid (grid.hpp) as a heat map of the plot library (plot/heat_map.hpp):
// the cells of a projection, in mm, with the axis labels "x (mm)" etc., and optionally the
// in-plane components of a vector field as arrows.
//
//   plot::HeatMap m = heat_map_of(projection.grid, projection.speed, 0, 1);   // x across, y up
//   add_arrows(m, projection.grid, projection.velocity, 0, 1);
//   m.title = "Speed, x-y plane";  m.value_label = "speed (mm/ms)";
//   m.write_png("speed_xy.png", provenance);
#pragma once

#include <cstddef>
#include <vector>

#include "peptkit/fields/grid.hpp"
#include "peptkit/plot/heat_map.hpp"

namespace peptkit::fields_figures {

// The map of a field over a plane of `grid`: `horizontal` and `vertical` are the grid axes
// (0 x, 1 y, 2 z) across and up the figure; the third axis must have one cell (a projection,
// projection.hpp). `values` has grid.cells() entries. The axis labels become "x (mm)" etc.
// Throws ParameterError for equal or invalid axes, a third axis with more than one cell, or
// values of the wrong size.
plot::HeatMap heat_map_of(const fields::Grid& grid, const std::vector<double>& values,
                          int horizontal, int vertical);

// Adds arrows from a 3-component field (3 per cell of `grid`, as FieldSet::velocity): its
// components along `horizontal` and `vertical`. Same checks as heat_map_of, and the grid must
// have the map's shape.
void add_arrows(plot::HeatMap& map, const fields::Grid& grid, const std::vector<double>& vectors,
                int horizontal, int vertical, std::size_t every = 0);

}  // namespace peptkit::fields_figures
