// The wall shapes' seam (wall_contact.hpp) and the lists of shapes and models (wall_shapes.hpp):
// every listed shape satisfies WallShape, the drums are engine shapes, the models are listed in
// ContactModelKind's order and the cross product has one engine per shape and model, shape by
// shape; the contact list keeps the deepest contacts beyond its capacity; and one closed-form
// contact per shape, computed here: a sphere in a box's corner touching three faces, near a
// circular drum's wall (overlap r - (R - d), normal towards the axis) and on the bottom face of
// a pentagon's mesh (overlap r - (y - y_face), the face at y = -R cos 36 degrees), each with
// the free space's volume in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <variant>

#include "peptkit/sim/box_walls.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/mesh_walls.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim/wall_contact.hpp"
#include "peptkit/sim/wall_shapes.hpp"

using namespace peptkit::sim;

namespace {

constexpr double pi = std::numbers::pi;

template <class... W>
constexpr bool all_wall_shapes(TypeList<W...>) {
    return (WallShape<W> && ...);
}
template <class T, class... W>
constexpr bool listed(TypeList<W...>) {
    return (std::is_same_v<T, W> || ...);
}

DrumSpec drum(SectionShape shape, int n, double circumradius, double width) {
    DrumSpec spec;
    spec.omega = 0.0;
    spec.axial = AxialBoundary::walls;
    SectionSpec s;
    s.shape = shape;
    s.n = n;
    s.circumradius = circumradius;
    s.width = width;
    spec.sections = {s};
    return spec;
}

}  // namespace

TEST(WallShapes, EveryListedShapeIsAWallShapeAndTheListsAgree) {
    static_assert(all_wall_shapes(EngineShapes{}));
    static_assert(all_wall_shapes(DrumShapes{}));
    static_assert(listed<SectionDrum>(EngineShapes{}) && listed<MeshWalls>(EngineShapes{}));
    static_assert(listed<BoxWalls>(EngineShapes{}) && !listed<BoxWalls>(DrumShapes{}));
    // The models in ContactModelKind's order.
    using Models = ContactModels::as<std::variant>;
    static_assert(
        std::is_same_v<
            std::variant_alternative_t<static_cast<std::size_t>(ContactModelKind::linear), Models>,
            LinearModel>);
    static_assert(
        std::is_same_v<
            std::variant_alternative_t<static_cast<std::size_t>(ContactModelKind::hertz), Models>,
            HertzMindlinModel>);
    // One engine per shape and model, shape by shape.
    using Engines = CrossProduct<std::pair, EngineShapes, ContactModels>;
    static_assert(Engines::size == EngineShapes::size * ContactModels::size);
    using Listed = Engines::as<std::variant>;
    static_assert(
        std::is_same_v<std::variant_alternative_t<0, Listed>, std::pair<BoxWalls, LinearModel>>);
    static_assert(std::is_same_v<std::variant_alternative_t<1, Listed>,
                                 std::pair<BoxWalls, HertzMindlinModel>>);
    static_assert(std::is_same_v<std::variant_alternative_t<5, Listed>,
                                 std::pair<MeshWalls, HertzMindlinModel>>);
    // Only the mesh answers far queries slowly.
    static_assert(!wall_queries_far_are_fast<MeshWalls>);
    static_assert(wall_queries_far_are_fast<SectionDrum> && wall_queries_far_are_fast<BoxWalls>);
    SUCCEED();
}

TEST(WallContacts, BeyondItsCapacityTheShallowestContactIsDropped) {
    WallContacts list;
    for (int k = 1; k <= WallContacts::capacity; ++k) {
        list.add({Vec3::Zero(), Vec3::UnitY(), 1e-6 * k, k});
    }
    ASSERT_EQ(list.size, WallContacts::capacity);
    list.add({Vec3::Zero(), Vec3::UnitY(), 0.5e-6, 100});  // shallower than all: dropped
    list.add({Vec3::Zero(), Vec3::UnitY(), 9e-6, 101});    // replaces the shallowest (1e-6)
    EXPECT_EQ(list.size, WallContacts::capacity);
    double total = 0.0;
    bool first_kept = false, shallow_kept = false, deep_kept = false;
    for (const WallContact& c : list.items) {
        total += c.overlap;
        first_kept |= c.feature == 1;
        shallow_kept |= c.feature == 100;
        deep_kept |= c.feature == 101;
    }
    EXPECT_FALSE(first_kept);
    EXPECT_FALSE(shallow_kept);
    EXPECT_TRUE(deep_kept);
    EXPECT_NEAR(total, 1e-6 * (2 + 3 + 4 + 5 + 6 + 7 + 8 + 9), 1e-18);
    list.clear();
    EXPECT_EQ(list.size, 0);
}

