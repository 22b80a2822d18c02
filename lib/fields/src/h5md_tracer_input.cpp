// sim-tracer's H5MD tracers as tracer paths (tracer_input_formats.hpp; docs/formats.md,
// "Simulation output"): every tracer of /particles/tracers/position (T, P, 3) in mm, or those
// chosen, read in chunks of rows; species from /particles/tracers/species named by
// /parameters/species_name; velocities (mm/ms) from /particles/tracers/velocity when the file
// has them and they are not to be refitted; split at gaps over the max gap.
#include <algorithm>
#include <cmath>

#include "h5md_species.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/core/time_order.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"

namespace peptkit::fields {

namespace {

constexpr const char* tracer_position = "/particles/tracers/position";
constexpr const char* tracer_velocity = "/particles/tracers/velocity";

}  // namespace

void read_h5md_tracers(const std::string& path, std::optional<std::size_t> species,
                       std::vector<std::string>& names, const TracerInputOptions& o,
                       TracerInputReport& report, PathSink& sink) {
    const core::h5::File file = core::h5::File::open(path);
    const core::H5mdSeriesShape pos = core::open_h5md_series(file, tracer_position, "mm");
    const std::size_t rows = pos.frames, particles = pos.particles;
    if (particles == 0) throw core::InputError::in_file(path, "the file holds no tracers");
    core::h5::Dataset velocity;
    const bool use_velocity =
        !o.refit_velocity && file.has(std::string(tracer_velocity) + "/value");
    if (use_velocity) {
        velocity = core::h5::Dataset::open(file, std::string(tracer_velocity) + "/value");
        if (velocity.shape() != pos.value.shape()) {
            throw core::InputError::in_file(path, velocity.path() + " has shape " +
                                                      velocity.shape_text() + ", the positions " +
                                                      pos.value.shape_text());
        }
        core::check_h5md_unit(velocity, "mm ms-1");
    }
    std::vector<std::size_t> chosen = o.tracers;
    if (chosen.empty()) {
        for (std::size_t k = 0; k < particles; ++k) chosen.push_back(k);
    }
    for (std::size_t k : chosen) {
        if (k >= particles) {
            throw core::InputError::in_file(path, "tracer " + std::to_string(k) +
                                                      ": the file holds tracers 0.." +
                                                      std::to_string(particles - 1));
        }
    }
    // Species of the tracers, mapped into the run's list.
    std::vector<std::size_t> species_of(particles, 0);
    if (species) {
        std::fill(species_of.begin(), species_of.end(), *species);
    } else {
        const H5mdSpecies s = read_h5md_species(file, "/particles/tracers", particles, "tracer");
        for (std::size_t k = 0; k < particles; ++k)
            species_of[k] = species_index(names, s.names[s.index[k]]);
    }
    // Every sample of the chosen tracers is kept (t, x, y, z and the velocity): that much memory.
    core::checked_count(
        {path, pos.value.path() + " " + pos.value.shape_text(), "tracer samples"},
        static_cast<std::uint64_t>(static_cast<double>(rows) * static_cast<double>(chosen.size())),
        0, core::unknown_size, 7 * sizeof(double));
    std::vector<TracerPath> whole(chosen.size());
    for (std::size_t j = 0; j < chosen.size(); ++j) {
        whole[j].species = species_of[chosen[j]];
        whole[j].t.reserve(rows);
    }
    const std::size_t chunk = std::max<std::size_t>(1, (std::size_t{1} << 20) / (3 * particles));
    std::vector<double> p, v, t(chunk);
    core::TimeOrder times;
    for (std::size_t r0 = 0; r0 < rows; r0 += chunk) {
        const std::size_t m = std::min(chunk, rows - r0);
        p.resize(m * particles * 3);
        pos.value.read_rows(r0, m, p.data());
        pos.time.read_rows(r0, m, t.data());
        if (use_velocity) {
            v.resize(p.size());
            velocity.read_rows(r0, m, v.data());
        }
        for (std::size_t r = 0; r < m; ++r) {
            if (auto problem = times.check(t[r]); !problem.empty()) {
                throw core::InputError::in_file(
                    path, pos.time.path() + " row " + std::to_string(r0 + r) + ": " + problem);
            }
            for (std::size_t j = 0; j < chosen.size(); ++j) {
                const std::size_t at = (r * particles + chosen[j]) * 3;
                TracerPath& w = whole[j];
                for (int a = 0; a < 3; ++a) {
                    if (!std::isfinite(p[at + a]) || (use_velocity && !std::isfinite(v[at + a]))) {
                        throw core::InputError::in_file(
                            path, "row " + std::to_string(r0 + r) + ", tracer " +
                                      std::to_string(chosen[j]) +
                                      ": position or velocity is not finite");
                    }
                }
                w.t.push_back(t[r]);
                w.x.push_back(p[at]);
                w.y.push_back(p[at + 1]);
                w.z.push_back(p[at + 2]);
                if (use_velocity) {
                    w.vx.push_back(v[at]);
                    w.vy.push_back(v[at + 1]);
                    w.vz.push_back(v[at + 2]);
                }
            }
        }
    }
    report.tracers = chosen.size();
    for (TracerPath& w : whole) {
        for (TracerPath& piece : split_at_gaps(w, o.filter, &report.paths))
            sink.take(whole_piece(std::move(piece)));
        w = TracerPath{};
    }
}

}  // namespace peptkit::fields
