// The segregation of a bidisperse bed against time, from a run's snapshots (docs/analysis.md,
// "Segregation"; the Letter's Fig. 6):
//
//   axial centre of mass of species s:  z_s(t) = sum_i d_i^3 z_i / sum_i d_i^3 over its beads
//       (mm; the mass-weighted mean, all beads of one density; z is the drum's axis, the same
//       in the lab and the drum's frame, wrapped into the period as the snapshots hold it when
//       the drum is periodic), as /observables/centre_of_mass gives it;
//       its drift: the least-squares slope of z_s(t), times the revolution 2 pi / omega
//       (mm per revolution);
//   counts N(t, c, s) of the beads of species s in section c (section_table.hpp);
//   number ratio of section c: R(t) = N_large / N_small, given as R(t) / R(0) (R(0): the first
//       snapshot, at t = 0, the end of settling), the Letter's Fig. 6 right;
//   radial index of section c: <r>_large / <r>_small, r = sqrt(x^2 + y^2) the distance from the
//       axis (frame-independent), over the beads of each species in the section: above 1 when
//       the large beads are farther out (the small ones' core of radial segregation), 1 when
//       mixed. NaN when a section holds no bead of one of them;
//   exchange through section c's bounds: between two successive snapshots, the beads of each
//       species found in c that were not in it before (entering) and the beads found out of it
//       that were in it (leaving); each bead counted once per interval (a bead that went out and
//       back between two snapshots is not seen); entering - leaving summed is N(t) - N(0). Per
//       revolution: the totals over the revolutions the snapshots span. The Letter's mechanism
//       is a flux both ways, larger into the pentagon for the large beads.
// "large" and "small": the species of the largest and the smallest /parameters/species_diameter.
//
// With /observables/section_count (every observable interval, finer than the snapshots) the
// ratio is also given from it, and its counts are compared with the snapshots' at the records
// of the same step (or time): equal when the section bounds are the simulation's.
// Without snapshots, the centre of mass comes from /observables/centre_of_mass and the counts
// from /observables/section_count alone (no radial index).
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "peptkit/sim_analysis/run_file.hpp"

namespace peptkit::sim_analysis {

struct SegregationSeries {
    std::size_t species = 0, sections = 0;
    std::size_t large = 0, small = 0;  // species indices
    bool bidisperse = false;           // large != small: R and the radial index exist
    std::size_t section = 0;           // the section of R
    std::string centre_source;         // "snapshots" or "/observables/centre_of_mass"

    // From the snapshots (empty without them): F frames.
    std::vector<double> time;          // s (F)
    std::vector<double> count;         // (F, C, S)
    std::vector<double> radial_index;  // (F, C)
    std::vector<double> number_ratio;  // (F): R(t) / R(0) of `section`
    std::vector<double> entering;      // (F - 1, S): beads into `section` between frames
    std::vector<double> leaving;       // (F - 1, S): beads out of it
    double revolutions = 0.0;          // spanned by the snapshots

    // The centre of mass: from the snapshots, else from the observables.
    std::vector<double> centre_time;  // s
    std::vector<double> centre_z;     // (., S) mm
    std::vector<double> drift;        // (S) mm per revolution (NaN with fewer than 2 records)

    // From /observables/section_count (empty without it): K records.
    std::vector<double> observed_time;          // s
    std::vector<double> observed_number_ratio;  // (K)
    // The comparison of the two counts.
    std::size_t frames_compared = 0, frames_differing = 0;
    double largest_count_difference = 0.0;
};

// Of the run in `file`, R in its section `section` (an index of file.sections()).
SegregationSeries segregation_series(const RunFile& file, std::size_t section);

}  // namespace peptkit::sim_analysis
