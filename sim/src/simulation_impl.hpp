// The inside of a Simulation (simulation.hpp), shared with the checkpoints (checkpoint.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim/simulation.hpp"

namespace peptkit::sim {

using Engine = std::variant<Dem<SectionDrum>, Dem<MeshWalls>>;

struct Simulation::Impl {
    Scenario scenario;
    std::vector<std::int64_t> tracers;
    double volume = 0.0;
    std::int64_t settle_steps = 0, record_steps = 0;
    std::optional<Engine> engine;  // set once the bed is filled
};

}  // namespace peptkit::sim
