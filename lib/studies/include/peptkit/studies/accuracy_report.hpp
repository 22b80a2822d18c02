// The report of an accuracy study (accuracy.hpp): a Markdown table with one row per case, and
// a chart of the RMS error per axis against the activity, three series (x, y, z) per speed
// (log activity axis).
//
//   | activity (MBq) | speed (m/s) | LOR/s | sample (ms) | locations | RMS error (mm) | ...
//   |---|---|---|---|---|---|---|---|---|---|---|---|---|---|
//   | 10 | 1 | 31250 | 6.40 | 301 | 0.812 | 0.701 | 1.530 | 0.35 | 0.36 | 0.64 | ... |
//
// The columns: activity, speed, LOR rate, sample duration, locations compared, RMS 3D error,
// its median and 95th percentile, then RMS x, y, z and bias x, y, z (location - track). Numbers
// as `sim-tracer accuracy` has always printed them: activity and speed %g, LOR/s %.0f, sample
// duration %.2f, errors %.3f (mm).
#pragma once

#include <string>
#include <vector>

#include "peptkit/plot/chart.hpp"
#include "peptkit/studies/accuracy.hpp"

namespace peptkit::studies {

// The Markdown table of the cases, in the order given.
std::string accuracy_table(const std::vector<AccuracyResult>& results);

// The figure: for each speed (in the order the speeds first appear) the RMS error along x, y
// and z against activity; the title names the locating options, the scanner (its --scanner
// name; "forte" shown as "ADAC Forte"), the circle's radius and its plane when off the middle.
plot::Chart accuracy_chart(const std::vector<AccuracyResult>& results,
                           const AccuracyOptions& options, const std::string& scanner_name);

}  // namespace peptkit::studies
