// A heat map of values on a regular 2D lattice as a PNG figure for a paper: one value per cell
// (NaN: no data), cells drawn as exact pixel-aligned rectangles at the same scale (pixels per
// mm) on both axes, axes in mm with nice ticks (ticks.hpp), axis labels, a title, a colour bar
// with its label, NaN cells in a neutral grey named "no data" under the colour bar, and
// optionally arrows (a vector per cell).
//
//   HeatMap m;
//   m.x0 = -40;  m.y0 = -40;  m.dx = m.dy = 2;  m.nx = m.ny = 40;  m.values = speeds;
//   m.title = "Speed, x-y plane";  m.value_label = "speed (mm/ms)";
//   m.write_png("speed_xy.png", provenance);
//
// (The maps of a fields file's grid: peptkit_fields_figures' grid_heat_map.hpp.)
// Colours: palette.hpp; a value v maps to t = (v - min) / (max - min), clamped, with
// [min, max] the fixed range when given (so that two maps compare), otherwise the finite data's
// range (for the diverging scale, symmetric about 0: [-m, m], m the largest |v|).
//
// Arrows: one per drawn cell (every `arrow_every`-th cell along each axis, starting from the
// cell nearest the centre of each block of cells), centred on the cell, pointing along (u, v)
// in the map's axes; lengths proportional to the in-plane magnitude, the longest drawn
// 0.9 x arrow_every cells long; cells with a NaN component or no value are skipped, and so are
// arrows shorter than 1.5 points (too short to show a direction). Arrows are black over light
// cells and white over dark ones (L* < 50), so that they read on every colour of the map.
// A colour bar whose labels would be very small or large numbers (below 0.01, from 10^4) shows
// them in units of a power of ten named in its label: "occupancy (x10^-4)".
//
// Labels may carry subscripts and superscripts: "phi_S", "v_{xy}", "mm^3" (a single character
// after _ or ^, or a group in braces). UTF-8 text ("φ_S") is drawn with the system's sans-serif
// font (fontconfig).
//
// Without Cairo (PEPTKIT_HAVE_CAIRO undefined) write_png throws OutputError.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/plot/palette.hpp"

namespace peptkit::plot {

// Where the figure's parts lie in the image, in pixels from the top-left corner (x right,
// y down): returned by write_png, so that callers and tests can find a cell.
struct HeatMapLayout {
    int width = 0, height = 0;  // the image
    // The map's area: the cells' rectangle, [plot_left, plot_right) x [plot_top, plot_bottom).
    int plot_left = 0, plot_top = 0, plot_right = 0, plot_bottom = 0;
    double pixels_per_mm = 0.0;  // the same on both axes
    // Cell (i, j) covers the pixels [column_edges[i], column_edges[i + 1]) across and
    // [row_edges[j + 1], row_edges[j]) down (row 0 at the bottom).
    std::vector<int> column_edges, row_edges;
    // The colour bar, [bar_left, bar_right) x [bar_top, bar_bottom): its bottom row has the
    // colour of value_min, its top row that of value_max.
    int bar_left = 0, bar_top = 0, bar_right = 0, bar_bottom = 0;
    double value_min = 0.0, value_max = 0.0;  // the colour range used
    bool nan_key = false;                     // the "no data" key is drawn (some cell is NaN)
    int nan_key_x = 0, nan_key_y = 0;         // the centre of its grey swatch
};

struct HeatMap {
    std::string title;
    std::string x_label = "x (mm)", y_label = "y (mm)";
    std::string value_label;  // the colour bar's label: "occupancy", "phi_S", "speed (mm/ms)"

    // The cells: column i (along the horizontal axis) and row j (upwards) span
    // [x0 + i dx, x0 + (i + 1) dx] x [y0 + j dy, y0 + (j + 1) dy] (mm).
    double x0 = 0.0, y0 = 0.0;
    double dx = 1.0, dy = 1.0;
    std::size_t nx = 0, ny = 0;
    std::vector<double> values;  // nx * ny; cell (i, j) at i * ny + j (C order of an (nx, ny)
                                 // array); NaN: no data

    ColourScale scale = ColourScale::viridis;
    std::optional<double> min, max;  // a fixed colour range (both or either)

    // Optional arrows: the components along the horizontal and vertical axes per cell (same
    // layout as values; empty: no arrows).
    std::vector<double> arrow_u, arrow_v;
    std::size_t arrow_every = 0;  // draw every k-th cell; 0: chosen so about 25 fit across

    // Writes the figure atomically (temporary name, then renamed), its provenance (if not
    // empty) beside it as PATH's .provenance.txt. `plot_size`: the longer side of the map's
    // area in points; `scale`: pixels per point (2 gives sharp figures for print).
    // Throws ParameterError for an empty map, values or arrows of the wrong size, no finite
    // value, a cell size <= 0 or a corner that is not finite, an empty or inverted fixed
    // range; OutputError if the file cannot be written.
    HeatMapLayout write_png(const std::string& path, const std::string& provenance = {},
                            double plot_size = 300.0, double scale = 2.0) const;
};

}  // namespace peptkit::plot
