#include "peptkit/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <variant>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/sim/bed_filling.hpp"
#include "peptkit/sim/contact_scales.hpp"
#include "peptkit/sim/dem.hpp"
#include "peptkit/sim/drum.hpp"
#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/run_size.hpp"
#include "peptkit/sim/species_counts.hpp"
#include "simulation_impl.hpp"

namespace peptkit::sim {

namespace {

// The smallest bead of each species, for the contact checks (contact_scales.hpp).
std::vector<SpeciesBead> smallest_beads(const ParticlesSpec& p) {
    std::vector<SpeciesBead> beads;
    for (const SpeciesSpec& sp : p.species) {
        const double r = 0.5 * sp.diameter * (1.0 - sp.spread);
        beads.push_back({sp.name, r, p.density * 4.0 / 3.0 * std::numbers::pi * r * r * r});
    }
    return beads;
}

// The largest distance of the walls from the axis (m).
double walls_reach(const Vec3& lo, const Vec3& hi) {
    return std::hypot(std::max(std::abs(lo.x()), std::abs(hi.x())),
                      std::max(std::abs(lo.y()), std::abs(hi.y())));
}

template <ContactModelType M, WallShape W>
Dem<W, M> start_engine(W walls, const Scenario& s, Simulation::Impl& m, bool force_size) {
    const std::string where = s.source_path.empty() ? "scenario" : s.source_path;
    // Before anything is allocated for the beads (run_size.hpp).
    check_run_size(s,
                   run_size(s, walls.volume(), walls.bounds_min(), walls.bounds_max(),
                            walls.periodic_length()),
                   force_size, core::memory_budget());
    const std::vector<std::int64_t> counts = species_counts(s, walls.volume());
    m.species_counts = counts;
    m.nominal_fill = nominal_fill(s, counts, walls.volume());
    m.sections = drum_sections(s.drum, walls);
    std::vector<std::string> names;
    for (const SpeciesSpec& sp : s.particles.species) names.push_back(sp.name);
    const double dt = s.effective_dt();
    M model = [&] {
        try {
            return M(s.contact, names, dt);
        } catch (const core::ParameterError& e) {
            throw core::ParameterError(where + ": " + e.what());
        }
    }();
    const double speed =
        largest_bead_speed(s.drum.gravity, walls_reach(walls.bounds_min(), walls.bounds_max()),
                           s.drum.omega, s.drum.rotation == RotationMode::walls);
    m.warnings =
        check_contact_scales(model, smallest_beads(s.particles), speed, dt, where).warnings;
    const auto fits = [&walls](const Vec3& c, double r) {
        WallContacts touching;
        return walls.contains(c) && walls.contacts(c, r, touching) == 0;
    };
    BedFilling bed =
        fill_bed(s, counts, walls.bounds_min(), walls.bounds_max(), walls.periodic_length(), fits);
    m.tracers = bed.tracers;
    DemSettings settings;
    settings.dt = dt;
    settings.motion_spec = s.drum;
    settings.fictitious_forces = s.drum.fictitious_forces;
    const double t0 = -static_cast<double>(m.settle_steps) * dt;
    Dem<W, M> dem(std::move(walls), std::move(bed.particles), std::move(model), settings,
                  -m.settle_steps);
    if (bed.start_scale < 1.0) {
        if (m.settle_steps == 0) {
            throw core::ParameterError(where + ": run.settle = 0, but the bed only fits at " +
                                       core::format_g(bed.start_scale) +
                                       " of its size and must grow while settling: give it time");
        }
        // Grow over the first half of settling, and let the second half settle the bed.
        dem.grow_radii(bed.final_radius, t0, 0.5 * t0);
    }
    return dem;
}

// f.template operator()<M>() for the model M of ContactModels at `index`.
template <class... M, class F>
Engine with_model(TypeList<M...>, std::size_t index, F&& f) {
    std::optional<Engine> engine;
    std::size_t k = 0;
    ((k++ == index ? (engine.emplace(f.template operator()<M>()), 0) : 0), ...);
    return std::move(*engine);
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, bool force_size)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.scenario = scenario;
    const double dt = scenario.effective_dt();
    m.settle_steps = std::llround(scenario.run.settle / dt);
    m.record_steps = std::llround(scenario.run.duration / dt);
    double max_radius = 0.0;
    for (const SpeciesSpec& sp : scenario.particles.species) {
        max_radius = std::max(max_radius, 0.5 * sp.diameter * (1.0 + sp.spread));
    }
    Drum drum = make_drum(scenario.drum, max_radius,
                          scenario.source_path.empty() ? "scenario" : scenario.source_path);
    m.volume = std::visit([](const auto& w) { return w.volume(); }, drum);
    m.engine = std::visit(
        [&](auto& w) -> Engine {
            return with_model(ContactModels{}, static_cast<std::size_t>(scenario.contact.model),
                              [&]<class M>() -> Engine {
                                  return start_engine<M>(std::move(w), m.scenario, m, force_size);
                              });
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
const std::vector<std::string>& Simulation::warnings() const {
    return impl_->warnings;
}
DemStatistics Simulation::statistics() const {
    return std::visit([](const auto& dem) { return dem.statistics(); }, *impl_->engine);
}
const DrumSections& Simulation::sections() const {
    return impl_->sections;
}
const std::vector<std::int64_t>& Simulation::species_counts() const {
    return impl_->species_counts;
}
double Simulation::nominal_fill() const {
    return impl_->nominal_fill;
}
void Simulation::measure_fill() {
    const Particles& p = particles();
    const double t = time();
    Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(p.size()));
    std::vector<int> section(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        x.col(k) = motion().drum_position(t, p.position.col(k));
        section[i] = section_of(x.col(k));
    }
    impl_->measured_fill = measure_bed_fill(impl_->sections, x, p.radius, section);
}
const std::optional<BedFill>& Simulation::measured_fill() const {
    return impl_->measured_fill;
}
std::uint64_t Simulation::neighbour_builds() const {
    return std::visit([](const auto& dem) { return dem.neighbours().builds(); }, *impl_->engine);
}

}  // namespace peptkit::sim
