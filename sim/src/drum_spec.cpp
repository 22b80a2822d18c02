// The drum's spec: section names and the kind of drum (drum_spec.hpp).
#include "peptkit/sim/drum_spec.hpp"

#include <algorithm>

namespace peptkit::sim {

std::string section_name(const DrumSpec& drum, std::size_t i) {
    const std::string& own = drum.sections.at(i).name;
    return own.empty() ? "section" + std::to_string(i) : own;
}

bool is_mesh_drum(const DrumSpec& drum) {
    return !drum.sections.empty() &&
           std::all_of(drum.sections.begin(), drum.sections.end(),
                       [](const SectionSpec& s) { return s.shape == SectionShape::mesh; });
}

}  // namespace peptkit::sim
