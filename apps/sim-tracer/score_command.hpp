// `sim-tracer score`: the error of located positions against the track they came from, placed
// in the scanner as `sim-tracer lors` placed it. One tracer: peptkit::studies::track_error, one
// line of key=value (mm) on stdout. Several tracers (several TRACKS, or an H5MD file of several, as
// `sim-tracer lors` combined them; or --per-tracer): peptkit::studies::multi_track_score, each
// label matched to the tracer it follows, one line per tracer and a line of totals.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scanner_options.hpp"

namespace peptkit::sim_tracer {

struct ScoreCommand {
    std::string locations;
    std::vector<std::string> tracks;
    ScannerOptions scanner;
    std::vector<std::size_t> tracer;  // --tracer K[,K...]
    double between_mm = 5.0;
    double bin_ms = 10.0;
    bool per_tracer = false;
};

CLI::App* add_score_command(CLI::App& app, ScoreCommand& c);
void run_score(const ScoreCommand& c);

}  // namespace peptkit::sim_tracer
