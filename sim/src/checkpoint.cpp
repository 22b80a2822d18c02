#include "peptkit/sim/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/number_format.hpp"
#include "simulation_impl.hpp"

namespace peptkit::sim {

namespace {

constexpr const char* format_name = "peptkit DEM checkpoint";
// 2: the kinetic energy's parts among the records, and the measured filling (/state/fill).
constexpr std::int32_t format_version = 2;

void put(core::h5::File& f, const std::string& path, const Eigen::Matrix3Xd& m) {
    const auto n = static_cast<hsize_t>(m.cols());
    std::vector<double> v(m.data(), m.data() + m.size());
    core::h5::Dataset::write(f, path, {n, 3}, v).close();
}
void put(core::h5::File& f, const std::string& path, const Eigen::VectorXd& m) {
    std::vector<double> v(m.data(), m.data() + m.size());
    core::h5::Dataset::write(f, path, {static_cast<hsize_t>(v.size())}, v).close();
}
template <class T>
void put(core::h5::File& f, const std::string& path, const std::vector<T>& v) {
    core::h5::Dataset::write(f, path, {static_cast<hsize_t>(v.size())}, v).close();
}
void put_u32(core::h5::File& f, const std::string& path, std::span<const std::uint32_t> v) {
    put(f, path, std::vector<std::int64_t>(v.begin(), v.end()));
}

template <class T>
std::vector<T> get(const core::h5::File& f, const std::string& path) {
    return core::h5::Dataset::open(f, path).read_all<T>();
}
Eigen::Matrix3Xd get3(const core::h5::File& f, const std::string& path, std::size_t n) {
    const std::vector<double> v = get<double>(f, path);
    if (v.size() != 3 * n) {
        throw core::InputError::in_file(
            f.file_name(),
            path + ": " + std::to_string(v.size()) + " values, expected " + std::to_string(3 * n));
    }
    return Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, static_cast<Eigen::Index>(n));
}
Eigen::VectorXd get1(const core::h5::File& f, const std::string& path, std::size_t n) {
    const std::vector<double> v = get<double>(f, path);
    if (v.size() != n) {
        throw core::InputError::in_file(
            f.file_name(),
            path + ": " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
    }
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(n));
}
// A particle field read back, of the size of n particles.
void get_field(const core::h5::File& f, const std::string& path, std::size_t n,
               Eigen::Matrix3Xd& out) {
    out = get3(f, path, n);
}
void get_field(const core::h5::File& f, const std::string& path, std::size_t n,
               Eigen::VectorXd& out) {
    out = get1(f, path, n);
}
void get_field(const core::h5::File& f, const std::string& path, std::size_t n,
               std::vector<std::int32_t>& out) {
    out = get<std::int32_t>(f, path);
    if (out.size() != n) {
        throw core::InputError::in_file(f.file_name(), path + ": " + std::to_string(out.size()) +
                                                           " values, expected one per particle (" +
                                                           std::to_string(n) + ")");
    }
}

// A particle field's values are finite: a run never saves NaN or infinities (it stops before),
// and the engine would blame the time step for them.
// A bead's size and masses (radius, mass, 1/m, 1/I) are > 0 besides.
template <class Field>
void check_finite(const std::string& file, const std::string& path, const Field& field,
                  bool positive) {
    if constexpr (!std::is_same_v<Field, std::vector<std::int32_t>>) {
        const Eigen::Index rows = field.rows();
        for (Eigen::Index k = 0; k < field.size(); ++k) {
            const double v = field.data()[k];
            if (!std::isfinite(v) || (positive && !(v > 0.0))) {
                throw core::InputError::in_file(
                    file, path + ": particle " + std::to_string(k / rows) + " has " +
                              core::format_g(v) +
                              (positive ? " (expected > 0" : " (expected finite") +
                              ": a corrupt checkpoint)");
            }
        }
    }
}

// Indices stored as int64, each in [0, limit] (`what` says what they index), converted.
std::vector<std::uint32_t> get_u32(const core::h5::File& f, const std::string& path,
                                   std::int64_t limit, const std::string& what) {
    const std::vector<std::int64_t> v = get<std::int64_t>(f, path);
    for (std::size_t e = 0; e < v.size(); ++e) {
        if (v[e] < 0 || v[e] > limit) {
            throw core::InputError::in_file(f.file_name(),
                                            path + ": entry " + std::to_string(e) + " is " +
                                                std::to_string(v[e]) + " (expected 0 to " +
                                                std::to_string(limit) + ", " + what + ")");
        }
    }
    return {v.begin(), v.end()};
}

// The step and the first step against the run the scenario describes: the engine starts at
// -settle_steps and ends at total_steps (simulation.hpp).
void check_steps(const std::string& path, const Simulation& sim, std::int64_t step,
                 std::int64_t first_step) {
    const double dt = sim.dt();
    if (first_step != -sim.settle_steps()) {
        throw core::InputError::in_file(
            path, "/state/first_step: " + std::to_string(first_step) + ", expected " +
                      std::to_string(-sim.settle_steps()) +
                      " (run.settle = " + core::format_g(sim.scenario().run.settle) +
                      " s in steps of dt = " + core::format_g(dt) + " s, before time 0)");
    }
    if (step < 0 || step > sim.total_steps()) {
        // In double: a corrupt step may be near the ends of int64.
        const double t = (static_cast<double>(first_step) + static_cast<double>(step)) * dt;
        const double end = static_cast<double>(sim.total_steps() - sim.settle_steps()) * dt;
        throw core::InputError::in_file(
            path, "/state/step: " + std::to_string(step) + " (t = " + core::format_g(t) +
                      " s), expected 0 to " + std::to_string(sim.total_steps()) +
                      ", the steps of settling and of run.duration = " + core::format_g(end) +
                      " s (a --duration shorter than what the checkpoint has done, or a corrupt "
                      "step)");
    }
}

// "[3, 17, 40]", the first 10 at most.
std::string index_list(const std::vector<std::int64_t>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size() && i < 10; ++i) {
        out += (i > 0 ? ", " : "") + std::to_string(v[i]);
    }
    return out + (v.size() > 10 ? ", ... (" + std::to_string(v.size()) + ")]" : "]");
}

