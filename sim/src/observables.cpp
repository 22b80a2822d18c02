#include "peptkit/sim/observables.hpp"

#include <limits>

namespace peptkit::sim {

Observables observe(const Particles& p, const DrumMotion& motion, double t, std::size_t species,
                    std::size_t sections, const std::function<int(const Vec3&)>& section_of,
                    double offset) {
    Observables o;
    o.kinetic_energy_by_species.assign(species, 0.0);
    o.kinetic_energy_translational_by_species.assign(species, 0.0);
    o.kinetic_energy_rotational_by_species.assign(species, 0.0);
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
        const double mv2 = p.mass[k] * v.squaredNorm(), iw2 = inertia * w.squaredNorm();
        o.kinetic_energy_by_species[s] += 0.5 * (mv2 + iw2);
        o.kinetic_energy_translational_by_species[s] += 0.5 * mv2;
        o.kinetic_energy_rotational_by_species[s] += 0.5 * iw2;
        const Vec3 xd = motion.drum_position(t, x);
        for (int a = 0; a < 3; ++a)
            o.centre_of_mass[3 * s + static_cast<std::size_t>(a)] += p.mass[k] * xd[a];
        mass[s] += p.mass[k];
        const auto c = static_cast<std::size_t>(section_of(xd));
        if (c < sections) o.section_count[c * species + s] += 1.0;
    }
    for (std::size_t s = 0; s < species; ++s) {
        o.kinetic_energy += o.kinetic_energy_by_species[s];
        o.kinetic_energy_translational += o.kinetic_energy_translational_by_species[s];
        o.kinetic_energy_rotational += o.kinetic_energy_rotational_by_species[s];
        for (int a = 0; a < 3; ++a) {
            double& c = o.centre_of_mass[3 * s + static_cast<std::size_t>(a)];
            c = mass[s] > 0.0 ? c / mass[s] : std::numeric_limits<double>::quiet_NaN();
        }
        // Into the drum frame's z; only where it moves (a shift of 0 would turn -0 into +0).
        if (offset != 0.0) o.centre_of_mass[3 * s + 2] += offset;
    }
    return o;
}

Observables observe(const Simulation& sim) {
    return observe(
        sim.particles(), sim.motion(), sim.time(), sim.scenario().particles.species.size(),
        static_cast<std::size_t>(sim.section_count()),
        [&sim](const Vec3& x) { return sim.section_of(x); }, sim.sections().axial_offset);
}

}  // namespace peptkit::sim
