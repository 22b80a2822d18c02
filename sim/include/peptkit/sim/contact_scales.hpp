// Whether a run's contacts are resolved, checked before it starts: for every pair of species and
// every species against the walls, the largest overlap and the duration of a collision at the
// largest speed a bead can reach in the drum, against the beads' radii and the time step.
//
// The largest speed (m/s): a free fall across the drum's whole height, sqrt(2 g H) with H twice
// the largest distance of the walls from the axis (the drum turns, so any chord can stand
// vertical), plus the walls' own speed omega R in walls mode (in gravity mode the walls are at
// rest in the frame). The beads: each species' smallest (d (1 - spread)), the worst case for
// overlap over radius. Per pair, undamped (an upper bound of the damped overlap):
//   linear  overlap v / sqrt(K) (K = k_n / m), duration t_c;
//   hertz   overlap (15 m v^2 / (16 E* sqrt R))^(2/5), duration 2.9432 overlap / v (the
//           shortest contact, at the highest speed).
// Refused (ParameterError naming the pair and the numbers): an overlap reaching the smaller
// radius (the bead's for a wall: its centre could cross the wall; a pair's centres could
// pass), a step that moves a bead by half its radius, and for hertz a time step above 1/10 of
// the duration. Warned: an overlap above half the radius, and for hertz a time step above 1/20
// of the duration. (For the linear model the time step against t_c is checked when the scenario
// is read, scenario.hpp.)
#pragma once

#include <string>
#include <vector>

#include "peptkit/sim/contact_model.hpp"

namespace peptkit::sim {

// The smallest bead of a species.
struct SpeciesBead {
    std::string name;
    double radius = 0.0;  // m
    double mass = 0.0;    // kg
};

// What the check found: the largest speed it assumed and the warnings (empty: none).
struct ContactScaleReport {
    double largest_speed = 0.0;  // m/s
    std::vector<std::string> warnings;
};

// where: prefixes messages (the scenario's path). Throws ParameterError for a refusal.
template <ContactModelType M>
ContactScaleReport check_contact_scales(const M& model, const std::vector<SpeciesBead>& beads,
                                        double largest_speed, double dt, const std::string& where);

// The largest speed above for a drum whose walls reach `radius` (m) from the axis.
double largest_bead_speed(double gravity, double radius, double omega, bool walls_turn);

}  // namespace peptkit::sim
