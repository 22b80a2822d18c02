// The figures' palettes: the colour maps of heat maps (a value in [0, 1] -> a colour, and the
// colour of "no data") and the colours of a chart's series.
//
// viridis: the perceptually uniform sequential map of van der Walt & Smith (matplotlib 2.0,
// 2015; designed in CAM02-UCS, Luo, Cui & Li 2006; released CC0). We keep 18 samples of it,
// taken at every 15th entry (t = 0, 15/255, ..., 1) of its published 256-entry definition and
// rounded to 4 decimals, and interpolate linearly between them in CIELAB (D65, colour.hpp).
// Against all 256 published entries the largest difference is Delta E*ab = 0.88 (below the just
// noticeable difference of about 2.3), and L* rises almost linearly from 15.0 to 90.9, so equal
// steps of the value look like equal steps of colour, also in grey-scale print and to readers
// with red-green colour vision deficiency.
//
// diverging: for signed differences (compare mode), defined here: blue (L* 40) through a
// near-white neutral (L* 96) to red (L* 40), each half a straight line in CIELAB, so that L*
// changes at the same rate on both sides and the middle (0) is the lightest.
//
// Series: the colour-blind-friendly palette of Okabe & Ito (2008), eight colours in turn.
#pragma once

#include <cstddef>

#include "peptkit/plot/colour.hpp"

namespace peptkit::plot {

enum class ColourScale { viridis, diverging };

// t is clamped to [0, 1] (0: the low end). A NaN t gives nan_colour(scale).
Rgb viridis(double t);
Rgb diverging(double t);
Rgb colour_at(ColourScale scale, double t);

// The colour of cells without data: a neutral grey that no value of the map takes (light grey
// for viridis, whose colours are all saturated; mid grey for the diverging map, whose middle is
// near-white).
Rgb nan_colour(ColourScale scale);

// The colour of a chart's k-th series (Okabe & Ito), repeating after eight.
Rgb series_colour(std::size_t k);

}  // namespace peptkit::plot
