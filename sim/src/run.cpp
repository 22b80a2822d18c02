#include "peptkit/sim/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/progress.hpp"
#include "peptkit/sim/bed_fill.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/h5md_file.hpp"
#include "peptkit/sim/observables.hpp"
#include "peptkit/sim/simulation.hpp"
#include "peptkit/sim/units.hpp"

namespace peptkit::sim {

namespace {

// Steps between two records of an interval (at least one). An interval longer than the
// recording gives its one record at time 0: beyond 2^63 steps llround is undefined, and an
// interval of 1e300 s once gave a record every step.
std::int64_t every(double interval, double dt, std::int64_t record_steps) {
    const double steps = interval / dt;
    if (!(steps < static_cast<double>(record_steps) + 1.0)) return record_steps + 1;
    return std::max<std::int64_t>(1, std::llround(steps));
}

// The H5MD file of a run and its series, written record by record.
class RunRecorder {
  public:
    RunRecorder(const Simulation& sim, const RunOptions& options)
        : file_(options.output, options.author) {
        const Scenario& s = sim.scenario();
        const Particles& p = sim.particles();
        const std::array<bool, 3> periodic{false, false, sim.periodic_length() > 0.0};
        H5mdParticles tracers;
        tracers.periodic = periodic;
        for (std::int64_t i : sim.tracers()) {
            tracers.species.push_back(p.species[static_cast<std::size_t>(i)]);
            tracers.diameter_m.push_back(2.0 * final_radius(sim, i));
            tracers.id.push_back(i);
        }
        file_.add_particles("tracers", tracers);
        const auto nt = static_cast<hsize_t>(sim.tracers().size());
        tracer_position_ = add("/particles/tracers/position", {nt, 3}, "mm", mm_per_m);
        tracer_velocity_ =
            add("/particles/tracers/velocity", {nt, 3}, "mm ms-1", mm_per_ms_per_m_per_s);
        const auto n = static_cast<hsize_t>(p.size());
        if (s.output.snapshot_interval > 0.0) {
            H5mdParticles all;
            all.periodic = periodic;
            for (std::size_t i = 0; i < p.size(); ++i) {
                all.species.push_back(p.species[i]);
                all.diameter_m.push_back(2.0 * final_radius(sim, static_cast<std::int64_t>(i)));
            }
            file_.add_particles("all", all);
            const hsize_t chunk =
                std::clamp<hsize_t>((1u << 20) / (24 * std::max<hsize_t>(n, 1)), 1, 64);
            snapshot_ = add("/particles/all/position", {n, 3}, "mm", mm_per_m, chunk);
        }
        const auto ns = static_cast<hsize_t>(s.particles.species.size());
        const auto nc = static_cast<hsize_t>(sim.section_count());
        energy_ = add("/observables/kinetic_energy", {}, "J", 1.0);
        energy_by_species_ = add("/observables/kinetic_energy_by_species", {ns}, "J", 1.0);
        centre_ = add("/observables/centre_of_mass", {ns, 3}, "mm", mm_per_m);
        sections_ = add("/observables/section_count", {nc, ns}, "", 1.0);
        translational_ = add("/observables/kinetic_energy_translational", {}, "J", 1.0);
        rotational_ = add("/observables/kinetic_energy_rotational", {}, "J", 1.0);
        translational_by_species_ =
            add("/observables/kinetic_energy_translational_by_species", {ns}, "J", 1.0);
        rotational_by_species_ =
            add("/observables/kinetic_energy_rotational_by_species", {ns}, "J", 1.0);
        offset_ = sim.sections().axial_offset;
        std::vector<std::string> names;
        std::vector<double> diameters;
        for (const SpeciesSpec& sp : s.particles.species) {
            names.push_back(sp.name);
            diameters.push_back(sp.diameter);
        }
        // The scenario as run (overrides applied, every default filled in), the file's own text
        // and what made the file.
        file_.set_parameters(names, diameters, to_toml(s), s.source_text, options.provenance);
        // The sections (drum frame, mm) and their nominal filling, the beads of each species.
        std::vector<std::string> section_names;
        std::vector<double> bounds;
        for (const DrumSection& c : sim.sections().sections) {
            section_names.push_back(c.name);
            bounds.insert(bounds.end(), {c.z_min, c.z_max});
        }
        const hsize_t sections = section_names.size();
        file_.add_parameter("section_name", section_names).close();
        file_.add_parameter("section_bounds", {sections, 2}, bounds, "mm", mm_per_m).close();
        file_
            .add_parameter("section_fill_nominal", {sections},
                           std::vector<double>(sections, sim.nominal_fill()))
            .close();
        file_.add_parameter("species_count", sim.species_counts()).close();
    }

