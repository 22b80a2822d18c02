// The run of a scenario, as plain data: how long it settles and records, its time step and its
// seed (scenario key [run], docs/scenarios.md). Units: s.
//
// The time step: with the linear model, dt = 0 chooses t_c / 50 for the shortest contact time
// t_c of any pair (Scenario::effective_dt()), and a dt above t_c / 10 is refused: a contact
// then lasts fewer than 10 steps of the velocity Verlet integrator (M. P. Allen and
// D. J. Tildesley, Computer Simulation of Liquids, 2nd ed., 2017; docs/dem.md, "The
// integrator"). The Hertz model's contact time depends on the impact speed, so it needs a dt of
// its own.
#pragma once

#include <cstdint>

namespace peptkit::sim {

struct RunSpec {
    double settle = 1.0;    // s
    double duration = 8.0;  // s
    double dt = 0.0;        // s; 0: the shortest contact time / 50 (linear; effective_dt())
    std::uint64_t seed = 1;

    bool operator==(const RunSpec&) const = default;
};

}  // namespace peptkit::sim
