// One particle of a LIGGGHTS dump as a tracer path (tracer_input_formats.hpp,
// liggghts_dump.hpp): the particle of the id chosen, from the first frame that holds it; times
// from the steps and the timestep given; velocities from vx vy vz when every frame has them
// (else fitted); split at gaps over the max gap.
#include "peptkit/core/error.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"

namespace peptkit::fields {

void read_liggghts_tracer(const std::string& path, std::optional<std::size_t> species,
                          std::vector<std::string>& names, const TracerInputOptions& o,
                          TracerInputReport& report, PathSink& sink) {
    if (!o.particle_id) {
        throw core::InputError::in_file(
            path,
            "a LIGGGHTS dump as a tracer needs the id of the particle to "
            "follow");
    }
    core::LiggghtsDumpOptions d;
    d.timestep_s = o.dump_timestep_s;
    d.need_diameter = false;
    core::LiggghtsDumpReader reader(path, d);
    core::DumpFrame f;
    TracerPath w;
    w.species = default_species(species, names);
    bool velocity = true;
    while (reader.next(f)) {
        const std::ptrdiff_t row = f.find(*o.particle_id);
        if (row < 0) {
            if (w.empty()) continue;
            throw core::InputError::in_file(
                path, "the particle of id " + std::to_string(*o.particle_id) +
                          " is missing from the frame of step " + std::to_string(f.step) +
                          ", after it appeared");
        }
        const auto i = static_cast<std::size_t>(row);
        velocity = velocity && f.has_velocity;
        w.t.push_back(f.t);
        w.x.push_back(f.x[i]);
        w.y.push_back(f.y[i]);
        w.z.push_back(f.z[i]);
        if (velocity) {
            w.vx.push_back(f.vx[i]);
            w.vy.push_back(f.vy[i]);
            w.vz.push_back(f.vz[i]);
        }
    }
    if (w.empty()) {
        throw core::InputError::in_file(
            path, "no frame of the dump (" + std::to_string(reader.frames()) +
                      " frames) holds the particle of id " + std::to_string(*o.particle_id));
    }
    if (!velocity) {  // some frame lacked them: fitted instead
        w.vx.clear();
        w.vy.clear();
        w.vz.clear();
    }
    report.tracers = 1;
    for (TracerPath& piece : split_at_gaps(w, o.filter, &report.paths))
        sink.take(whole_piece(std::move(piece)));
}

}  // namespace peptkit::fields
