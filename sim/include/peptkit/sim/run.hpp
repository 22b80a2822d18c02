// `sim-tracer run`: a scenario from the start of settling to the end of its duration, recorded
// in H5MD (docs/formats.md, "Simulation output"; h5md_file.hpp), written in chunks as it goes
// and committed atomically at the end. /parameters records the scenario as run (to_toml: the
// overrides of the command line applied, every default filled in), the scenario file's text and
// the caller's provenance text.
//
// Records, at time 0 and every interval after it (intervals rounded to whole steps):
//   tracers    /particles/tracers/{position,velocity}  every output.tracer_interval, lab frame
//   snapshots  /particles/all/position                 every output.snapshot_interval (0: none)
//   observables (observables.hpp)                      every output.observable_interval
// Positions and centres of mass are written in the drum frame's z (drum_sections.hpp: the
// sections' axial offset added). /parameters gains the sections (section_name, section_bounds
// in mm, section_fill_nominal), species_count and, at the end of settling (t = 0), the measured
// filling section_fill_measured (bed_fill.hpp), which a checkpoint carries over.
// The stop flag is polled between blocks of steps: when set, a checkpoint is written if one was
// asked for, and Interrupted is thrown (nothing is left under the output's name).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim {

struct RunOptions {
    std::string output;                    // the H5MD file
    std::string checkpoint;                // "" : none; else written periodically and on a stop
    double checkpoint_interval_s = 600.0;  // wall-clock seconds between periodic checkpoints
    std::string resume;                    // "" : a fresh run; else continue this checkpoint
    bool force_size = false;               // run above the limits of run_size.hpp
    const std::atomic<bool>* stop = nullptr;
    bool progress = false;  // a progress line on stderr (if it is a terminal)
    std::string author = "peptkit";
    std::string provenance;  // what made the run (core's provenance.hpp); "" : none recorded
    // Called after every block of steps (a few hundred at most), before the stop flag is read.
    std::function<void(std::int64_t step, std::int64_t total_steps)> after_block;
    // Called with each warning of the checks before the run (contact_scales.hpp), before the
    // first step.
    std::function<void(const std::string&)> warn;
};

struct RunSummary {
    std::int64_t particles = 0;
    std::int64_t steps = 0;  // steps simulated by this process
    std::int64_t tracer_records = 0, snapshots = 0, observable_records = 0;
    double wall_seconds = 0.0;
    double particle_steps_per_second = 0.0;
    // The deepest contacts of this process's steps, as fractions of a radius (dem.hpp).
    double largest_wall_overlap = 0.0, largest_pair_overlap = 0.0;
    // Each section's name, its nominal filling and the one measured at the end of settling
    // (empty if the run did not reach it), the packing of the bed's core and the one assumed.
    std::vector<std::string> section_names;
    std::vector<double> fill_nominal, fill_measured;
    double packing_measured = 0.0, packing_nominal = 0.0;
    std::int64_t core_particles = 0;
};

RunSummary run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace peptkit::sim
