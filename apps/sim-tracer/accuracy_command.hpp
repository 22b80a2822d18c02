// `sim-tracer accuracy`: the accuracy study of peptkit::forward (accuracy.hpp) for a list of
// activities and speeds; its Markdown table on stdout (and --table FILE), its figure with --png
// (accuracy_report.hpp); the table's file and the figure appear together or not at all.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "medium_options.hpp"
#include "peptkit/locate/birmingham.hpp"
#include "physics_options.hpp"
#include "scanner_options.hpp"

namespace peptkit::sim_tracer {

struct AccuracyCommand {
    ScannerOptions scanner;
    PhysicsOptions physics;
    MediumOptions medium;
    std::vector<double> activities{1.0, 10.0, 30.0}, speeds{0.1, 1.0};
    double radius = 40.0;
    double plane_offset = 0.0;
    std::size_t locations = 300;
    locate::BirminghamOptions locate;  // pept-locate's defaults: 200 LORs, fopt 0.5
    std::uint64_t seed = 1;
    std::string png, table;
    int threads = 0;
};

CLI::App* add_accuracy_command(CLI::App& app, AccuracyCommand& c);
void run_accuracy(const AccuracyCommand& c);

}  // namespace peptkit::sim_tracer
