// The drum of a scenario: its analytic sections (section_drum.hpp) or its triangle mesh
// (mesh_walls.hpp), split into the scenario's mesh sections along z (drum_sections.hpp). The
// engine is compiled for each; a run chooses once, at its start.
#pragma once

#include <string>
#include <variant>

#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/wall_shapes.hpp"

namespace peptkit::sim {

using Drum = DrumShapes::as<std::variant>;

// Throws ParameterError or InputError (a mesh file that cannot be read; mesh sections whose
// widths do not add up to the mesh's length, the message prefixed with `where`).
// max_radius (m): the largest particle radius (the mesh's search grid is sized by it).
Drum make_drum(const DrumSpec& spec, double max_radius, const std::string& where = "scenario");

}  // namespace peptkit::sim