std::string series_group(const std::string& series_path) {
    std::string g = series_path;
    for (char& c : g) {
        if (c == '/') c = '.';
    }
    return "/records/" + g;
}

}  // namespace

void write_checkpoint(const std::string& path, Simulation& sim, const SeriesRecords& records) {
    core::Hdf5Output out(path);
    core::h5::File& f = out.file();
    {
        core::h5::Group root = f.open_group("/");
        root.set_attribute("format", format_name);
        root.set_attribute("version", std::vector<std::int32_t>{format_version});
        root.set_attribute("scenario", to_toml(sim.scenario()));
        root.set_attribute("scenario_path", sim.scenario().source_path);
        root.set_attribute("scenario_text", sim.scenario().source_text);
    }
    std::visit(
        [&](auto& dem) {
            using State = typename std::decay_t<decltype(dem)>::State;
            constexpr auto k = static_cast<std::size_t>(State::doubles);
            const Particles& p = dem.particles();
            const auto& s = dem.state();
            put(f, "/state/step", std::vector<std::int64_t>{s.step});
            put(f, "/state/first_step", std::vector<std::int64_t>{s.first_step});
            put(f, "/state/growth",
                std::vector<double>{s.growth_start, s.growth_end, s.grown_since_build});
            put(f, "/state/grown_radius", s.grown_radius);
            put(f, "/state/start_radius", s.start_radius);
            Particles::for_each_field(p, [&](const char* name, const auto& field) {
                put(f, std::string("/state/") + name, field);
            });
            put(f, "/state/tracers", sim.tracers());
            std::vector<std::int64_t> feature, used;
            std::vector<double> wall;  // normal (3) and contact state (k) per slot
            for (const auto& m : s.wall_memory) {
                used.push_back(m.used);
                for (const auto& slot : m.slot) {
                    feature.push_back(slot.feature);
                    wall.insert(wall.end(), {slot.normal.x(), slot.normal.y(), slot.normal.z()});
                    wall.resize(wall.size() + k);
                    slot.state.save(wall.data() + wall.size() - k);
                }
            }
            put(f, "/state/wall_used", used);
            put(f, "/state/wall_feature", feature);
            put(f, "/state/wall_slots", wall);
            const NeighbourList& list = dem.neighbours();
            put_u32(f, "/state/list/offset", list.offset());
            put_u32(f, "/state/list/partner", list.partner());
            std::vector<double> states(k * s.pair_state.size());
            for (std::size_t e = 0; e < s.pair_state.size(); ++e) {
                s.pair_state[e].save(states.data() + k * e);
            }
            put(f, "/state/list/history", states);
            put(f, "/state/list/reference", list.reference_position());
            put(f, "/state/list/period_builds",
                std::vector<double>{list.period(), static_cast<double>(list.builds())});
        },
        *sim.impl().engine);
    if (const std::optional<BedFill>& fill = sim.measured_fill()) {
        put(f, "/state/fill/section_fill", fill->section_fill);
        put(f, "/state/fill/packing_core_volume",
            std::vector<double>{fill->packing, fill->core_volume});
        put(f, "/state/fill/core_particles", std::vector<std::int64_t>{fill->core_particles});
    }
    for (const auto& [series, r] : records) {
        const std::string g = series_group(series);
        put(f, g + "/value", r.values);
        put(f, g + "/time", r.times_ms);
        put(f, g + "/step", r.steps);
    }
    out.commit();
}

