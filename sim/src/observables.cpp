#include "peptkit/sim/observables.hpp"

#include <limits>

namespace peptkit::sim {

Observables observe(const Simulation& sim) {
    const Particles& p = sim.particles();
    const DrumMotion& motion = sim.motion();
    const double t = sim.time();
    const std::size_t species = sim.scenario().particles.species.size();
    const auto sections = static_cast<std::size_t>(sim.section_count());
    Observables o;
    o.kinetic_energy_by_species.assign(species, 0.0);
    o.centre_of_mass.assign(species * 3, 0.0);
    o.section_count.assign(sections * species, 0.0);
    std::vector<double> mass(species, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        const auto s = static_cast<std::size_t>(p.species[i]);
        const Vec3 x = p.position.col(k);
        const Vec3 v = motion.relative_velocity(t, x, p.velocity.col(k));
        const Vec3 w = motion.relative_spin(t, p.angular_velocity.col(k));
        const double inertia = 1.0 / p.inv_inertia[k];
        o.kinetic_energy_by_species[s] +=
            0.5 * (p.mass[k] * v.squaredNorm() + inertia * w.squaredNorm());
        const Vec3 xd = motion.drum_position(t, x);
        for (int a = 0; a < 3; ++a)
            o.centre_of_mass[3 * s + static_cast<std::size_t>(a)] += p.mass[k] * xd[a];
        mass[s] += p.mass[k];
        const auto c = static_cast<std::size_t>(sim.section_of(xd));
        if (c < sections) o.section_count[c * species + s] += 1.0;
    }
    for (std::size_t s = 0; s < species; ++s) {
        o.kinetic_energy += o.kinetic_energy_by_species[s];
        for (int a = 0; a < 3; ++a) {
            double& c = o.centre_of_mass[3 * s + static_cast<std::size_t>(a)];
            c = mass[s] > 0.0 ? c / mass[s] : std::numeric_limits<double>::quiet_NaN();
        }
    }
    return o;
}

}  // namespace peptkit::sim
