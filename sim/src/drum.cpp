#include "peptkit/sim/drum.hpp"

#include "peptkit/sim/stl_file.hpp"

namespace peptkit::sim {

Drum make_drum(const DrumSpec& spec, double max_radius) {
    if (spec.sections.size() == 1 && spec.sections[0].shape == SectionShape::mesh) {
        return MeshWalls(read_stl(spec.sections[0].file), max_radius);
    }
    return SectionDrum(spec);
}

}  // namespace peptkit::sim
