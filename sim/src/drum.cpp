#include "peptkit/sim/drum.hpp"

#include "peptkit/sim/drum_sections.hpp"
#include "peptkit/sim/stl_file.hpp"

namespace peptkit::sim {

Drum make_drum(const DrumSpec& spec, double max_radius, const std::string& where) {
    if (is_mesh_drum(spec)) {
        MeshWalls walls(read_stl(spec.sections[0].file), max_radius);
        // The mesh sections as slabs of the mesh (drum_sections.hpp); one section by default.
        if (spec.sections.size() > 1 || spec.sections[0].width != 0.0) {
            walls.set_section_planes(mesh_section_planes(spec, walls.mesh(), where));
        }
        return walls;
    }
    return SectionDrum(spec);
}

}  // namespace peptkit::sim
