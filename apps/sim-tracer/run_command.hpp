// `sim-tracer run`: a DEM scenario (TOML) in, its H5MD tracks, snapshots and observables out,
// through peptkit::sim::run_scenario; with --lors, the tracers' synthetic LOR file too, through
// the scanner model in the same run (as `sim-tracer lors` on the H5MD file).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "lors_command.hpp"

namespace peptkit::sim_tracer {

struct RunCommand {
    std::string scenario, output, lors, checkpoint, resume;
    std::optional<std::uint64_t> seed;
    std::optional<double> duration_s;
    double checkpoint_minutes = 10.0;
    int threads = 0;
    bool quiet = false;
    bool print = false;
    bool force = false;        // --force: past the limits of the run's size (run_size.hpp)
    bool keys = false;         // --keys: the scenario keys' reference
    LorsCommand lors_options;  // scanner, placement, physics and activity for --lors
};

CLI::App* add_run_command(CLI::App& app, RunCommand& c);
void run_run(RunCommand& c);

}  // namespace peptkit::sim_tracer
