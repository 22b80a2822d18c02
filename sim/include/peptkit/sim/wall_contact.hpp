// What a wall shape tells the contact loop about a sphere touching it: geometry only (S. Plimpton
// et al.'s and HOOMD's walls-supply-geometry seam). The force comes from the one contact law.
//
// A wall shape W (section_drum.hpp, mesh_walls.hpp) satisfies the WallShape concept:
//   w.contacts(c, r, out)  every contact of the sphere (centre c, radius r, in the drum frame, m)
//                          with the wall, each counted once: a face, an edge or a vertex, the
//                          local minima of the distance from c to the wall closer than r. A sphere
//                          on the edge between two faces or in a reflex corner gets one contact;
//                          a sphere in a convex corner (a star's tip) touching both faces gets two.
//                          Appends them to out (out.add) and returns how many it added.
//   w.contains(c)          whether the point c lies inside the drum (the free space)
//   w.volume()             m^3 of the free space
//   w.bounds_min(), w.bounds_max()   an axis-aligned box around the free space, m
//   w.periodic_length()    the axial period (m) if the drum is periodic along z, else 0
//   w.section_count(), w.section_of(c)   the axial sections (observables count particles in
//                          each): how many, and which one holds the point c (0-based)
// The drum's axis is z, through x = y = 0; sections run along +z from z = 0.
#pragma once

#include <array>
#include <concepts>
#include <cstdint>

#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

struct WallContact {
    Vec3 point;            // m, the closest point of the wall
    Vec3 normal;           // unit, from the wall towards the sphere's centre
    double overlap;        // m, r - |c - point| (> 0)
    std::int64_t feature;  // identifies the face, edge or vertex (stable from step to step)
};

struct WallContacts {
    static constexpr int capacity = 8;
    std::array<WallContact, capacity> items;
    int size = 0;
    void clear() { size = 0; }
    // Adds a contact; beyond the capacity the shallowest one is dropped.
    void add(const WallContact& c);
};

template <class W>
concept WallShape = requires(const W& w, const Vec3& c, double r, WallContacts& out) {
    { w.contacts(c, r, out) } -> std::same_as<int>;
    { w.contains(c) } -> std::same_as<bool>;
    { w.volume() } -> std::convertible_to<double>;
    { w.bounds_min() } -> std::convertible_to<Vec3>;
    { w.bounds_max() } -> std::convertible_to<Vec3>;
    { w.periodic_length() } -> std::convertible_to<double>;
    { w.section_count() } -> std::convertible_to<int>;
    { w.section_of(c) } -> std::convertible_to<int>;
};

// Whether a shape answers contacts() for a reach beyond the largest particle radius as quickly as
// within it (the engine then skips the wall queries of particles out of the walls' reach,
// dem.hpp). True unless a shape's traits say otherwise (wall_shapes.hpp).
template <class W>
inline constexpr bool wall_queries_far_are_fast = true;

// A shape with a wall neighbour list (section_drum.hpp): plan(c, r, margin) tells which of its
// features a sphere at c of radius r can touch while it moves and grows by less than margin,
// and contacts(c, r, plan, out) answers contacts(c, r, out) through the plan, bit for bit.
template <class W>
concept PlannedWalls = requires(const W& w, const Vec3& c, double r, WallContacts& out,
                                const typename W::Plan& plan) {
    { w.plan(c, r, r) } -> std::same_as<typename W::Plan>;
    { w.contacts(c, r, plan, out) } -> std::same_as<int>;
};

// The plan of a shape (an empty one where it has none).
template <class W>
struct WallPlanOf {
    struct type {};
};
template <PlannedWalls W>
struct WallPlanOf<W> {
    using type = typename W::Plan;
};
template <class W>
using WallPlan = typename WallPlanOf<W>::type;

}  // namespace peptkit::sim
