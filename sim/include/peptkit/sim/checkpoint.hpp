// Checkpoints of a run (`sim-tracer run --checkpoint FILE`, `--resume FILE`): an HDF5 file
// holding everything a run needs to go on exactly as if it had never stopped.
//
//   /              attributes format = "peptkit DEM checkpoint", version = 2, scenario (the
//                  scenario's TOML with every default, as the run used it), scenario_path and
//                  scenario_text (the file it came from, and its text)
//   /state/...     the step, the particles (positions, velocities, spins, forces and torques of
//                  the last step, radii, masses), the tracers, each particle's wall springs, the
//                  radius growth, and the neighbour list with its springs and the positions of
//                  its last build; /state/fill the filling measured at the end of settling
//                  (bed_fill.hpp), once it has been
//   /records/PATH  the output's records so far, one group per series of the H5MD file (PATH is
//                  the series' path with '/' as '.'), as stored there
// (Version 2 added the kinetic energy's parts and /state/fill; a version 1 checkpoint is refused,
// by its version.)
// Saving the forces and the list (instead of recomputing them) is what makes a resumed run
// identical, bit for bit, to an uninterrupted one on the same number of threads: a rebuild at
// another step, or forces from the velocities of the full step instead of the half step, would
// change the last bits, and a DEM amplifies them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "peptkit/sim/h5md_series.hpp"
#include "peptkit/sim/simulation.hpp"

namespace peptkit::sim {

using SeriesRecords = std::vector<std::pair<std::string, H5mdSeries::Records>>;

// Writes the checkpoint atomically (PATH.part-TOKEN, renamed). Throws OutputError.
void write_checkpoint(const std::string& path, Simulation& sim, const SeriesRecords& records);
// The scenario a checkpoint was made with (with the overrides of its command line). Throws
// InputError if the file is not a checkpoint of this version.
Scenario checkpoint_scenario(const std::string& path);
// Puts the checkpoint's state into `sim` (built from checkpoint_scenario(path)) and returns the
// records of the named series to carry into the output. Throws InputError naming what does not
// fit.
SeriesRecords read_checkpoint(const std::string& path, Simulation& sim,
                              const std::vector<std::string>& series);

}  // namespace peptkit::sim
