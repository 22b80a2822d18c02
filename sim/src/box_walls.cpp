#include "peptkit/sim/box_walls.hpp"

#include "peptkit/core/error.hpp"

namespace peptkit::sim {

BoxWalls::BoxWalls(const Vec3& lo, const Vec3& hi, bool periodic_z)
    : lo_(lo), hi_(hi), periodic_z_(periodic_z) {
    if (!(hi.array() > lo.array()).all())
        throw core::ParameterError("box walls: hi must exceed lo");
}

int BoxWalls::contacts(const Vec3& c, double r, WallContacts& out) const {
    int added = 0;
    const int axes = periodic_z_ ? 2 : 3;
    for (int a = 0; a < axes; ++a) {
        const double below = c[a] - lo_[a], above = hi_[a] - c[a];
        if (below < r) {
            Vec3 q = c, n = Vec3::Zero();
            q[a] = lo_[a];
            n[a] = 1.0;
            out.add({q, n, r - below, 2 * a});
            ++added;
        }
        if (above < r) {
            Vec3 q = c, n = Vec3::Zero();
            q[a] = hi_[a];
            n[a] = -1.0;
            out.add({q, n, r - above, 2 * a + 1});
            ++added;
        }
    }
    return added;
}

bool BoxWalls::contains(const Vec3& c) const {
    const int axes = periodic_z_ ? 2 : 3;
    for (int a = 0; a < axes; ++a) {
        if (!(c[a] >= lo_[a] && c[a] <= hi_[a])) return false;
    }
    return true;
}

double BoxWalls::volume() const {
    return (hi_ - lo_).prod();
}

}  // namespace peptkit::sim
