// The plain-text table `sim-tracer analyse` prints on stdout (docs/analysis.md, "The table"):
// one quantity per line, its name in a left column padded to a common width and its value (with
// its unit, error and what it was measured over) after it. Rows: the record; f_rot; the dominant
// frequency over f_rot with the resolution; sigma / <E> overall and max/min and sigma / <E> per
// revolution; the fit's A, theta_0 (degrees), r and residual RMS, overall and per revolution;
// the secondary maxima and the first peak's ratio, with the verdicts; each species' centre of
// mass drift per revolution; R(final) / R(0) from the snapshots and from the observables; the
// radial index of each section at the last snapshot; the cross-check of the counts.
#pragma once

#include <string>

#include "peptkit/sim_analysis/analysis_run.hpp"

namespace peptkit::sim_analysis {

std::string analysis_table(const Analysis& a);

}  // namespace peptkit::sim_analysis
