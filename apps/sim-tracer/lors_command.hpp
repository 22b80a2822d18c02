// `sim-tracer lors`: a track in, the LOR file a scanner would record (with its truth) out,
// through peptkit::studies::record_tracks. Several track files are several tracers recorded
// at once (peptkit::core::CombinedTrackReader: tracers in file order, on the union of the files'
// sample times, over their common span).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "medium_options.hpp"
#include "physics_options.hpp"
#include "scanner_options.hpp"

namespace peptkit::sim_tracer {

struct LorsCommand {
    std::vector<std::string> tracks;
    std::string output;
    ScannerOptions scanner;
    PhysicsOptions physics;
    MediumOptions medium;
    std::vector<double> activity{10.0};  // one for every tracer, or one per tracer
    std::uint64_t seed = 1;
    std::optional<double> duration_s;
    std::vector<std::size_t> tracer;  // --tracer K[,K...]
    std::optional<double> dump_timestep_s;
    double chunk_ms = 20.0;
    int threads = 0;
    bool quiet = false;
    bool print_scanner = false;
};

CLI::App* add_lors_command(CLI::App& app, LorsCommand& c);
void run_lors(const LorsCommand& c);

}  // namespace peptkit::sim_tracer
