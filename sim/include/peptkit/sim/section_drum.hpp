// The analytic drum: sections along the axis, each a prism of a cross-section (cross_section.hpp:
// circle, regular polygon {n}, regular star polygon {n/m}), closed by solid end walls or
// periodic along z; between two sections of different shape, the wall is the part of one
// cross-section outside the other (at the junction plane, facing each side's own section).
// Satisfies WallShape (wall_contact.hpp).
//
// Contacts are the local minima of the distance from the sphere's centre to the drum's surface:
//  - on a section's side wall: the local minima of the 2D distance from the centre's (x, y) to
//    the cross-section's outline (a foot inside an edge, or a reflex vertex whose two edges
//    both have it as their closest point), at the centre's height;
//  - at a junction or an end wall: the plane, where the centre's (x, y) lies in this section
//    but not in the one across; otherwise the ridge of the section across (its outline at the
//    junction, where it lies inside this section), at the 2D local minima of its outline.
// Each is counted once: a sphere in a reflex corner or over a ridge touches one point; a sphere
// in a star's tip, or in the corner of a side wall and an end wall, touches both faces.
//
// In detail, for a sphere of centre c (its (x, y) p) and radius r in section j (of outline A):
//  - side wall: A's nearest outline points of p within r (cross_section.hpp), each a contact at
//    (point, c_z) with overlap r - distance and the 2D inward normal (for p on or outside A,
//    see below);
//  - each of the two planes bounding the section (z_b, |c_z - z_b| = h < r) that carries a wall:
//    an end wall faces the drum wherever p is inside A; a junction with section k (outline B,
//    different from A) is a plane contact (p, z_b), overlap r - h, normal +-z, where p is in A
//    but not in B, and otherwise the ridge: B's nearest outline points of p within sqrt(r^2 -
//    h^2) that lie strictly inside A, each a contact at (point, z_b) with overlap r - sqrt(d^2 +
//    h^2).
// These contacts of centres in the free space are unchanged by what follows.
//
// A centre outside the free space (a sphere pushed through a wall: rare with a stiff contact,
// not with a soft one, t_c = 5 ms at 1.5 m/s say) is pushed back out by the shortest way, never
// sideways into a wall it did not cross. The centre cannot tell which wall it came through; the
// nearest way back (the choice of a signed distance, as for the mesh walls) is the one that
// continues the contact it had just before wherever it has crossed less deep than it is far
// from every other wall:
//  - p inside A, past an end wall (z < 0 or z > length): the end wall's plane, overlap r + depth,
//    normal back in, with A's side-wall contacts as in the free space (the corner of the two);
//  - p on or outside A: the least deep of the ways out, (i) back through A's side wall,
//    |distance| deep, or (ii) back across a junction plane of the section into the section k
//    across it (outline B), when the centre is h past the plane and p is d from B (0 inside B):
//    sqrt(d^2 + h^2) deep. (i): A's closest outline point, overlap r + |distance|, normal back in.
//    (ii): the contacts the sphere has in section k, at its own z: for p inside B the plane
//    (overlap r + h, normal back towards section k, the plane's own feature id, so that its
//    tangential spring carries on) and B's side-wall contacts; for p outside B (through the
//    corner of B's side wall and the plane), B's closest outline point, overlap r + d.
// So a sphere in the pentagon over the junction wall whose centre crosses the plane gets the
// plane back, overlap r + h, normal into the pentagon's section (it used to be taken as in the
// pentagram's section, outside its outline, and pushed sideways to the star's nearest edge with
// an overlap of r plus up to 21 mm); near the ridge, where the pentagram's side wall is closer
// than the plane, it goes back into the pentagram through that wall.
// The contacts are complete when every section is at least as wide as the largest particle
// radius (a sphere then reaches at most the two planes of its own section).
//
// Feature ids: slot << 32 | local. Consecutive sections of the same outline form one wall
// segment s (in a periodic drum the last joins the first if they match); its side wall is slot
// 2 s with the outline's feature ids (edge k: k, vertex k: V + k). Boundary b (the plane z_b;
// z_0 = 0, b = 0 and the last one are the same plane in a periodic drum) is slot 2 b + 1, local
// 0 for its plane seen from below, 1 from above, 2 + 2 f for the ridge of the upper section's
// outline feature f seen from below and 3 + 2 f for the lower section's seen from above.
//
// A wall neighbour list (as LIGGGHTS keeps one for its meshes): plan(c, r, margin) records what
// a sphere can touch while it moves (in the drum frame) and grows by less than margin in all:
// its section, the outline edges of its side wall within r + margin, and for each junction
// plane of the section whether its centre is inside the outline across by more than margin
// (the ridge's edges within r + margin then) or outside it by more (the plane alone). A
// centre within margin of an outline, or in an outline of more than 32 edges, gets no plan
// (every query full). contacts(c, r, plan, out) then tests only those edges: the same contacts
// in the same order as contacts(c, r, out), bit for bit, while the plan holds; a sphere that
// has left the plan's section gets the full query.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

