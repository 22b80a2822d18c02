// The k-d tree of HDBSCAN (the structure and its bounds are described in hdbscan_kd_tree.hpp).
#include "hdbscan_kd_tree.hpp"

#include <algorithm>

namespace peptkit::locate::hdbscan_detail {

void KdTree::build(std::span<const double> x, std::span<const double> y,
                   std::span<const double> z) {
    const std::size_t n = x.size();
    points_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        points_[i] = {{x[i], y[i], z[i]}, static_cast<std::uint32_t>(i)};
    nodes_.clear();
    build_node(0, static_cast<std::uint32_t>(n));
    x_.resize(n);
    y_.resize(n);
    z_.resize(n);
    index_.resize(n);
    for (std::size_t r = 0; r < n; ++r) {
        x_[r] = points_[r].c[0];
        y_[r] = points_[r].c[1];
        z_[r] = points_[r].c[2];
        index_[r] = points_[r].index;
    }
}

std::uint32_t KdTree::build_node(std::uint32_t begin, std::uint32_t end) {
    const auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    Node box{};
    box.begin = begin;
    box.end = end;
    box.right = 0;
    for (int a = 0; a < 3; ++a) {
        double lo = points_[begin].c[a], hi = lo;
        for (std::uint32_t r = begin + 1; r < end; ++r) {
            const double v = points_[r].c[a];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        box.lo[a] = lo;
        box.hi[a] = hi;
    }
    if (end - begin > leaf_size) {
        int axis = 0;
        for (int a = 1; a < 3; ++a) {
            if (box.hi[a] - box.lo[a] > box.hi[axis] - box.lo[axis]) axis = a;
        }
        const std::uint32_t mid = begin + (end - begin) / 2;
        // Ties by index: the tree is a function of the points and their order.
        std::nth_element(points_.begin() + begin, points_.begin() + mid, points_.begin() + end,
                         [axis](const Point& p, const Point& q) {
                             return p.c[axis] < q.c[axis] ||
                                    (p.c[axis] == q.c[axis] && p.index < q.index);
                         });
        build_node(begin, mid);
        box.right = build_node(mid, end);
    }
    nodes_[id] = box;
    return id;
}

}  // namespace peptkit::locate::hdbscan_detail
