// `sim-tracer lors`: a track in, the LOR file a scanner would record (with its truth) out,
// through peptkit::forward::simulate_stream.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "physics_options.hpp"
#include "scanner_options.hpp"

namespace peptkit::sim_tracer {

struct LorsCommand {
    std::string tracks, output;
    ScannerOptions scanner;
    PhysicsOptions physics;
    double activity = 10.0;
    std::uint64_t seed = 1;
    std::optional<double> duration_s;
    std::optional<std::size_t> tracer;
    std::optional<double> dump_timestep_s;
    double chunk_ms = 20.0;
    int threads = 0;
    bool quiet = false;
    bool print_scanner = false;
};

CLI::App* add_lors_command(CLI::App& app, LorsCommand& c);
void run_lors(const LorsCommand& c);

}  // namespace peptkit::sim_tracer
