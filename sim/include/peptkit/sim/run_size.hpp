// How big a run is before anything is allocated for it: the beads a scenario puts in its drum
// and the memory the run will take, checked against a stated limit and the memory budget
// (core's resource_limits.hpp), so that a unit slip (circumradius = 12, metres typed for
// millimetres: a drum 24 m across, some 1e8 beads) is refused in a moment with what it would
// need, instead of filling the machine's memory.
//
// The estimate, measured on the shipped scenarios and on drums of up to 270,000 beads (Release,
// one thread; docs/reliability.md):
//     memory = 32 MB + 1 kB a bead + 32 B a lattice site of the filling,
// the sites those of the bed's starting lattice over the drum's bounding box at 1.02 d_max
// (bed_filling.hpp; at least two a bead, the lattice shrinking while it holds too few). A bead
// takes about 800 B at the start of settling (its fields, wall springs, neighbour-list entries
// and springs, cells and output buffers) and more once the bed is dense; 1 kB is the round
// figure above both.
// Limits: at most max_beads beads (a run of more takes days a simulated second; the neighbour
// list counts its entries in 32 bits), and the memory within the budget; `force` lifts both
// (never the neighbour list's 2^32 / 32 beads: its 32-bit entries hold some 16 a bead).
#pragma once

#include <cstdint>
#include <string>

#include "peptkit/core/resource_limits.hpp"
#include "peptkit/sim/particles.hpp"
#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim {

struct RunSize {
    std::int64_t beads = 0;     // over every species
    double lattice_sites = 0;   // of the filling's first lattice
    double memory_bytes = 0.0;  // the estimate above
    double drum_volume = 0.0;   // m^3
    // What gives the beads, for the messages: "drum.section[0]: circumradius = 12 m, width =
    // 0.01 m; particles.fill = 0.5" or "particles.species[0].count = 100000000".
    std::string origin;
};

inline constexpr std::int64_t max_beads = 10'000'000;
inline constexpr std::int64_t hard_max_beads = (std::int64_t{1} << 32) / 32;

// The size of the run of `s` in its drum (volume in m^3, bounding box in m, period in m or 0).
// Throws ParameterError as species_counts() does (no bead of a species, more tracers than
// beads, a solid volume above the densest packing).
RunSize run_size(const Scenario& s, double drum_volume, const Vec3& bounds_min,
                 const Vec3& bounds_max, double period);
// The same, building the scenario's drum (reading its mesh, if it has one).
RunSize run_size(const Scenario& s);

// Throws ParameterError naming the scenario, what gives the beads and the estimate when the
// run is above max_beads or the budget (unless `force`), or above hard_max_beads.
void check_run_size(const Scenario& s, const RunSize& size, bool force,
                    const core::MemoryBudget& budget);

// "96 beads, about 32.1 MB of memory (limits: 10000000 beads and the 23 GB of available
// memory (MemAvailable of /proc/meminfo))", for --print.
std::string describe_run_size(const RunSize& size, const core::MemoryBudget& budget);

}  // namespace peptkit::sim
