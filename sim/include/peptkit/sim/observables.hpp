// What a run records besides the particles (/observables, docs/formats.md, "Simulation output:
// H5MD"), of the motion relative to the drum (drum_motion.hpp), in J:
//   translational  1/2 m |v - omega z x x|^2   (walls mode; v itself in gravity mode)
//   rotational     1/2 I |w - omega z|^2        (I = 2/5 m r^2; w itself in gravity mode)
// each total and per species, and the kinetic energy, total and per species, their sum
// (computed as 1/2 (m |v|^2 + I |w|^2) per bead, as it always was: its bits are the same); the
// centre of mass of each species in the drum's frame (m; along z the positions as wrapped into
// the period when periodic, in the drum frame's z: the sections' axial offset added,
// drum_sections.hpp); and the number of particles of each species in each axial section.
#pragma once

#include <functional>
#include <vector>

#include "peptkit/sim/simulation.hpp"

namespace peptkit::sim {

struct Observables {
    double kinetic_energy = 0.0;                                  // J
    std::vector<double> kinetic_energy_by_species;                // (S) J
    double kinetic_energy_translational = 0.0;                    // J
    double kinetic_energy_rotational = 0.0;                       // J
    std::vector<double> kinetic_energy_translational_by_species;  // (S) J
    std::vector<double> kinetic_energy_rotational_by_species;     // (S) J
    std::vector<double> centre_of_mass;                           // (S, 3) m, drum frame
    std::vector<double> section_count;                            // (C, S)
};

// The observables of `p` at time t, the drum's frame and motion from `motion`: S species, C
// sections (section_of(x) of a drum-frame position of the simulation, values outside [0, C)
// counted nowhere), centres of mass moved by axial_offset along z.
Observables observe(const Particles& p, const DrumMotion& motion, double t, std::size_t species,
                    std::size_t sections, const std::function<int(const Vec3&)>& section_of,
                    double axial_offset);
// The same for a simulation, now.
Observables observe(const Simulation& sim);

}  // namespace peptkit::sim