TEST(WallShapes, SphereInABoxCornerTouchesItsThreeFaces) {
    const BoxWalls box(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3));
    EXPECT_NEAR(box.volume(), 0.1 * 0.2 * 0.3, 1e-15);
    const double r = 0.002;
    const Vec3 c(0.0015, 0.199, 0.0005);  // near x = 0, y = 0.2 and z = 0
    WallContacts out;
    ASSERT_EQ(box.contacts(c, r, out), 3);
    ASSERT_EQ(out.size, 3);
    const Vec3 normals[] = {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
    const double overlaps[] = {r - 0.0015, r - 0.001, r - 0.0005};
    for (int k = 0; k < 3; ++k) {
        const WallContact& w = out.items[static_cast<std::size_t>(k)];
        EXPECT_EQ(w.normal, normals[k]) << k;
        EXPECT_NEAR(w.overlap, overlaps[k], 1e-15) << k;
        // The closest point: the centre moved back along the normal by r - overlap.
        EXPECT_NEAR((w.point - (c - (r - w.overlap) * w.normal)).norm(), 0.0, 1e-15) << k;
    }
    EXPECT_TRUE(box.contains(c));
    EXPECT_FALSE(box.contains(Vec3(0.05, 0.21, 0.1)));
    WallContacts none;
    EXPECT_EQ(box.contacts(Vec3(0.05, 0.1, 0.15), r, none), 0);
}

TEST(WallShapes, SphereNearACircularDrumsWallTouchesItRadially) {
    const double R = 0.05, width = 0.02, r = 0.002;
    const SectionDrum d(drum(SectionShape::circle, 0, R, width));
    EXPECT_NEAR(d.volume(), pi * R * R * width, 1e-12 * pi * R * R * width);
    // At distance 0.0485 from the axis, in the direction (3, -4, 0) / 5, mid-width.
    const Vec3 dir(0.6, -0.8, 0.0);
    const double dist = 0.0485;
    const Vec3 c = dist * dir + Vec3(0, 0, width / 2);
    WallContacts out;
    ASSERT_EQ(d.contacts(c, r, out), 1);
    const WallContact& w = out.items[0];
    EXPECT_NEAR(w.overlap, r - (R - dist), 1e-12);
    EXPECT_NEAR((w.normal + dir).norm(), 0.0, 1e-12);
    EXPECT_NEAR((w.point - (R * dir + Vec3(0, 0, width / 2))).norm(), 0.0, 1e-12);
    EXPECT_TRUE(d.contains(c));
    EXPECT_FALSE(d.contains(0.051 * dir + Vec3(0, 0, width / 2)));
}

TEST(WallShapes, SphereOnAPentagonMeshsBottomFaceTouchesItOnce) {
    const double R = 0.0595, width = 0.02, r = 0.002;
    const DrumSpec spec = drum(SectionShape::polygon, 5, R, width);
    const MeshWalls mesh(drum_mesh(spec), r);
    // A regular pentagon of circumradius R: area 5/2 R^2 sin 72 degrees.
    const double volume = 2.5 * R * R * std::sin(2.0 * pi / 5.0) * width;
    EXPECT_NEAR(mesh.volume(), volume, 1e-9 * volume);
    const double floor = -R * std::cos(pi / 5.0);  // the bottom face
    const Vec3 c(0.01, floor + 0.0012, 0.011);
    WallContacts out;
    ASSERT_EQ(mesh.contacts(c, r, out), 1);
    const WallContact& w = out.items[0];
    EXPECT_NEAR(w.overlap, r - 0.0012, 1e-12);
    EXPECT_NEAR((w.normal - Vec3::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((w.point - Vec3(0.01, floor, 0.011)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(mesh.contains(c));
}
