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
#pragma once

#include <vector>

#include "peptkit/sim/cross_section.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

class SectionDrum {
  public:
    // Throws ParameterError for a mesh section or an impossible one.
    explicit SectionDrum(const DrumSpec& spec);

    int contacts(const Vec3& c, double r, WallContacts& out) const;
    bool contains(const Vec3& c) const;
    double volume() const;
    Vec3 bounds_min() const;
    Vec3 bounds_max() const;
    double periodic_length() const;
    int section_count() const;
    int section_of(const Vec3& c) const;
};

static_assert(WallShape<SectionDrum>);

}  // namespace peptkit::sim
