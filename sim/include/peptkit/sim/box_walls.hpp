// An axis-aligned box of flat walls: the simplest WallShape, for the validation cases with
// closed-form answers (a sphere falling on a floor, bouncing, sliding; docs/dem.md, "Validation")
// and for small experiments. Faces are the six planes x, y, z = lo or hi; a sphere in a corner
// touches each face it reaches (faces only: from inside a box, edges and vertices are never the
// closest point). Optionally periodic along z (no z walls).
#pragma once

#include "peptkit/sim/wall_contact.hpp"

namespace peptkit::sim {

class BoxWalls {
  public:
    BoxWalls(const Vec3& lo, const Vec3& hi, bool periodic_z = false);

    int contacts(const Vec3& c, double r, WallContacts& out) const;
    bool contains(const Vec3& c) const;
    double volume() const;
    Vec3 bounds_min() const { return lo_; }
    Vec3 bounds_max() const { return hi_; }
    double periodic_length() const { return periodic_z_ ? hi_.z() - lo_.z() : 0.0; }
    int section_count() const { return 1; }
    int section_of(const Vec3&) const { return 0; }

  private:
    Vec3 lo_, hi_;
    bool periodic_z_;
};

static_assert(WallShape<BoxWalls>);

}  // namespace peptkit::sim
