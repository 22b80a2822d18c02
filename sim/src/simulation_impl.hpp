// The inside of a Simulation (simulation.hpp), shared with the checkpoints (checkpoint.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"
#include "peptkit/sim/wall_shapes.hpp"

namespace peptkit::sim {

template <class W, class M>
using EngineOf = Dem<W, M>;
// The engine of every drum shape with every contact model.
using Engine = CrossProduct<EngineOf, DrumShapes, ContactModels>::as<std::variant>;

struct Simulation::Impl {
    Scenario scenario;
    std::vector<std::int64_t> tracers;
    double volume = 0.0;
    std::int64_t settle_steps = 0, record_steps = 0;
    std::optional<Engine> engine;  // set once the bed is filled
    std::vector<std::string> warnings;
    DrumSections sections;
    std::vector<std::int64_t> species_counts;
    double nominal_fill = 0.0;
    std::optional<BedFill> measured_fill;  // from the end of settling on (checkpoints keep it)
};

}  // namespace peptkit::sim
