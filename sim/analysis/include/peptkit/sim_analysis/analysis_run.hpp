// `sim-tracer analyse`: the Letter's observables from a run's H5MD file (docs/analysis.md), each
// part in its own header:
//   E(t) (run_file.hpp: translational when the file has it)
//     -> its spectrum and dominant frequency (spectrum.hpp), in units of the rotation frequency
//        f_rot = omega / 2 pi;
//     -> its relative amplitude per revolution and overall (amplitude.hpp);
//     -> the model A / cos^2(phi) fitted over the record and per revolution (cos2_fit.hpp);
//     -> the structure of its peaks per period (peak_structure.hpp);
//   the snapshots and observables -> centres of mass, counts per section, R(t) / R(0) and the
//     radial index (segregation_series.hpp).
// E(t) is taken from t = `start` (0 by default: the end of settling, when the drum starts to
// turn and the bed to flow). The order n of the cross-section: given, or that of the drum's polygon
// and star sections when they share one, or else that of the chosen section; without one (circles,
// meshes) there is no fit and no peak structure (a note says so).
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "peptkit/sim_analysis/amplitude.hpp"
#include "peptkit/sim_analysis/cos2_fit.hpp"
#include "peptkit/sim_analysis/peak_structure.hpp"
#include "peptkit/sim_analysis/revolutions.hpp"
#include "peptkit/sim_analysis/section_table.hpp"
#include "peptkit/sim_analysis/segregation_series.hpp"
#include "peptkit/sim_analysis/spectrum.hpp"

namespace peptkit::sim_analysis {

struct AnalysisOptions {
    double start = 0.0;  // s: E(t) before this (the bed's start from rest) is left out
    Detrend detrend = Detrend::linear;
    int padding = 8;
    double search_floor = 0.0;  // in units of f_rot; 0: 2 / T (spectrum.hpp)
    PeakOptions peaks;
    std::optional<int> order;  // the cross-section's n; none: from the scenario
    std::string section;       // the section of R; "": the first
};

struct RevolutionFit {
    Interval revolution;
    std::optional<Cos2Fit> fit;  // none when the revolution holds too few samples
};

struct Analysis {
    std::string input;
    double omega = 0.0;  // rad/s
    double f_rot = 0.0;  // Hz, omega / 2 pi
    std::string energy_dataset;
    bool translational = false;
    std::vector<double> time, energy;  // s, J (t >= options.start)
    double interval = 0.0;             // s

    AnalysisOptions options;
    Spectrum spectrum;
    EnergyAmplitude amplitude;

    int order = 0;  // 0: none
    std::string order_source;
    std::optional<Cos2Fit> fit;
    std::vector<RevolutionFit> revolution_fits;
    std::optional<PeakStructure> peaks;

    std::vector<std::string> species_names;
    std::vector<double> species_diameter;  // mm
    SectionTable sections;
    SegregationSeries segregation;

    // What the reader should know: the input's fallbacks and the parts left out, one each.
    std::vector<std::string> notes;
};

// Throws InputError for a file that is not a run's H5MD output or lacks what is needed (the
// kinetic energy; samples for a spectrum), ParameterError for options out of range.
Analysis analyse_run(const std::string& input, const AnalysisOptions& options);

}  // namespace peptkit::sim_analysis
