#include "mesh_command.hpp"

#include <cstdio>

#include "peptkit/core/output_plan.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/stl_file.hpp"

namespace peptkit::sim_tracer {

CLI::App* add_mesh_command(CLI::App& app, MeshCommand& c) {
    auto* mesh = app.add_subcommand(
        "mesh",
        "write the drum of a scenario (its analytic sections, with solid end walls) as a closed "
        "triangle mesh in an STL file, in metres, normals pointing out of the free space");
    mesh->add_option("SCENARIO", c.scenario, "scenario file (.toml)")
        ->required()
        ->check(CLI::ExistingFile);
    mesh->add_option("-o,--output", c.output, "output STL file")->required();
    mesh->add_option("--circle-segments", c.circle_segments,
                     "sides of the polygon a circle is meshed as (inscribed)")
        ->capture_default_str()
        ->check(CLI::Range(8, 100000));
    mesh->add_flag("--ascii", c.ascii, "ASCII STL (default: binary, single precision)");
    return mesh;
}

void run_mesh(const MeshCommand& c) {
    const sim::Scenario s = sim::read_scenario(c.scenario);
    // The STL and the provenance file beside it (OUT.provenance.txt).
    core::OutputPlan plan;
    plan.input(c.scenario, "the scenario");
    for (const sim::SectionSpec& section : s.drum.sections)
        plan.input(section.file, "the scenario's mesh");
    plan.output(c.output, "-o");
    plan.output(core::provenance_path_for(c.output), "the provenance file of -o");
    plan.check();
    const sim::TriangleMesh mesh = sim::drum_mesh(s.drum, c.circle_segments);
    const std::string provenance =
        core::provenance_text("sim-tracer mesh", {c.scenario},
                              {{"circle segments", std::to_string(c.circle_segments)},
                               {"encoding", c.ascii ? "ASCII" : "binary (single precision)"},
                               {"units", "m, normals out of the free space"}});
    sim::write_stl(c.output, mesh, c.ascii ? sim::StlEncoding::ascii : sim::StlEncoding::binary,
                   provenance);
    std::fprintf(stderr, "sim-tracer mesh: %zu triangles written to %s\n", mesh.triangles().size(),
                 c.output.c_str());
}

}  // namespace peptkit::sim_tracer
