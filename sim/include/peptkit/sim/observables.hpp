// What a run records besides the particles (/observables, docs/formats.md, "Simulation output:
// H5MD"): kinetic energy, total and per species, translational + rotational (1/2 m |v|^2 +
// 1/2 I |w|^2), of the motion relative to the drum (drum_motion.hpp), in J; the centre of mass of
// each species in the drum's frame (m; along z the positions as wrapped into the period when
// periodic); and the number of particles of each species in each axial section.
#pragma once

#include <vector>

#include "peptkit/sim/simulation.hpp"

namespace peptkit::sim {

struct Observables {
    double kinetic_energy = 0.0;                    // J
    std::vector<double> kinetic_energy_by_species;  // (S) J
    std::vector<double> centre_of_mass;             // (S, 3) m, drum frame
    std::vector<double> section_count;              // (C, S)
};

Observables observe(const Simulation& sim);

}  // namespace peptkit::sim
