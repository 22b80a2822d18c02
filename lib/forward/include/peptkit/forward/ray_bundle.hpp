// A bundle of rays: every ray that starts at a point of a box and runs along a direction of a
// cone. The event loop bounds the optical depth of a whole bundle at once (Medium::depth_bounds,
// medium.hpp) to fold the chance that a photon crosses the medium into its candidates' rates
// (direction_sampler.hpp), the way it folds in the chance that a photon interacts in a crystal.
//
// The cone is the set of directions v / |v| for v in a box of vectors V (for a cell of a
// detector face: the vectors from the box of tracer positions to the cell; V must not hold 0),
// widened by an angle `slack` (photon A's direction lies within its acollinearity of the
// opposite of B's: the bounds below hold for d and -d alike). Or it is every direction.
//
// For a unit axis e, axial(e) bounds |d . e| and radial(e) bounds |d - (d . e) e| over the
// cone. Over the box V: |v . e| is the absolute value of a linear function, largest at a corner,
// smallest at a corner unless v . e changes sign in V (then 0); |v - (v . e) e| is convex,
// largest at a corner; |v| lies between the distance from 0 to V and its farthest corner. So
// |d . e| <= max|v . e| / min|v| and >= min|v . e| / max|v|, and likewise for the radial part,
// whose smallest value is at least sqrt(1 - axial.hi^2). A direction within angle s of d moves
// either component by at most |d' - d| <= s. Every bound is clamped to [0, 1].
// Units: mm, rad.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "peptkit/forward/geometry.hpp"

namespace peptkit::forward {

// A closed range [lo, hi] of a bounded quantity.
struct Bounds {
    double lo = 0.0, hi = 0.0;
};

// x / y for x >= 0, infinite where y is 0 (a ray that never moves along that component).
inline double ratio_or_infinity(double x, double y) {
    return y > 0.0 ? x / y : std::numeric_limits<double>::infinity();
}

// Set the points and the vectors (set_points, set_vectors: their corners are kept, so that the
// shapes' bounds for many cones from the same points cost little), or every direction.
class RayBundle {
  public:
    using Corners = std::array<Eigen::Vector3d, 8>;

    void set_points(const Box3& points) { points_ = corners(points); }
    void set_vectors(const Box3& vectors) {
        every_direction_ = false;
        vectors_ = corners(vectors);
        const Eigen::Vector3d c = Eigen::Vector3d::Zero().cwiseMax(vectors.lo).cwiseMin(vectors.hi);
        shortest_ = c.norm();
        longest_ = vectors.lo.cwiseAbs().cwiseMax(vectors.hi.cwiseAbs()).norm();
    }
    void set_every_direction() { every_direction_ = true; }
    void set_slack(double rad) { slack_ = rad; }
    const Corners& point_corners() const { return points_; }

    // Bounds of |d . e| over the cone (e a unit vector).
    Bounds axial(const Eigen::Vector3d& e) const {
        if (every_direction_) return {0.0, 1.0};
        double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
        bool positive = false, negative = false;
        for (const Eigen::Vector3d& v : vectors_) {
            const double a = v.dot(e);
            positive |= a > 0.0;
            negative |= a < 0.0;
            lo = std::min(lo, std::abs(a));
            hi = std::max(hi, std::abs(a));
        }
        if (positive && negative) lo = 0.0;
        return widened({longest_ > 0.0 ? lo / longest_ : 0.0, over_shortest(hi)});
    }
    // Bounds of |d - (d . e) e| over the cone, given axial(e).
    Bounds radial(const Eigen::Vector3d& e, const Bounds& axial_bounds) const {
        if (every_direction_) return {0.0, 1.0};
        double hi = 0.0;
        for (const Eigen::Vector3d& v : vectors_) hi = std::max(hi, (v - v.dot(e) * e).norm());
        const double a = axial_bounds.hi;
        return {std::sqrt(std::max(0.0, 1.0 - a * a)), widened({0.0, over_shortest(hi)}).hi};
    }

    static Corners corners(const Box3& box) {
        Corners c;
        for (int k = 0; k < 8; ++k) {
            c[static_cast<std::size_t>(k)] = {(k & 1) ? box.hi.x() : box.lo.x(),
                                              (k & 2) ? box.hi.y() : box.lo.y(),
                                              (k & 4) ? box.hi.z() : box.lo.z()};
        }
        return c;
    }

  private:
    // x over the distance from 0 to the box of vectors (1 if the box reaches 0: no bound).
    double over_shortest(double x) const { return shortest_ > 0.0 ? x / shortest_ : 1.0; }
    Bounds widened(Bounds b) const {
        return {std::clamp(b.lo - slack_, 0.0, 1.0), std::clamp(b.hi + slack_, 0.0, 1.0)};
    }

    Corners points_{}, vectors_{};
    double shortest_ = 0.0, longest_ = 0.0;
    double slack_ = 0.0;
    bool every_direction_ = true;
};

}  // namespace peptkit::forward
