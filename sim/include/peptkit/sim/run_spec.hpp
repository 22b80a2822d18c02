// The run of a scenario, as plain data: how long it settles and records, its time step and its
// seed (scenario key [run], docs/scenarios.md). Units: s.
//
// The time step: dt = 0 chooses contact_time / 50 (Scenario::effective_dt()), and a dt above
// contact_time / 10 is refused: a contact then lasts fewer than 10 steps of the velocity Verlet
// integrator (M. P. Allen and D. J. Tildesley, Computer Simulation of Liquids, 2nd ed., 2017;
// docs/dem.md, "The integrator").
#pragma once

#include <cstdint>

namespace peptkit::sim {

struct RunSpec {
    double settle = 1.0;    // s
    double duration = 8.0;  // s
    double dt = 0.0;        // s; 0: contact_time / 50 (effective_dt())
    std::uint64_t seed = 1;

    bool operator==(const RunSpec&) const = default;
};

}  // namespace peptkit::sim
