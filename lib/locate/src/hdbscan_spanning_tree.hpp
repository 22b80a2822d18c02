// HDBSCAN's minimum spanning tree (step 3 of hdbscan.hpp) of the complete mutual reachability
// graph, mr2(p, q) = max(core2(p), core2(q), d2(p, q)), by Boruvka's algorithm on the k-d tree
// of the points (hdbscan_kd_tree.hpp), as in McInnes & Healy, "Accelerated hierarchical density
// based clustering", IEEE ICDM Workshops 2017, 33-42 (arXiv:1705.07321), section 3.
//
// The tree is the unique minimum spanning tree under the strict total order of the edges by
// (mr2, a, b), a < b the edge's positions in the k-d tree's order (a function of the points and
// their order); so it does not depend on the order of the work, and a plain reference (Prim's
// algorithm under the same order) finds the same edges. Which minimum spanning tree is found
// never changes the clustering anyway (hdbscan_condensed_tree.hpp reads every level as the
// components of the graph below it), but a unique one can be checked edge for edge.
//
// Boruvka: each round finds, for every component of the edges kept so far, its least edge (in
// the total order) to another component, and keeps all of them; by the cut property each is in
// the tree, and with a strict order they make no cycle (an edge found by both its components is
// kept once). Each round at least halves the components: at most log2(n) rounds.
//
// A component's least edge is the least over its points p of the least edge from p: first the
// edges to p's own leaf (close by: a good first bound), then a walk down the k-d tree, left
// child first (so in increasing positions), that skips a node
//   - whose points are all in p's component (node labels, from the leaves up each round), or
//   - whose lower bound max(core2(p), min core2 of the node, box_min2(p, node)) is above the
//     component's best weight so far, or equal to it with every edge into the node after the
//     best by positions (min(p, the node's first position) > best a).
// Every edge into the node weighs at least that bound bit for bit (the box bounds of
// hdbscan_kd_tree.hpp; the maximum is exact), so nothing is skipped that could be the least.
// Taking the positions in increasing order, once an edge of the least possible weight is found
// every later node is skipped by the second rule. A point p with core2(p) above its component's
// best is not searched at all (every edge from p weighs at least core2(p)); the points are taken
// by increasing core distance, so the best of a component is mostly found by its first points
// and the others skip. After a search from p every edge from p to another component weighs at
// least the component's best (what the search skipped weighs more, what it saw is no less), and
// p's component only grows: so that best is kept as a lower bound for p in later rounds, in
// place of core2(p), and p is not searched while it is above its component's best.
#pragma once

#include <atomic>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hdbscan_kd_tree.hpp"
#include "hdbscan_linkage.hpp"

namespace peptkit::locate::hdbscan_detail {

class SpanningTree {
  public:
    // The n - 1 edges (original indices a < b, squared weights) of the minimum spanning tree of
    // the tree's n >= 2 points with squared core distances core2 (in tree order), in no
    // particular order. Polls `stop` every 64 searches (throws core::Interrupted).
    void build(const KdTree& tree, const std::vector<double>& core2, const std::atomic<bool>* stop,
               std::vector<MstEdge>& edges);

  private:
    static constexpr std::uint32_t none = 0xffffffffu;
    struct Best {
        double w2;
        std::uint32_t a, b;  // tree positions, a < b
    };
    std::uint32_t find(std::uint32_t p);
    void label_nodes(const KdTree& tree);
    void search(const KdTree& tree, const std::vector<double>& core2, std::uint32_t p);
    void consider(const KdTree& tree, const std::vector<double>& core2, std::uint32_t p,
                  std::uint32_t begin, std::uint32_t end, Best& best) const;

    std::vector<std::uint32_t> uf_, label_, node_label_, leaf_of_, by_core_, stack_;
    std::vector<double> node_core2_;
    std::vector<double> lower_;  // per point: a lower bound on its edges to other components
    std::vector<Best> best_;
};

}  // namespace peptkit::locate::hdbscan_detail
