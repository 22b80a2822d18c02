// The cases of the DEM's validation study (validation.hpp) as starting points, written once: the
// study runs them and compares with the closed forms; the engine's tests
// (tests/unit/sim/test_dem.cpp) run the same cases and check the closed forms with their own
// tolerances. Each case is the box it runs in, the particles at t = 0, the engine's settings (the
// uniform linear law, a still drum) and the number of steps the study runs. Glass spheres (2500
// kg/m^3) of 2 mm radius unless said; SI units.
#pragma once

#include <cstdint>

#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

struct ValidationCase {
    BoxWalls box;
    Particles particles;
    DemConfig config;
    std::int64_t steps = 0;
};

// The settings of the cases: the linear law of contact time tc (s) and restitution e, the
// friction mu with beads and walls, the time step dt (s) and gravity g (m/s^2, along -y), the
// drum still.
DemConfig validation_config(double tc, double e, double mu, double dt, double g);

// One glass sphere of radius r (m) at x (m) moving at v (m/s), no spin.
Particles validation_sphere(const Vec3& x, const Vec3& v, double r = 0.002);

// Free fall (DEM-01): from 0.5 m at 0.1 m/s sideways, g = 9.81, dt = 1e-5 s, for 0.3 s.
ValidationCase free_fall_case();

// A bounce (DEM-02) off the floor y = 0: touching it at t = 0, moving into it at 1 m/s, no
// gravity, t_c = 1e-4 s, dt = t_c / 1000, for 1.2 t_c; restitution e, friction 0.5.
ValidationCase bounce_case(double e);

// Sliding to rolling (DEM-05): resting on the floor at its equilibrium overlap g / K (e = 0.8,
// t_c = 5e-4 s, dt = t_c / 50), launched at 0.5 m/s without spin on a floor of friction mu, for
// 2 t_roll = 4/7 v0 / (mu g).
ValidationCase rolling_case(double mu);

// The elastic frictionless gas (DEM-03): 200 spheres of 1.25 and 2 mm on a lattice in a 30 mm
// box, velocities uniform in (-0.5, 0.5) m/s (seed 7), e = 1, mu = 0, no gravity,
// t_c = 1e-4 s, dt = t_c / 100, 10^4 steps.
ValidationCase elastic_gas_case();
// Its energy (J): kinetic plus 1/2 k_n delta^2 of every contact with a bead or the box,
// k_n = m K (K = pi^2 / t_c^2, m the pair's reduced mass, a wall's m_i).
double elastic_gas_energy(const Particles& p);

// Two spheres head on (DEM-06): 2 mm at 0.7 m/s and 1.25 mm at -0.5 m/s along x, 100 um apart,
// e = 0.8, friction 0.5, t_c = 1e-4 s, dt = t_c / 1000, no gravity, 3000 steps.
ValidationCase head_on_case();

}  // namespace peptkit::sim
