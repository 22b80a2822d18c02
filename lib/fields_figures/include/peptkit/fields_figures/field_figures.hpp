// The figures of pept-fields (`--png DIR`): from a fields file's projections and profiles
// (fields_file.hpp) to the maps a paper shows (grid_heat_map.hpp, profile_chart.hpp).
//
// Per plane (xy: summed along z; zy: along x, z across and y up as in the Letter's depth-averaged
// maps; xz: along y):
//   occupancy_PLANE.png   the occupancy (viridis from 0);
//   velocity_PLANE.png    the mean speed with the in-plane velocity as arrows;
//   phi_small_PLANE.png   phi_S of the small species, on a fixed 0..1 range (two species only).
// Per axis (x, y, z): profile_occupancy_AXIS.png (each species' occupancy, and the total) and,
// with two species, profile_phi_small_AXIS.png (phi_S: the axial profile of the Letter is
// profile_phi_small_z.png).
// Differences (`pept-fields compare --png DIR`): diff_FIELD_PLANE.png, B - A on the diverging
// map, symmetric about 0.
// Every figure gets its provenance text beside it (PATH's .provenance.txt).
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "peptkit/fields/compare.hpp"
#include "peptkit/fields/fields_file.hpp"

namespace peptkit::fields_figures {

// What was drawn, and what was not (a field with no finite cell: no figure, and a note).
struct FiguresWritten {
    std::vector<std::string> files;
    std::vector<std::string> notes;
};

// Writes the figures of `f` into the folder `dir` (which must exist). Throws OutputError when a
// file cannot be written; `stop`, when set, ends the drawing with Interrupted (core's
// interrupt.hpp) before the next figure. Each figure is written atomically; to have all of them
// or none, write them into a staging folder (core's output_group.hpp).
FiguresWritten write_field_figures(const fields::FieldsFile& f, const std::string& dir,
                                   const std::string& provenance,
                                   const std::atomic<bool>* stop = nullptr);

// The difference maps of a comparison's projections, into `dir`.
FiguresWritten write_difference_figures(const fields::Comparison& c, const std::string& dir,
                                        const std::string& provenance,
                                        const std::atomic<bool>* stop = nullptr);

// The names of every file write_field_figures (write_difference_figures) may write into its
// folder, whatever the data: each figure and its provenance file. A run checks them against its
// inputs before any work (core's output_plan.hpp), and removes an earlier run's that it does not
// write again (core's output_group.hpp: own()).
std::vector<std::string> field_figure_files();
std::vector<std::string> difference_figure_files();

}  // namespace peptkit::fields_figures
