// `sim-tracer analyse SIM.h5 [-o OUT.h5] [--png DIR]`: the Letter's observables from a run's
// H5MD output, through peptkit::sim_analysis (docs/analysis.md): the spectrum of E(t), its
// 1/cos^2 fit and peak structure, and the axial and radial segregation. A plain-text table on
// stdout; the HDF5 file and the figures, when asked, appear together or not at all (core's
// output_group.hpp); the fallbacks taken for an older file, on stderr.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace peptkit::sim_tracer {

struct AnalyseCommand {
    std::string input, output, png, section, detrend = "linear";
    std::optional<int> order;
    double start = 0.0;  // s
    int padding = 8;
    double search_floor = 0.0;  // f_rot
    double prominence = 0.2, first_ratio = 1.2;
    bool quiet = false;
};

CLI::App* add_analyse_command(CLI::App& app, AnalyseCommand& c);
void run_analyse(const AnalyseCommand& c);

}  // namespace peptkit::sim_tracer
