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
//    (point, c_z) with overlap r - distance and the 2D inward normal; for p on or outside A, the
//    closest outline point, overlap r + |distance|, normal pointing back in;
//  - each of the two planes bounding the section (z_b, |c_z - z_b| = h < r) that carries a wall:
//    an end wall faces the drum wherever p is inside A; a junction with section k (outline B,
//    different from A) is a plane contact (p, z_b), overlap r - h, normal +-z, where p is in A
//    but not in B, and otherwise the ridge: B's nearest outline points of p within sqrt(r^2 -
//    h^2) that lie strictly inside A, each a contact at (point, z_b) with overlap r - sqrt(d^2 +
//    h^2). A point p outside A gets only its side-wall contact. A sphere pushed through an end
//    wall gets the plane contact with overlap r + its depth.
// The contacts are complete when every section is at least as wide as the largest particle
// radius (a sphere then reaches at most the two planes of its own section).
//
// Feature ids: slot << 32 | local. Consecutive sections of the same outline form one wall
// segment s (in a periodic drum the last joins the first if they match); its side wall is slot
// 2 s with the outline's feature ids (edge k: k, vertex k: V + k). Boundary b (the plane z_b;
// z_0 = 0, b = 0 and the last one are the same plane in a periodic drum) is slot 2 b + 1, local
// 0 for its plane seen from below, 1 from above, 2 + 2 f for the ridge of the upper section's
// outline feature f seen from below and 3 + 2 f for the lower section's seen from above.
#pragma once

#include <vector>

#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

class SectionDrum {
  public:
    // Throws ParameterError for no section, a mesh section or an impossible one (width <= 0).
    explicit SectionDrum(const DrumSpec& spec);

    int contacts(const Vec3& c, double r, WallContacts& out) const;
    bool contains(const Vec3& c) const;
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
    // Section index of a z already wrapped into [0, length) (periodic) or any z (walls).
    int section_at(double z) const;
    // The contacts with the plane z_b bounding section j (side = +1: the plane below the
    // sphere, -1: above); across = the section beyond it, -1 for an end wall.
    int plane_contacts(const Vec3& c, double zw, double r, int j, int b, int side, int across,
                       WallContacts& out) const;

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
