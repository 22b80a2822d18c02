// `sim-tracer mesh`: the drum of a scenario as a closed triangle mesh in an STL file (metres,
// as scenario files are), for a `shape = "mesh"` scenario, for another DEM code, or to look at
// in ParaView; through peptkit::sim::drum_mesh and write_stl. What made it (the program, the
// scenario and the settings) goes into OUT.provenance.txt beside it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace peptkit::sim_tracer {

struct MeshCommand {
    std::string scenario, output;
    int circle_segments = 128;
    bool ascii = false;
};

CLI::App* add_mesh_command(CLI::App& app, MeshCommand& c);
void run_mesh(const MeshCommand& c);

}  // namespace peptkit::sim_tracer
