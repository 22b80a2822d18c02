// The drum of a scenario: its analytic sections (section_drum.hpp) or its triangle mesh
// (mesh_walls.hpp). The engine is compiled for each; a run chooses once, at its start.
#pragma once

#include <variant>

#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/wall_shapes.hpp"

namespace peptkit::sim {

using Drum = DrumShapes::as<std::variant>;

// Throws ParameterError or InputError (a mesh file that cannot be read).
// max_radius (m): the largest particle radius (the mesh's search grid is sized by it).
Drum make_drum(const DrumSpec& spec, double max_radius);

}  // namespace peptkit::sim