    // /parameters/section_fill_measured, once the fill is measured (bed_fill.hpp).
    void fill(const Simulation& sim) {
        const BedFill& f = *sim.measured_fill();
        core::h5::Dataset d =
            file_.add_parameter("section_fill_measured", {f.section_fill.size()}, f.section_fill);
        d.set_attribute("packing_measured", std::vector<double>{f.packing});
        d.set_attribute("packing_nominal", std::vector<double>{sim.scenario().particles.packing});
        d.set_attribute("core_particles", std::vector<std::int64_t>{f.core_particles});
        d.set_attribute("method",
                        "at the end of settling: the solid volume of the beads whose centres lie "
                        "in the section, over its volume, divided by packing_measured, the solid "
                        "fraction of the bed's core (1.5 largest diameters from the side walls "
                        "and below the free surface; docs/dem.md)");
        d.close();
    }

    void tracers(const Simulation& sim, std::int64_t step, double t) {
        const Particles& p = sim.particles();
        const DrumMotion& motion = sim.motion();
        const ZRotation to_lab = motion.to_lab(t);
        values_.clear();
        velocities_.clear();
        for (std::int64_t i : sim.tracers()) {
            const Vec3 x = p.position.col(i), v = p.velocity.col(i);
            const Vec3 xl = to_lab(x), vl = motion.lab_velocity(t, x, v);
            values_.insert(values_.end(), {xl.x(), xl.y(), axial(xl.z())});
            velocities_.insert(velocities_.end(), {vl.x(), vl.y(), vl.z()});
        }
        tracer_position_->append(step, t, values_);
        tracer_velocity_->append(step, t, velocities_);
    }

    void snapshot(const Simulation& sim, std::int64_t step, double t) {
        if (snapshot_ == nullptr) return;
        const Particles& p = sim.particles();
        const ZRotation to_lab = sim.motion().to_lab(t);
        values_.resize(3 * p.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 xl = to_lab(p.position.col(static_cast<Eigen::Index>(i)));
            values_[3 * i] = xl.x();
            values_[3 * i + 1] = xl.y();
            values_[3 * i + 2] = axial(xl.z());
        }
        snapshot_->append(step, t, values_);
    }

    void observables(const Simulation& sim, std::int64_t step, double t) {
        const Observables o = observe(sim);
        energy_->append(step, t, std::span<const double>(&o.kinetic_energy, 1));
        energy_by_species_->append(step, t, o.kinetic_energy_by_species);
        centre_->append(step, t, o.centre_of_mass);
        sections_->append(step, t, o.section_count);
        translational_->append(step, t,
                               std::span<const double>(&o.kinetic_energy_translational, 1));
        rotational_->append(step, t, std::span<const double>(&o.kinetic_energy_rotational, 1));
        translational_by_species_->append(step, t, o.kinetic_energy_translational_by_species);
        rotational_by_species_->append(step, t, o.kinetic_energy_rotational_by_species);
    }

    void commit() { file_.commit(); }

    // For checkpoints: the records so far, and the records of an earlier process put back.
    SeriesRecords records() const {
        SeriesRecords r;
        for (const auto& [name, series] : named_) r.emplace_back(name, series->records_so_far());
        return r;
    }
    std::vector<std::string> series_names() const {
        std::vector<std::string> names;
        for (const auto& entry : named_) names.push_back(entry.first);
        return names;
    }
    void append_stored(const SeriesRecords& records) {
        for (const auto& [name, r] : records) {
            for (auto& [own, series] : named_) {
                if (own == name) series->append_stored(r);
            }
        }
    }

  private:
    H5mdSeries* add(const std::string& path, const std::vector<hsize_t>& shape,
                    const std::string& unit, double scale, hsize_t chunk = 256) {
        H5mdSeries* s = &file_.add_series(path, shape, unit, scale, chunk);
        named_.emplace_back(path, s);
        return s;
    }
    static double final_radius(const Simulation& sim, std::int64_t i) {
        // Masses are those of the final size (bed_filling.hpp): r = (3 m / (4 pi rho))^(1/3).
        const double m = sim.particles().mass[i];
        return std::cbrt(3.0 * m /
                         (4.0 * 3.14159265358979323846 * sim.scenario().particles.density));
    }

    // z of the simulation into the drum frame's (drum_sections.hpp); only where it moves, so
    // that a drum without an offset keeps every bit (-0 + 0 would be +0).
    double axial(double z) const { return offset_ != 0.0 ? z + offset_ : z; }

