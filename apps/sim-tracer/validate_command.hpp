// `sim-tracer validate`: the validation study of the DEM (dem_validation.hpp): the engine
// against its closed forms (free fall, bounces off a floor, a pentagon face and its mesh, the
// rebound ratio against e, sliding to rolling, an elastic gas, a collision). Its Markdown table
// on stdout (and --table FILE, with the provenance as a comment), its figures with --png DIR
// (DIR/dem-*.png, each with its .provenance.txt), the file and the figures written together or
// not at all (core's output_group.hpp). One thread unless --threads says otherwise (the result is
// the same on any number).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace peptkit::sim_tracer {

struct ValidateCommand {
    std::string png, table;
    int threads = 1;  // the cases hold one to a few hundred spheres: more threads only cost
};

CLI::App* add_validate_command(CLI::App& app, ValidateCommand& c);
void run_validate(const ValidateCommand& c);

}  // namespace peptkit::sim_tracer