Scenario checkpoint_scenario(const std::string& path) {
    const core::h5::File f = core::h5::File::open(path);
    const core::h5::Group root = f.open_group("/");
    if (root.string_attribute("format") != format_name) {
        throw core::InputError::in_file(path,
                                        std::string("not a checkpoint of `sim-tracer run` (no ") +
                                            "attribute format = \"" + format_name + "\")");
    }
    const std::vector<std::int32_t> version = root.numeric_attribute<std::int32_t>("version");
    if (version.size() != 1 || version[0] != format_version) {
        throw core::InputError::in_file(
            path, "a checkpoint of another version of peptkit (version " +
                      (version.empty() ? std::string("?") : std::to_string(version[0])) +
                      ", this build reads " + std::to_string(format_version) + ")");
    }
    // Read as the run read it (mesh files resolved against the scenario's folder), with its
    // text for the output's provenance.
    Scenario s =
        parse_scenario(root.string_attribute("scenario"), root.string_attribute("scenario_path"));
    s.source_text = root.string_attribute("scenario_text");
    return s;
}

SeriesRecords read_checkpoint(const std::string& path, Simulation& sim,
                              const std::vector<std::string>& series) {
    const core::h5::File f = core::h5::File::open(path);
    const std::size_t n = sim.particles().size();
    std::visit(
        [&](auto& dem) {
            using Engine = std::decay_t<decltype(dem)>;
            using State = typename Engine::State;
            constexpr auto k = static_cast<std::size_t>(State::doubles);
            Particles p;
            p.resize(n);
            Particles::for_each_field(p, [&](const char* name, auto& field) {
                get_field(f, std::string("/state/") + name, n, field);
                const std::string what(name);
                check_finite(path, "/state/" + what, field,
                             what == "radius" || what == "mass" || what == "inv_mass" ||
                                 what == "inv_inertia");
            });
            DemState<State> s;
            const std::vector<std::int64_t> step = get<std::int64_t>(f, "/state/step");
            const std::vector<std::int64_t> start = get<std::int64_t>(f, "/state/first_step");
            const std::vector<double> growth = get<double>(f, "/state/growth");
            if (step.size() != 1 || start.size() != 1 || growth.size() != 3) {
                throw core::InputError::in_file(path,
                                                "/state: step, first_step or growth malformed");
            }
            check_steps(path, sim, step[0], start[0]);
            s.step = step[0];
            s.first_step = start[0];
            s.time = static_cast<double>(s.first_step + s.step) * sim.dt();
            s.growth_start = growth[0];
            s.growth_end = growth[1];
            s.grown_since_build = growth[2];
            const std::vector<double> gr = get<double>(f, "/state/grown_radius");
            const std::vector<double> sr = get<double>(f, "/state/start_radius");
            if (gr.size() != sr.size() || (!gr.empty() && gr.size() != n)) {
                throw core::InputError::in_file(
                    path, "/state/grown_radius, start_radius: " + std::to_string(gr.size()) +
                              " and " + std::to_string(sr.size()) +
                              " values, expected none or one per particle");
            }
            s.grown_radius =
                Eigen::Map<const Eigen::VectorXd>(gr.data(), static_cast<Eigen::Index>(gr.size()));
            s.start_radius =
                Eigen::Map<const Eigen::VectorXd>(sr.data(), static_cast<Eigen::Index>(sr.size()));
            const std::vector<std::int64_t> used = get<std::int64_t>(f, "/state/wall_used");
            const std::vector<std::int64_t> feature = get<std::int64_t>(f, "/state/wall_feature");
            const std::vector<double> wall = get<double>(f, "/state/wall_slots");
            constexpr auto slots = static_cast<std::size_t>(WallMemory<State>::slots);
            if (used.size() != n || feature.size() != n * slots ||
                wall.size() != (3 + k) * n * slots) {
                throw core::InputError::in_file(path, "/state/wall_*: not one set per particle");
            }
            s.wall_memory.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                if (used[i] < 0 || used[i] > static_cast<std::int64_t>(slots)) {
                    throw core::InputError::in_file(
                        path, "/state/wall_used: particle " + std::to_string(i) + " has " +
                                  std::to_string(used[i]) + " wall contacts (0 to " +
                                  std::to_string(slots) + ")");
                }
                s.wall_memory[i].used = static_cast<int>(used[i]);
                for (std::size_t c = 0; c < slots; ++c) {
                    auto& slot = s.wall_memory[i].slot[c];
                    const std::size_t q = i * slots + c;
                    const double* w = wall.data() + (3 + k) * q;
                    slot.feature = feature[q];
                    slot.normal = Vec3(w[0], w[1], w[2]);
                    slot.state.load(w + 3);
                }
            }
            const auto last = static_cast<std::int64_t>(n) - 1;
            std::vector<std::uint32_t> offset =
                get_u32(f, "/state/list/offset", std::numeric_limits<std::uint32_t>::max(),
                        "an entry of /state/list/partner");
            std::vector<std::uint32_t> partner =
                get_u32(f, "/state/list/partner", last, "a particle");
            const std::vector<double> states = get<double>(f, "/state/list/history");
            const std::vector<double> pb = get<double>(f, "/state/list/period_builds");
            if (offset.size() != n + 1 || states.size() != k * partner.size() || pb.size() != 2) {
                throw core::InputError::in_file(path, "/state/list: malformed neighbour list");
            }
            // The number of builds so far, stored as a double: a whole number of them.
            if (!(pb[1] >= 0.0 && pb[1] <= 9007199254740992.0 && pb[1] == std::floor(pb[1]))) {
                throw core::InputError::in_file(
                    path, "/state/list/period_builds: " + core::format_g(pb[1]) +
                              " builds (expected a whole number >= 0)");
            }
            s.pair_state.resize(partner.size());
            for (std::size_t e = 0; e < s.pair_state.size(); ++e) {
                s.pair_state[e].load(states.data() + k * e);
            }
            const std::vector<std::int64_t> tracers = get<std::int64_t>(f, "/state/tracers");
            for (const std::int64_t t : tracers) {
                if (t < 0 || t >= static_cast<std::int64_t>(n)) {
                    throw core::InputError::in_file(
                        path, "/state/tracers: particle " + std::to_string(t) + " (expected 0 to " +
                                  std::to_string(n - 1) + ", one of the " + std::to_string(n) +
                                  " particles)");
                }
            }
            // The filling chose the tracers from the seed, and the output names them already.
            if (tracers != sim.tracers()) {
                throw core::InputError::in_file(
                    path, "/state/tracers: particles " + index_list(tracers) +
                              ", but the scenario's filling chose " + index_list(sim.tracers()) +
                              " (a checkpoint of another scenario or seed, or a corrupt one)");
            }
            const int species = static_cast<int>(sim.scenario().particles.species.size());
            for (std::size_t i = 0; i < n; ++i) {
                if (p.species[i] < 0 || p.species[i] >= species) {
                    throw core::InputError::in_file(
                        path, "/state/species: particle " + std::to_string(i) + " is of species " +
                                  std::to_string(p.species[i]) + " (expected 0 to " +
                                  std::to_string(species - 1) + ": the scenario has " +
                                  std::to_string(species) + " [[particles.species]])");
                }
            }
            try {
                dem.neighbours().restore(std::move(offset), std::move(partner),
                                         get3(f, "/state/list/reference", n), pb[0],
                                         static_cast<std::uint64_t>(pb[1]));
                dem.restore(std::move(p), std::move(s));
            } catch (const core::ParameterError& e) {
                throw core::InputError::in_file(path, e.what());
            }
            sim.impl().tracers = tracers;
        },
        *sim.impl().engine);
    if (f.has("/state/fill/section_fill")) {
        BedFill fill;
        fill.section_fill = get<double>(f, "/state/fill/section_fill");
        const std::vector<double> pv = get<double>(f, "/state/fill/packing_core_volume");
        const std::vector<std::int64_t> cp = get<std::int64_t>(f, "/state/fill/core_particles");
        if (fill.section_fill.size() != sim.sections().sections.size() || pv.size() != 2 ||
            cp.size() != 1) {
            throw core::InputError::in_file(path, "/state/fill: not one filling per section");
        }
        fill.packing = pv[0];
        fill.core_volume = pv[1];
        fill.core_particles = cp[0];
        sim.impl().measured_fill = std::move(fill);
    }
    SeriesRecords records;
    for (const std::string& name : series) {
        const std::string g = series_group(name);
        H5mdSeries::Records r;
        r.values = get<double>(f, g + "/value");
        r.times_ms = get<double>(f, g + "/time");
        r.steps = get<std::int64_t>(f, g + "/step");
        // The records go into the output as they are: one time per step, a whole row of values
        // per step, the steps increasing from 0 (the end of settling) up to the checkpoint's.
        const std::size_t rows = r.steps.size();
        if (r.times_ms.size() != rows ||
            (rows == 0 ? !r.values.empty() : r.values.size() % rows != 0)) {
            throw core::InputError::in_file(
                path, g + ": " + std::to_string(r.values.size()) + " values, " +
                          std::to_string(r.times_ms.size()) + " times and " + std::to_string(rows) +
                          " steps (expected a row of values and a time per step)");
        }
        for (std::size_t k = 0; k < rows; ++k) {
            const bool in_order = r.steps[k] >= 0 &&
                                  r.steps[k] <= sim.step() - sim.settle_steps() &&
                                  (k == 0 || r.steps[k] > r.steps[k - 1]);
            if (!in_order || !std::isfinite(r.times_ms[k])) {
                throw core::InputError::in_file(
                    path, g + "/step: record " + std::to_string(k) + " at step " +
                              std::to_string(r.steps[k]) + ", time " +
                              core::format_g(r.times_ms[k]) +
                              " ms (expected increasing steps from 0 to the checkpoint's " +
                              std::to_string(sim.step() - sim.settle_steps()) + ")");
            }
        }
        records.emplace_back(name, std::move(r));
    }
    return records;
}

}  // namespace peptkit::sim
