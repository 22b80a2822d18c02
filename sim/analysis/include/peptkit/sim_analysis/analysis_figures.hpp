// The figures of `sim-tracer analyse --png DIR` (docs/analysis.md, "Figures"), as line charts of
// the fields layer (plot.hpp; Cairo PNG):
//   energy.png        E(t) and the fitted model A / cos^2(phi) (the Letter's Fig. 3), time in
//                     revolutions since the end of settling, E in mJ
//   spectrum.png      the power spectral density of E against f / f_rot (log scale), the
//                     dominant frequency marked
//   centre_of_mass.png  each species' axial centre of mass, z_s(t) - z_s(0) in mm (the
//                     Letter's Fig. 6 left)
//   number_ratio.png  R(t) / R(0) of the chosen section, from the snapshots and from the
//                     observables (the Letter's Fig. 6 right, against time)
//   radial_index.png  <r>_large / <r>_small of each section
// A figure with nothing to show (no fit: energy.png still shows E; E constant to rounding: no
// spectrum; one species: no R, no radial index; no snapshots: no radial index) is left out, and
// said in the notes.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <string>
#include <vector>

#include "peptkit/plot/chart.hpp"
#include "peptkit/sim_analysis/analysis_run.hpp"

namespace peptkit::sim_analysis {

struct NamedChart {
    std::string file;  // "energy.png"
    plot::Chart chart;
};

struct AnalysisCharts {
    std::vector<NamedChart> charts;
    std::vector<std::string> notes;  // the figures left out, and why
};

AnalysisCharts analysis_charts(const Analysis& a);

// The names of every file the figures of analysis_charts may take in their folder, whatever the
// run (each figure and its provenance file): checked against the input before any work, and an
// earlier run's not drawn again removed (core's output_plan.hpp, output_group.hpp).
std::vector<std::string> analysis_figure_files();

}  // namespace peptkit::sim_analysis
