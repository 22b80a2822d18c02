// Exact voxel traversal of a straight segment through a grid (grid.hpp): the cells the segment
// a -> b crosses, each with the fraction of the segment's length inside it.
//
// The segment p(t) = a + t (b - a), t in [0, 1], is first clipped to the grid's box (the slab
// method: t0 = max over axes of the entry parameter, t1 = min of the exit one), then walked
// cell by cell as Amanatides and Woo do (J. Amanatides, A. Woo, "A fast voxel traversal
// algorithm for ray tracing", Eurographics 1987): per axis the parameter of the next cell face,
// t_next[a] = (origin[a] + (i[a] + (d[a] > 0)) spacing[a] - a[a]) / d[a], the smallest of them
// ends the current cell's piece, and the cell index steps along that axis. A cell's fraction is
// the parameter length of its piece, which is its share of the segment's length (and so, for a
// tracer moving at constant velocity between samples, its share of the time).
//
// Conventions, chosen so every segment has one answer:
// - the box is closed: a point on its upper face belongs to the last cell;
// - inside, a point on a face between two cells belongs to the upper one (cell i spans
//   [origin + i h, origin + (i + 1) h)), so a segment lying in a face is given wholly to the
//   cells above it;
// - a zero-length segment (a == b) inside the box gives its whole weight (fraction 1) to the
//   cell holding the point;
// - pieces of zero length (touching a corner or an edge) are not visited;
// - a segment with a coordinate that is not finite lies wholly outside.
// The fractions given to visit plus the fraction returned (outside the box) sum to 1 up to
// rounding; every piece is computed from the face parameters directly (never by accumulating
// steps), so long segments do not drift.
//
//   GridTraversal walk(grid);
//   double outside = walk(a, b, [&](std::size_t cell, double fraction) { ... });
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "peptkit/fields/grid.hpp"

namespace peptkit::fields {

using Point = std::array<double, 3>;

class GridTraversal {
  public:
    explicit GridTraversal(const Grid& grid) : grid_(grid) {
        for (int a = 0; a < 3; ++a) {
            lo_[a] = grid.origin[a];
            hi_[a] = grid.origin[a] + static_cast<double>(grid.shape[a]) * grid.spacing[a];
            inv_h_[a] = 1.0 / grid.spacing[a];
            last_[a] = static_cast<double>(grid.shape[a] - 1);
            end_[a] = static_cast<double>(grid.shape[a]);
        }
        stride_[0] = grid.shape[1] * grid.shape[2];
        stride_[1] = grid.shape[2];
        stride_[2] = 1;
    }

    const Grid& grid() const { return grid_; }

    // The index along axis `a` of the cell holding the finite coordinate `x`, clamped to the
    // grid.
    std::size_t cell_along(int a, double x) const {
        double u = std::floor((x - lo_[a]) * inv_h_[a]);
        u = std::clamp(u, 0.0, last_[a]);
        return static_cast<std::size_t>(u);
    }

    // Whether point p lies in the (closed) box of the grid.
    bool contains(const Point& p) const {
        return p[0] >= lo_[0] && p[0] <= hi_[0] && p[1] >= lo_[1] && p[1] <= hi_[1] &&
               p[2] >= lo_[2] && p[2] <= hi_[2];
    }

    // The fraction of the segment a -> b inside the grid (the clipping alone).
    double inside_fraction(const Point& a, const Point& b) const {
        if (contains(a) && contains(b)) return 1.0;  // the box is convex
        double d[3], inv_d[3], t0 = 0.0, t1 = 1.0;
        return clip(a, b, d, inv_d, t0, t1) ? t1 - t0 : 0.0;
    }

