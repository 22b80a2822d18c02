// HDBSCAN's minimum spanning tree by Boruvka's algorithm on the k-d tree (the method, the order
// of the edges and why the pruning is exact: hdbscan_spanning_tree.hpp).
#include "hdbscan_spanning_tree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "peptkit/core/interrupt.hpp"

namespace peptkit::locate::hdbscan_detail {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

std::uint32_t SpanningTree::find(std::uint32_t p) {
    while (uf_[p] != p) {
        uf_[p] = uf_[uf_[p]];
        p = uf_[p];
    }
    return p;
}

// node_label_[id]: the component of all the node's points, or none when they are in several.
// Children have larger ids than their parent (preorder), so the ids are visited downwards.
void SpanningTree::label_nodes(const KdTree& tree) {
    const std::vector<KdTree::Node>& nodes = tree.nodes();
    for (std::size_t id = nodes.size(); id-- > 0;) {
        const KdTree::Node& node = nodes[id];
        std::uint32_t l;
        if (node.right == 0) {
            l = label_[node.begin];
            for (std::uint32_t q = node.begin + 1; q < node.end && l != none; ++q) {
                if (label_[q] != l) l = none;
            }
        } else {
            l = node_label_[id + 1];
            if (node_label_[node.right] != l) l = none;
        }
        node_label_[id] = l;
    }
}

// The edges from p to the points at positions [begin, end) not in p's component, into best.
void SpanningTree::consider(const KdTree& tree, const std::vector<double>& core2, std::uint32_t p,
                            std::uint32_t begin, std::uint32_t end, Best& best) const {
    const double *x = tree.x(), *y = tree.y(), *z = tree.z();
    const double px = x[p], py = y[p], pz = z[p], cp = core2[p];
    const std::uint32_t own = label_[p];
    for (std::uint32_t q = begin; q < end; ++q) {
        if (label_[q] == own) continue;
        const double dx = px - x[q], dy = py - y[q], dz = pz - z[q];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double w2 = std::max({cp, core2[q], d2});
        if (w2 > best.w2) continue;
        const std::uint32_t a = std::min(p, q), b = std::max(p, q);
        if (w2 < best.w2 || a < best.a || (a == best.a && b < best.b)) best = {w2, a, b};
    }
}

void SpanningTree::search(const KdTree& tree, const std::vector<double>& core2, std::uint32_t p) {
    const std::vector<KdTree::Node>& nodes = tree.nodes();
    const double px = tree.x()[p], py = tree.y()[p], pz = tree.z()[p], cp = core2[p];
    const std::uint32_t own = label_[p];
    Best& best = best_[own];
    const std::uint32_t home = leaf_of_[p];
    consider(tree, core2, p, nodes[home].begin, nodes[home].end, best);
    stack_.clear();
    stack_.push_back(0);
    while (!stack_.empty()) {
        const std::uint32_t id = stack_.back();
        stack_.pop_back();
        if (node_label_[id] == own || id == home) continue;
        const KdTree::Node& node = nodes[id];
        const double bound = std::max({cp, node_core2_[id], KdTree::box_min2(node, px, py, pz)});
        if (bound > best.w2) continue;
        if (bound == best.w2 && std::min(p, node.begin) > best.a) continue;
        if (node.right != 0) {
            stack_.push_back(node.right);
            stack_.push_back(id + 1);
        } else {
            consider(tree, core2, p, node.begin, node.end, best);
        }
    }
}

void SpanningTree::build(const KdTree& tree, const std::vector<double>& core2,
                         const std::atomic<bool>* stop, std::vector<MstEdge>& edges) {
    const std::size_t n = tree.size();
    const std::vector<KdTree::Node>& nodes = tree.nodes();
    const std::uint32_t* index = tree.index();
    // What does not change from round to round: per node the smallest core distance, each
    // point's leaf, the search order of the points.
    node_core2_.resize(nodes.size());
    node_label_.resize(nodes.size());
    leaf_of_.resize(n);
    for (std::size_t id = nodes.size(); id-- > 0;) {
        const KdTree::Node& node = nodes[id];
        if (node.right == 0) {
            double c = infinity;
            for (std::uint32_t q = node.begin; q < node.end; ++q) {
                c = std::min(c, core2[q]);
                leaf_of_[q] = static_cast<std::uint32_t>(id);
            }
            node_core2_[id] = c;
        } else {
            node_core2_[id] = std::min(node_core2_[id + 1], node_core2_[node.right]);
        }
    }
    by_core_.resize(n);
    std::iota(by_core_.begin(), by_core_.end(), std::uint32_t{0});
    std::sort(by_core_.begin(), by_core_.end(), [&](std::uint32_t p, std::uint32_t q) {
        return core2[p] < core2[q] || (core2[p] == core2[q] && p < q);
    });
    uf_.resize(n);
    std::iota(uf_.begin(), uf_.end(), std::uint32_t{0});
    lower_.assign(core2.begin(), core2.end());
    label_.resize(n);
    edges.clear();
    std::size_t searches = 0;
    while (edges.size() + 1 < n) {
        for (std::uint32_t p = 0; p < n; ++p) label_[p] = find(p);
        label_nodes(tree);
        best_.assign(n, {infinity, none, none});
        for (std::uint32_t p : by_core_) {
            Best& best = best_[label_[p]];
            if (lower_[p] > best.w2) continue;
            if ((searches++ & 63) == 0 && stop != nullptr &&
                stop->load(std::memory_order_relaxed)) {
                throw core::Interrupted();
            }
            search(tree, core2, p);
            lower_[p] = best.w2;
        }
        // Every component's least edge, each kept once.
        for (std::uint32_t c = 0; c < n; ++c) {
            if (label_[c] != c) continue;
            const Best& e = best_[c];
            std::uint32_t ra = find(e.a), rb = find(e.b);
            if (ra == rb) continue;
            uf_[ra] = rb;
            edges.push_back(
                {std::min(index[e.a], index[e.b]), std::max(index[e.a], index[e.b]), e.w2});
        }
    }
}

}  // namespace peptkit::locate::hdbscan_detail
