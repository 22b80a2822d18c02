// The engine compiled for the Hertz-Mindlin contact model over every wall shape (dem.hpp).
#include "dem_impl.hpp"

namespace peptkit::sim {

template class Dem<BoxWalls, HertzMindlinModel>;
template class Dem<SectionDrum, HertzMindlinModel>;
template class Dem<MeshWalls, HertzMindlinModel>;
static_assert(EngineShapes::size == 3, "a shape added to EngineShapes is compiled here too");
static_assert(ContactModels::size == 2, "a model added to ContactModels needs a file like this");

}  // namespace peptkit::sim
