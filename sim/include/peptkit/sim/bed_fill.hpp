// The filling fraction F of each axial section as measured in the settled bed, beside the
// nominal F that set the number of beads (species_counts.hpp: N_s = round(F V p phi_s / V_s),
// with an assumed packing p, 0.6 by default).
//
// Method: the solid volume of the beads whose centres lie in section j, over the section's
// volume V_j, divided by the packing phi measured in the bed's core:
//     F_j = (sum over the beads of j of 4/3 pi r^3) / (phi V_j),
// the count's formula turned round with the bed's own packing in place of the assumed one. The
// core is where the packing is the bulk's: at least R_c = 1.5 d_max (d_max the largest bead's
// diameter) from the section's side wall (its cross-section's outline, drum_sections.hpp) and
// at least R_c below the free surface. The free surface of section j is the median, over
// columns of width d_max along x, of each column's highest bead top (y + r); the bed is at rest
// with gravity along -y, as at the end of settling. The core's volume is its area, counted on a
// grid of R_c / 32, times the section's width (end walls and junction planes are not kept
// away from: in a narrow drum the whole width is near them, and F is the bed's volume
// fraction, layers at the end walls included); its solid volume that of the beads whose
// centres lie in it (unbiased for a bulk packing whatever the region's shape). phi is pooled
// over the cores of all sections: sum of their solid volumes over the sum of their volumes.
// Packing lower near the side walls than in the core makes F_j slightly lower than the volume
// under the free surface over V_j would be (a layer of about half a diameter along the walls).
//
// A bed too shallow for a core (none of its area is R_c from both the walls and the surface)
// gives phi = NaN and every F_j = NaN. SI units: m, m^3.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

struct BedFill {
    std::vector<double> section_fill;                           // (C), F of each section
    double packing = std::numeric_limits<double>::quiet_NaN();  // phi of the core
    double core_volume = 0.0;                                   // m^3
    std::int64_t core_particles = 0;  // beads whose centres lie in the core
};

// `position`: the beads' centres in the drum frame (x and y are used; gravity along -y),
// `radius` theirs, `section` the section of each (as the drum's section_of() gives it).
BedFill measure_bed_fill(const DrumSections& sections, const Eigen::Matrix3Xd& position,
                         const Eigen::VectorXd& radius, const std::vector<int>& section);

}  // namespace peptkit::sim
