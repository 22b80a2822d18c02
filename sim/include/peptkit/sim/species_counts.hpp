// How many particles of each species a scenario puts in a drum.
//
// The settled bed fills a fraction F (particles.fill) of the drum volume V, at a solid fraction p
// (particles.packing); species s takes the share phi_s (volume_fraction) of that solid volume, so
//     N_s = round(F V p phi_s / V_s),   V_s = pi/6 <d^3> = pi/6 d^3 (1 + spread^2),
// V_s the mean volume of its spheres, whose diameters are uniform in d (1 +- spread)
// (<(1 + spread u)^3> = 1 + spread^2 for u uniform in [-1, 1]). A species with `count` has
// exactly that many. Units: m, m^3.
#pragma once

#include <cstdint>
#include <vector>

#include "peptkit/sim/scenario.hpp"

namespace peptkit::sim {

// Mean volume (m^3) of spheres with diameters uniform in d (1 +- spread), d in m.
double mean_sphere_volume(double diameter, double spread);

// N_s for every species of `s`, in order, for a drum of `drum_volume_m3` (the drum's own
// volume(), from the caller). Throws ParameterError naming the scenario file and the species for
// a species that rounds to no particle, more tracers than particles, or particles whose solid
// volume exceeds 0.74 of the drum (possible only with `count`).
std::vector<std::int64_t> species_counts(const Scenario& s, double drum_volume_m3);

// The nominal filling fraction of the drum: particles.fill when no species has a `count`;
// otherwise the F those counts stand for at the assumed packing, sum N_s V_s / (p V).
double nominal_fill(const Scenario& s, const std::vector<std::int64_t>& counts,
                    double drum_volume_m3);

}  // namespace peptkit::sim
