// A k-d tree over points in three dimensions (Bentley, "Multidimensional binary search trees
// used for associative searching", Commun. ACM 18 (1975) 509-517; Friedman, Bentley & Finkel,
// ACM TOMS 3 (1977) 209-226): the spatial index of HDBSCAN's core distances
// (hdbscan_core_distances.hpp) and spanning tree (hdbscan_spanning_tree.hpp).
//
// Each node holds a contiguous range of the points, stored in tree order (structure of arrays,
// with each point's original index), and the bounding box of exactly those points (their
// smallest and largest coordinate on each axis, not a cell of a subdivision: every point of a
// node lies in its box bit for bit). A node of more than leaf_size points is split at the median
// of its widest axis (std::nth_element: the halves differ by at most one point); so the depth is
// about log2(n / leaf_size) and consecutive points of the tree order are close in space.
//
// Box bounds. For a query p and a node's box [lo, hi], per axis dmin = lo - p (p < lo),
// p - hi (p > hi), else 0, and dmax = max(p - lo, hi - p); the bounds are the sums of squares
// (dx*dx + dy*dy) + dz*dz as for the points. IEEE rounding is monotone, so for every point q of
// the node the computed |p_a - q_a| lies between dmin and dmax on each axis, and its squared
// distance computed by the same formula lies in [box_min2, box_max2] bit for bit: a search may
// skip a node whose box_min2 exceeds a radius, or count a node whose box_max2 is below one,
// without changing any result.
//
// The nodes are kept in preorder: a node's left child is the next node, `right` the other
// (0 for a leaf). Rebuilt for every set of points; the arrays are reused.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace peptkit::locate::hdbscan_detail {

class KdTree {
  public:
    static constexpr std::uint32_t leaf_size = 32;

    struct Node {
        double lo[3], hi[3];       // bounding box of the node's points
        std::uint32_t begin, end;  // its points: tree positions [begin, end)
        std::uint32_t right;       // the right child's node id; 0: a leaf
    };

    // Builds the tree over (x[i], y[i], z[i]) (equal lengths, n >= 1, finite).
    void build(std::span<const double> x, std::span<const double> y, std::span<const double> z);

    std::size_t size() const { return x_.size(); }
    // Coordinates in tree order, and the original index of each position.
    const double* x() const { return x_.data(); }
    const double* y() const { return y_.data(); }
    const double* z() const { return z_.data(); }
    const std::uint32_t* index() const { return index_.data(); }
    const std::vector<Node>& nodes() const { return nodes_; }

    // The squared distances from p to the nearest and farthest corner of a node's box, bounds on
    // the squared distance (dx*dx + dy*dy) + dz*dz of every point of the node (see above).
    static double box_min2(const Node& n, double px, double py, double pz) {
        const double dx = px < n.lo[0] ? n.lo[0] - px : (px > n.hi[0] ? px - n.hi[0] : 0.0);
        const double dy = py < n.lo[1] ? n.lo[1] - py : (py > n.hi[1] ? py - n.hi[1] : 0.0);
        const double dz = pz < n.lo[2] ? n.lo[2] - pz : (pz > n.hi[2] ? pz - n.hi[2] : 0.0);
        return dx * dx + dy * dy + dz * dz;
    }
    static double box_max2(const Node& n, double px, double py, double pz) {
        const double dx = std::max(px - n.lo[0], n.hi[0] - px);
        const double dy = std::max(py - n.lo[1], n.hi[1] - py);
        const double dz = std::max(pz - n.lo[2], n.hi[2] - pz);
        return dx * dx + dy * dy + dz * dz;
    }

  private:
    std::uint32_t build_node(std::uint32_t begin, std::uint32_t end);

    struct Point {
        double c[3];
        std::uint32_t index;
    };
    std::vector<Point> points_;  // during the build, in tree order
    std::vector<double> x_, y_, z_;
    std::vector<std::uint32_t> index_;
    std::vector<Node> nodes_;
};

// Whether HDBSCAN of n points with k = min_samples goes through the k-d tree (core distances
// and spanning tree on it) rather than the brute force (hdbscan.cpp), when the options leave
// the choice (HdbscanSearch::automatic): both are exact and give the same clustering bit for
// bit. The tree's time per point grows about as a + b k (a walk of the tree, then the points
// near the core distance), the brute force's as c n in faster loops. Measured with
// tests/bench/bench_hdbscan.cpp (two blobs in noise, one thread, AVX2, leaves of 16; those of
// 32 are some 8 % faster): at n = 5000, 3.6 us per point at k = 10, 4.9 at k = 50, 9.8 at
// k = 500 on the tree, 5.4 by brute force (17.7 at n = 20,000): so a of about 3.5 us and b of
// 13.5 ns against c of about 1 ns, and the tree pays when n > 3500 + 13.5 k. PEPT-ML's first pass
// for two tracers (k = 7.5 % of some 600 cutpoints) stays with the brute force; for eight tracers
// (k = 1.9 % of several thousand) it takes the tree.
inline bool kd_tree_pays(std::size_t n, std::size_t k) {
    return n >= 3500 + 14 * k;
}

}  // namespace peptkit::locate::hdbscan_detail
