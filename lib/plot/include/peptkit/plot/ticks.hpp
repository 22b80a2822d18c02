// The ticks of an axis: "nice" positions (steps of 1, 2 or 5 x 10^k, or the decades of a log
// axis) and their short labels; the charts' (chart.hpp) and the heat maps' (heat_map.hpp).
#pragma once

#include <string>
#include <vector>

namespace peptkit::plot {

// Tick positions at steps of 1, 2 or 5 x 10^k covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// Ticks for a log axis over [lo, hi] (lo > 0): the decades, and 2 and 5 times them when the
// range spans fewer than three decades.
std::vector<double> log_ticks(double lo, double hi);
// A short label for a tick value ("0.1", "20", "1e+06").
std::string tick_label(double v);

}  // namespace peptkit::plot
