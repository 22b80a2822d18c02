// The wall shapes and contact models the engine is compiled for, each listed once: the drum of a
// scenario (drum.hpp) is a variant over DrumShapes, the engine of a simulation
// (simulation_impl.hpp) a variant over every pair of a drum shape and a contact model, and the
// engine is compiled for EngineShapes x ContactModels (dem_linear.cpp, dem_hertz.cpp, which
// check that they cover the lists). The shapes' traits for the engine are here too.
#pragma once

#include <cstddef>
#include <variant>

#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/contact_model.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/section_drum.hpp"

namespace peptkit::sim {

template <class... T>
struct TypeList {
    static constexpr std::size_t size = sizeof...(T);
    template <template <class...> class V>
    using as = V<T...>;
};

// The drums a scenario can describe: the analytic sections, a triangle mesh.
using DrumShapes = TypeList<SectionDrum, MeshWalls>;
// Every shape the engine runs over: the drums and the box of the validation cases.
using EngineShapes = TypeList<BoxWalls, SectionDrum, MeshWalls>;
// The contact models (contact.model): linear, hertz, in ContactModelKind's order.
using ContactModels = TypeList<LinearModel, HertzMindlinModel>;

// A mesh answers quickly only within the largest particle radius (its cell grid).
template <>
inline constexpr bool wall_queries_far_are_fast<MeshWalls> = false;

namespace type_list_detail {
template <template <class, class> class E, class Shapes, class Models>
struct Cross;
template <template <class, class> class E, class... W, class... M>
struct Cross<E, TypeList<W...>, TypeList<M...>> {
    template <class One>
    using Row = TypeList<E<One, M>...>;
    template <class... Rows>
    struct Join;
    template <class... A>
    struct Join<TypeList<A...>> {
        using type = TypeList<A...>;
    };
    template <class... A, class... B, class... Rest>
    struct Join<TypeList<A...>, TypeList<B...>, Rest...> {
        using type = typename Join<TypeList<A..., B...>, Rest...>::type;
    };
    using type = typename Join<Row<W>...>::type;
};
}  // namespace type_list_detail

// E<W, M> for every W of Shapes and M of Models, shape by shape.
template <template <class, class> class E, class Shapes, class Models>
using CrossProduct = typename type_list_detail::Cross<E, Shapes, Models>::type;

}  // namespace peptkit::sim