class SectionDrum {
  public:
    // Throws ParameterError for no section, a mesh section or an impossible one (width <= 0).
    explicit SectionDrum(const DrumSpec& spec);

    int contacts(const Vec3& c, double r, WallContacts& out) const;
    bool contains(const Vec3& c) const;

    struct Plan {
        int section = -1;  // -1: no plan, every query full
        std::uint32_t side = 0;
        std::array<std::uint32_t, 2> ridge{0, 0};        // the planes below and above
        std::array<std::int8_t, 2> across_inside{0, 0};  // 1: inside the outline across
    };
    Plan plan(const Vec3& c, double r, double margin) const;
    int contacts(const Vec3& c, double r, const Plan& plan, WallContacts& out) const;
    double volume() const { return volume_; }
    Vec3 bounds_min() const { return lo_; }
    Vec3 bounds_max() const { return hi_; }
    double periodic_length() const { return periodic_ ? length_ : 0.0; }
    int section_count() const { return static_cast<int>(section_.size()); }
    // Periodic: z taken modulo the period; walls: the nearest section for z outside [0, length).
    int section_of(const Vec3& c) const;

    // The cross-section of section j and where it starts along z (m); the drum's length.
    const CrossSection& section(int j) const { return section_[static_cast<std::size_t>(j)]; }
    double section_start(int j) const { return z_[static_cast<std::size_t>(j)]; }
    double length() const { return length_; }
    bool periodic() const { return periodic_; }
    // Whether the plane z_b (0 <= b <= section_count()) carries a wall (an end wall, or a
    // junction between different outlines), and the wall segment of section j (feature ids).
    bool has_wall(int b) const { return wall_[static_cast<std::size_t>(b)] != 0; }
    int segment_of_section(int j) const { return segment_[static_cast<std::size_t>(j)]; }

  private:
    // Where a centre outside its section's outline is taken back to: the section whose contacts
    // it gets, and its z in that section's frame (shifted by the period across a wrap).
    struct Crossing {
        int section;
        double z;
    };

    // Section index of a z already wrapped into [0, length) (periodic) or any z (walls).
    int section_at(double z) const;
    // The outline of section j's side wall (the first section of its wall segment).
    const CrossSection& side_outline(int j) const {
        return section_[static_cast<std::size_t>(wall_shape_[static_cast<std::size_t>(j)])];
    }
    // The shortest way out for a centre at zw in section j whose (x, y) p lies outside its
    // outline, side_depth (m) beyond it: section j itself (back through its side wall) or the
    // section across a junction plane the centre has crossed, whichever is the nearer.
    Crossing way_out(const Vec2& p, double zw, int j, double side_depth) const;
    // The contacts of a sphere at zw taken as in section j; may_cross: a centre outside the
    // outline may be taken to the section across a junction plane (way_out()).
    // (Inlined into contacts(): the query of every particle at every step.)
    template <bool may_cross>
    [[gnu::always_inline]] inline int section_contacts(const Vec3& c, double zw, double r, int j,
                                                       WallContacts& out) const;
    // The contacts of a sphere whose (x, y) is inside section j's outline: its side-wall points
    // `side`, then the planes bounding the section (through the plan, if given).
    [[gnu::always_inline]] inline int inside_contacts(const Vec3& c, double zw, double r, int j,
                                                      const OutlinePoints& side, const Plan* plan,
                                                      WallContacts& out) const;
    // The contacts with the plane z_b bounding section j (side = +1: the plane below the
    // sphere, -1: above); across = the section beyond it, -1 for an end wall; ridge: the
    // plan's answer for this plane (nullptr: none).
    int plane_contacts(const Vec3& c, double zw, double r, int j, int b, int side, int across,
                       WallContacts& out, const Plan* plan = nullptr) const;

    std::vector<CrossSection> section_;
    std::vector<double> z_;        // section_count() + 1 boundaries, z_0 = 0
    std::vector<int> segment_;     // per section
    std::vector<int> wall_shape_;  // per section: the first section of its segment
    std::vector<char> wall_;       // per boundary
    bool periodic_ = false;
    double length_ = 0.0, volume_ = 0.0;
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
};

static_assert(WallShape<SectionDrum>);

}  // namespace peptkit::sim
