// The observables (observables.hpp) of three beads of known masses, radii, positions, velocities
// and spins, against the kinetic energies worked out by hand below: translational 1/2 m |v_rel|^2
// and rotational 1/2 I |w_rel|^2 (I = 2/5 m r^2), relative to the drum, total and per species;
// their sum is the kinetic energy to rounding; the centres of mass moved into the drum frame's z
// by the axial offset; the section counts as the section function says.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "peptkit/sim/drum_motion.hpp"
#include "peptkit/sim/observables.hpp"

namespace {

namespace sim = peptkit::sim;
using sim::Vec3;

// Bead 0: species 0, m = 2e-5 kg, r = 1 mm; beads 1 and 2: species 1, m = 5e-5 kg, r = 2 mm.
sim::Particles three_beads() {
    sim::Particles p;
    p.resize(3);
    const double m[3] = {2e-5, 5e-5, 5e-5}, r[3] = {1e-3, 2e-3, 2e-3};
    for (int i = 0; i < 3; ++i) {
        p.mass[i] = m[i];
        p.inv_mass[i] = 1.0 / m[i];
        p.radius[i] = r[i];
        p.inv_inertia[i] = 1.0 / (0.4 * m[i] * r[i] * r[i]);
    }
    p.species = {0, 1, 1};
    p.position.col(0) = Vec3(0.01, 0.02, 0.003);
    p.position.col(1) = Vec3(-0.03, 0.0, -0.004);
    p.position.col(2) = Vec3(0.0, -0.05, 0.001);
    p.velocity.col(0) = Vec3(0.1, -0.2, 0.05);
    p.velocity.col(1) = Vec3(0.0, 0.0, 0.0);
    p.velocity.col(2) = Vec3(0.3, 0.4, 0.0);
    p.angular_velocity.col(0) = Vec3(300.0, -400.0, 1202.0);
    p.angular_velocity.col(1) = Vec3(0.0, 0.0, 2.0);
    p.angular_velocity.col(2) = Vec3(0.0, 100.0, -98.0);
    return p;
}

sim::DrumMotion motion(sim::RotationMode mode) {
    sim::DrumSpec d;
    d.omega = 2.0;
    d.rotation = mode;
    return sim::DrumMotion(d);
}

int by_sign_of_z(const Vec3& x) {
    return x.z() < 0.0 ? 0 : 1;
}

}  // namespace

// Walls mode at t = 0.5 s, omega = 2 rad/s: the walls move at omega z x x = 2 (-y, x, 0) and
// spin at 2 about z, so relative to the drum
//   bead 0: v_rel = (0.1, -0.2, 0.05) - (-0.04, 0.02, 0) = (0.14, -0.22, 0.05), |v|^2 = 0.0705,
//           E_t = 1/2 2e-5 0.0705 = 7.05e-7 J; w_rel = (300, -400, 1200), |w|^2 = 1.69e6,
//           I = 2/5 2e-5 1e-6 = 8e-12, E_r = 6.76e-6 J;
//   bead 1: v_rel = -(0, -0.06, 0), |v|^2 = 0.0036, E_t = 1/2 5e-5 0.0036 = 9e-8 J;
//           w_rel = 0, E_r = 0;
//   bead 2: v_rel = (0.3, 0.4, 0) - (0.1, 0, 0), |v|^2 = 0.2, E_t = 5e-6 J;
//           w_rel = (0, 100, -100), |w|^2 = 2e4, I = 2/5 5e-5 4e-6 = 8e-11, E_r = 8e-7 J.
// Species 0: E_t = 7.05e-7, E_r = 6.76e-6; species 1: E_t = 5.09e-6, E_r = 8e-7.
TEST(SimObservables, KineticEnergyInPartsByHand) {
    const sim::Particles p = three_beads();
    const double offset = -0.011;
    const sim::Observables o =
        sim::observe(p, motion(sim::RotationMode::walls), 0.5, 2, 2, by_sign_of_z, offset);
    const double rel = 1e-13;
    ASSERT_EQ(o.kinetic_energy_translational_by_species.size(), 2u);
    ASSERT_EQ(o.kinetic_energy_rotational_by_species.size(), 2u);
    EXPECT_NEAR(o.kinetic_energy_translational_by_species[0], 7.05e-7, rel * 7.05e-7);
    EXPECT_NEAR(o.kinetic_energy_rotational_by_species[0], 6.76e-6, rel * 6.76e-6);
    EXPECT_NEAR(o.kinetic_energy_translational_by_species[1], 5.09e-6, rel * 5.09e-6);
    EXPECT_NEAR(o.kinetic_energy_rotational_by_species[1], 8e-7, rel * 8e-7);
    EXPECT_NEAR(o.kinetic_energy_translational, 5.795e-6, rel * 5.795e-6);
    EXPECT_NEAR(o.kinetic_energy_rotational, 7.56e-6, rel * 7.56e-6);
    EXPECT_NEAR(o.kinetic_energy, 1.3355e-5, rel * 1.3355e-5);
    // The parts add up to the kinetic energy to rounding, in total and per species.
    EXPECT_NEAR(o.kinetic_energy_translational + o.kinetic_energy_rotational, o.kinetic_energy,
                4e-16 * o.kinetic_energy);
    for (std::size_t s = 0; s < 2; ++s) {
        EXPECT_NEAR(o.kinetic_energy_translational_by_species[s] +
                        o.kinetic_energy_rotational_by_species[s],
                    o.kinetic_energy_by_species[s], 4e-16 * o.kinetic_energy_by_species[s]);
    }

    // Centres of mass: z is the same in the drum frame (the turn is about z), moved by the
    // offset: species 0 at 0.003 - 0.011; species 1 at (-0.004 + 0.001) / 2 - 0.011.
    ASSERT_EQ(o.centre_of_mass.size(), 6u);
    EXPECT_NEAR(o.centre_of_mass[2], -0.008, 1e-16);
    EXPECT_NEAR(o.centre_of_mass[5], -0.0125, 1e-16);
    // x of species 0 in the drum frame: (0.01, 0.02) turned back by 1 rad.
    EXPECT_NEAR(o.centre_of_mass[0], 0.01 * std::cos(1.0) + 0.02 * std::sin(1.0), 1e-16);
    // Counts (C, S): bead 1 (species 1) in section 0; beads 0 and 2 in section 1.
    EXPECT_EQ(o.section_count, (std::vector<double>{0.0, 1.0, 1.0, 1.0}));
}

// Gravity mode: the simulation runs in the drum's frame, v and w are already relative to it.
// Bead 0: |v|^2 = 0.01 + 0.04 + 0.0025, E_t = 5.25e-7 J; |w|^2 = 90000 + 160000 + 1202^2,
// E_r = 4e-12 (250000 + 1444804) = 6.779216e-6 J.
TEST(SimObservables, GravityModeKeepsTheVelocities) {
    const sim::Observables o = sim::observe(three_beads(), motion(sim::RotationMode::gravity), 0.5,
                                            2, 2, by_sign_of_z, 0.0);
    EXPECT_NEAR(o.kinetic_energy_translational_by_species[0], 5.25e-7, 1e-13 * 5.25e-7);
    EXPECT_NEAR(o.kinetic_energy_rotational_by_species[0], 6.779216e-6, 1e-13 * 6.779216e-6);
    // No offset: the centre of mass is the positions' own.
    EXPECT_EQ(o.centre_of_mass[2], 0.003);
}
