// A 1D profile of pept-fields (a grid with one cell on the two other axes, projection.hpp) as a
// line chart (plot/chart.hpp): the cell centres along the axis (mm) against the values, one series
// per field or species, lines broken where a value is NaN (no data), the horizontal axis
// spanning exactly the grid.
//
//   plot::Chart c = profile_chart(profile.grid, 2, {{"phi_S", profile.phi_small}});
//   c.title = "Axial profile";  c.y.label = "phi_S";  c.y.min = 0;  c.y.max = 1;
//   c.write_png("phi_z.png", 800, 560, provenance);
#pragma once

#include <string>
#include <vector>

#include "peptkit/fields/grid.hpp"
#include "peptkit/plot/chart.hpp"

namespace peptkit::fields_figures {

struct ProfileSeries {
    std::string label;
    std::vector<double> values;  // one per cell of the profile's grid
};

// Throws ParameterError for an axis other than 0, 1, 2, a grid with more than one cell on
// another axis, no series, or a series of the wrong size.
plot::Chart profile_chart(const fields::Grid& grid, int axis,
                          const std::vector<ProfileSeries>& series);

}  // namespace peptkit::fields_figures