    H5mdFile file_;
    H5mdSeries *tracer_position_ = nullptr, *tracer_velocity_ = nullptr, *snapshot_ = nullptr;
    H5mdSeries *energy_ = nullptr, *energy_by_species_ = nullptr, *centre_ = nullptr,
               *sections_ = nullptr;
    H5mdSeries *translational_ = nullptr, *rotational_ = nullptr,
               *translational_by_species_ = nullptr, *rotational_by_species_ = nullptr;
    double offset_ = 0.0;
    std::vector<double> values_, velocities_;
    std::vector<std::pair<std::string, H5mdSeries*>> named_;
};

}  // namespace

RunSummary run_scenario(const Scenario& scenario, const RunOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Simulation sim(scenario, options.force_size);
    if (options.warn) {
        for (const std::string& w : sim.warnings()) options.warn(w);
    }
    RunRecorder recorder(sim, options);
    if (!options.resume.empty()) {
        recorder.append_stored(read_checkpoint(options.resume, sim, recorder.series_names()));
        // A checkpoint from after settling carries the filling measured then.
        if (sim.measured_fill()) recorder.fill(sim);
    }
    auto last_checkpoint = std::chrono::steady_clock::now();
    const auto checkpoint = [&] {
        write_checkpoint(options.checkpoint, sim, recorder.records());
        last_checkpoint = std::chrono::steady_clock::now();
    };
    const double dt = sim.dt();
    const std::int64_t settle = sim.settle_steps();
    const std::int64_t total = sim.total_steps();
    const std::int64_t recorded_steps = total - settle;
    const std::int64_t tracer_every = every(scenario.output.tracer_interval, dt, recorded_steps);
    const std::int64_t snapshot_every =
        scenario.output.snapshot_interval > 0.0
            ? every(scenario.output.snapshot_interval, dt, recorded_steps)
            : 0;
    const std::int64_t observable_every =
        every(scenario.output.observable_interval, dt, recorded_steps);
    RunSummary summary;
    summary.particles = static_cast<std::int64_t>(sim.particles().size());
    core::Progress progress("sim-tracer run", options.progress);
    // Blocks of steps end at every record and at least every 200 steps (for the stop flag).
    const std::int64_t block = 200;
    const std::int64_t first = sim.step();
    // A checkpoint is written after the records of its step: a resumed run does not repeat them.
    bool recorded = !options.resume.empty();
    while (true) {
        const std::int64_t k = sim.step();
        const std::int64_t rel = k - settle;
        if (rel == 0 && !sim.measured_fill()) {
            // The end of settling: the bed's filling as it settled.
            sim.measure_fill();
            recorder.fill(sim);
        }
        if (rel >= 0 && !recorded) {
            const double t = static_cast<double>(rel) * dt;
            if (rel % tracer_every == 0) {
                recorder.tracers(sim, rel, t);
                ++summary.tracer_records;
            }
            if (snapshot_every > 0 && rel % snapshot_every == 0) {
                recorder.snapshot(sim, rel, t);
                ++summary.snapshots;
            }
            if (rel % observable_every == 0) {
                recorder.observables(sim, rel, t);
                ++summary.observable_records;
            }
        }
        recorded = false;
        if (k >= total) break;
        if (options.stop != nullptr && options.stop->load()) {
            if (!options.checkpoint.empty()) checkpoint();
            throw core::Interrupted();
        }
        if (!options.checkpoint.empty() &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint)
                    .count() > options.checkpoint_interval_s) {
            checkpoint();
        }
        // Up to the next record (or the end of settling) but no more than a block.
        std::int64_t next = std::min(total, k + block);
        if (rel < 0) {
            next = std::min(next, settle);
        } else {
            for (std::int64_t e : {tracer_every, snapshot_every, observable_every}) {
                if (e > 0) next = std::min(next, settle + (rel / e + 1) * e);
            }
        }
        sim.advance(next - k);
        if (options.after_block) options.after_block(sim.step(), total);
        if (progress.enabled()) {
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const double done = static_cast<double>(sim.step() - first);
            const double rate = done * static_cast<double>(summary.particles) / wall;
            const double left = wall / done * static_cast<double>(total - sim.step());
            progress.update(
                static_cast<std::uint64_t>(sim.step()), static_cast<std::uint64_t>(total),
                "t = " + core::format_g(sim.time(), 4) + " s, " + core::format_g(rate / 1e6, 3) +
                    " M particle-steps/s, " + core::format_g(left, 3) + " s left");
        }
    }
    progress.finish();
    recorder.commit();
    summary.steps = sim.step() - first;
    summary.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t j = 0; j < sim.sections().sections.size(); ++j) {
        summary.section_names.push_back(sim.sections().sections[j].name);
        summary.fill_nominal.push_back(sim.nominal_fill());
    }
    if (sim.measured_fill()) {
        summary.fill_measured = sim.measured_fill()->section_fill;
        summary.packing_measured = sim.measured_fill()->packing;
        summary.core_particles = sim.measured_fill()->core_particles;
    }
    summary.packing_nominal = scenario.particles.packing;
    summary.largest_wall_overlap = sim.statistics().largest_wall_overlap;
    summary.largest_pair_overlap = sim.statistics().largest_pair_overlap;
    summary.particle_steps_per_second = static_cast<double>(summary.steps) *
                                        static_cast<double>(summary.particles) /
                                        summary.wall_seconds;
    return summary;
}

}  // namespace peptkit::sim
