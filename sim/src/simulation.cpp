#include "peptkit/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/bed_filling.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum.hpp"
#include "peptkit/sim/species_counts.hpp"
#include "simulation_impl.hpp"

namespace peptkit::sim {

namespace {

template <WallShape W>
Dem<W> start_engine(W walls, const Scenario& s, std::vector<std::int64_t>& tracers,
                    std::int64_t settle_steps) {
    const std::vector<std::int64_t> counts = species_counts(s, walls.volume());
    const auto fits = [&walls](const Vec3& c, double r) {
        WallContacts touching;
        return walls.contains(c) && walls.contacts(c, r, touching) == 0;
    };
    BedFilling bed =
        fill_bed(s, counts, walls.bounds_min(), walls.bounds_max(), walls.periodic_length(), fits);
    tracers = bed.tracers;
    DemConfig config;
    config.contact.contact_time = s.contact.contact_time;
    config.contact.restitution = s.contact.restitution;
    config.contact.rolling_friction = s.contact.rolling_friction;
    config.contact.dt = s.effective_dt();
    config.friction = s.contact.friction;
    config.wall_friction = s.contact.wall_friction;
    config.motion_spec = s.drum;
    const double t0 = -static_cast<double>(settle_steps) * config.contact.dt;
    Dem<W> dem(std::move(walls), std::move(bed.particles), config, -settle_steps);
    if (bed.start_scale < 1.0) {
        if (settle_steps == 0) {
            throw ParameterError(s.source_path + ": run.settle = 0, but the bed only fits at " +
                                 format_g(bed.start_scale) +
                                 " of its size and must grow while settling: give it time");
        }
        // Grow over the first half of settling, and let the second half settle the bed.
        dem.grow_radii(bed.final_radius, t0, 0.5 * t0);
    }
    return dem;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.scenario = scenario;
    const double dt = scenario.effective_dt();
    m.settle_steps = std::llround(scenario.run.settle / dt);
    m.record_steps = std::llround(scenario.run.duration / dt);
    double max_radius = 0.0;
    for (const SpeciesSpec& sp : scenario.particles.species) {
        max_radius = std::max(max_radius, 0.5 * sp.diameter * (1.0 + sp.spread));
    }
    Drum drum = make_drum(scenario.drum, max_radius);
    m.volume = std::visit([](const auto& w) { return w.volume(); }, drum);
    m.engine = std::visit(
        [&](auto& w) -> Engine {
            return start_engine(std::move(w), m.scenario, m.tracers, m.settle_steps);
        },
        drum);
}

Simulation::~Simulation() = default;

const Scenario& Simulation::scenario() const {
    return impl_->scenario;
}

void Simulation::advance(std::int64_t steps) {
    std::visit([steps](auto& dem) { dem.run(steps); }, *impl_->engine);
}

std::int64_t Simulation::step() const {
    return std::visit([](const auto& dem) { return dem.steps(); }, *impl_->engine);
}
double Simulation::time() const {
    return std::visit([](const auto& dem) { return dem.time(); }, *impl_->engine);
}
double Simulation::dt() const {
    return impl_->scenario.effective_dt();
}
std::int64_t Simulation::settle_steps() const {
    return impl_->settle_steps;
}
std::int64_t Simulation::total_steps() const {
    return impl_->settle_steps + impl_->record_steps;
}
const Particles& Simulation::particles() const {
    return std::visit([](const auto& dem) -> const Particles& { return dem.particles(); },
                      *impl_->engine);
}
const std::vector<std::int64_t>& Simulation::tracers() const {
    return impl_->tracers;
}
const DrumMotion& Simulation::motion() const {
    return std::visit([](const auto& dem) -> const DrumMotion& { return dem.motion(); },
                      *impl_->engine);
}
double Simulation::drum_volume() const {
    return impl_->volume;
}
int Simulation::section_count() const {
    return std::visit([](const auto& dem) { return dem.walls().section_count(); }, *impl_->engine);
}
int Simulation::section_of(const Vec3& x) const {
    return std::visit([&x](const auto& dem) { return dem.walls().section_of(x); }, *impl_->engine);
}
double Simulation::periodic_length() const {
    return std::visit([](const auto& dem) { return dem.walls().periodic_length(); },
                      *impl_->engine);
}
std::uint64_t Simulation::neighbour_builds() const {
    return std::visit([](const auto& dem) { return dem.neighbours().builds(); }, *impl_->engine);
}

}  // namespace peptkit::sim