    // Calls visit(cell, fraction) for every cell the segment a -> b crosses, in order from a,
    // and returns the fraction of the segment outside the grid.
    template <class Visit>
    double operator()(const Point& a, const Point& b, Visit&& visit) const {
        // Most segments between PEPT locations stay in one cell: both ends in the same cell
        // inside the box (NaN fails the comparisons and takes the general way). With the
        // scaled coordinate q in [0, shape) (floor(q) <= last), floor(q) is its truncation to
        // an integer, which is cheaper than std::floor without SSE4.1.
        {
            const double qa[3] = {(a[0] - lo_[0]) * inv_h_[0], (a[1] - lo_[1]) * inv_h_[1],
                                  (a[2] - lo_[2]) * inv_h_[2]};
            const double qb[3] = {(b[0] - lo_[0]) * inv_h_[0], (b[1] - lo_[1]) * inv_h_[1],
                                  (b[2] - lo_[2]) * inv_h_[2]};
            if (qa[0] >= 0.0 && qa[0] < end_[0] && qa[1] >= 0.0 && qa[1] < end_[1] &&
                qa[2] >= 0.0 && qa[2] < end_[2] && qb[0] >= 0.0 && qb[0] < end_[0] &&
                qb[1] >= 0.0 && qb[1] < end_[1] && qb[2] >= 0.0 && qb[2] < end_[2]) {
                const std::size_t ia[3] = {static_cast<std::size_t>(qa[0]),
                                           static_cast<std::size_t>(qa[1]),
                                           static_cast<std::size_t>(qa[2])};
                if (ia[0] == static_cast<std::size_t>(qb[0]) &&
                    ia[1] == static_cast<std::size_t>(qb[1]) &&
                    ia[2] == static_cast<std::size_t>(qb[2])) {
                    visit(ia[0] * stride_[0] + ia[1] * stride_[1] + ia[2], 1.0);
                    return 0.0;
                }
            }
        }
        double d[3], inv_d[3], t0 = 0.0, t1 = 1.0;
        if (!clip(a, b, d, inv_d, t0, t1)) return 1.0;

        // The cell at the entry point, and the parameter of the next face on each axis.
        std::size_t idx[3];
        double t_next[3];
        std::size_t cell = 0;
        for (int k = 0; k < 3; ++k) {
            idx[k] = cell_along(k, a[k] + d[k] * t0);
            cell += idx[k] * stride_[k];
            if (d[k] > 0.0) {
                t_next[k] = (face(k, idx[k] + 1) - a[k]) * inv_d[k];
            } else if (d[k] < 0.0) {
                t_next[k] = (face(k, idx[k]) - a[k]) * inv_d[k];
            } else {
                t_next[k] = std::numeric_limits<double>::infinity();
            }
        }
        double t = t0;
        for (;;) {
            const int k = t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2)
                                                : (t_next[1] < t_next[2] ? 1 : 2);
            const double end = std::min(t_next[k], t1);
            // Steps past the box (rounding at its faces) end the walk in the current cell.
            const bool last =
                t_next[k] >= t1 || (d[k] > 0.0 ? idx[k] + 1 >= grid_.shape[k] : idx[k] == 0);
            if (last) {
                if (t1 > t) visit(cell, t1 - t);
                break;
            }
            if (end > t) {
                visit(cell, end - t);
                t = end;
            }
            if (d[k] > 0.0) {
                ++idx[k];
                cell += stride_[k];
                t_next[k] = (face(k, idx[k] + 1) - a[k]) * inv_d[k];
            } else {
                --idx[k];
                cell -= stride_[k];
                t_next[k] = (face(k, idx[k]) - a[k]) * inv_d[k];
            }
        }
        return 1.0 - (t1 - t0);
    }

  private:
    // Clips a -> b to the box: false when it misses (or only touches) it; otherwise the
    // parameters [t0, t1] inside, the direction d (0 on axes where it cannot be resolved) and
    // its inverse.
    bool clip(const Point& a, const Point& b, double* d, double* inv_d, double& t0,
              double& t1) const {
        for (int k = 0; k < 3; ++k) {
            if (!(std::isfinite(a[k]) && std::isfinite(b[k]))) return false;
            d[k] = b[k] - a[k];
            inv_d[k] = 1.0 / d[k];
            if (d[k] == 0.0 || !std::isfinite(inv_d[k])) {
                d[k] = 0.0;  // too short to resolve: parallel to the faces of this axis
                if (a[k] < lo_[k] || a[k] > hi_[k]) return false;
                continue;
            }
            double ta = (lo_[k] - a[k]) * inv_d[k];
            double tb = (hi_[k] - a[k]) * inv_d[k];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
        }
        return t0 < t1;
    }

    // The coordinate of the face below cell i along axis a.
    double face(int a, std::size_t i) const {
        return lo_[a] + static_cast<double>(i) * grid_.spacing[a];
    }

    Grid grid_;
    double lo_[3], hi_[3], inv_h_[3], last_[3], end_[3];
    std::size_t stride_[3];
};

// One segment through `grid` (GridTraversal for many segments on one grid).
template <class Visit>
double traverse_segment(const Grid& grid, const Point& a, const Point& b, Visit&& visit) {
    return GridTraversal(grid)(a, b, visit);
}

}  // namespace peptkit::fields
