// The engine compiled for the linear contact model over every wall shape (dem.hpp), and the
// uniform linear law of a DemConfig.
#include "dem_impl.hpp"

namespace peptkit::sim {

LinearModel uniform_linear_model(const DemConfig& config, int species) {
    ContactSpec spec;
    spec.model = ContactModelKind::linear;
    spec.contact_time = config.contact.contact_time;
    spec.restitution = config.contact.restitution;
    spec.rolling_friction = config.contact.rolling_friction;
    spec.friction = config.friction;
    spec.wall_friction = config.wall_friction;
    std::vector<std::string> names;
    for (int s = 0; s < species; ++s) names.push_back(std::to_string(s));
    return LinearModel(spec, names, config.contact.dt);
}

template class Dem<BoxWalls, LinearModel>;
template class Dem<SectionDrum, LinearModel>;
template class Dem<MeshWalls, LinearModel>;
static_assert(EngineShapes::size == 3, "a shape added to EngineShapes is compiled here too");

}  // namespace peptkit::sim
