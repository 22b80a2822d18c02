// The single-linkage tree of HDBSCAN (step 4 of hdbscan.hpp): the n - 1 edges of a minimum
// spanning tree, taken in increasing weight, joined by a union-find. Merge k makes node n + k
// (points are the nodes 0 .. n - 1), so the root is node 2n - 2. Edges of equal weight are
// taken by their (smaller, larger) endpoint index; the order of equal-weight merges changes only
// the binary shape inside a group of merges at one level, which the condensed tree
// (hdbscan_condensed_tree.hpp) reads as one many-way merge, so nothing downstream depends on it.
//
// Weights are squared mutual reachability distances (mm^2): the order is that of the distances.
// Each node records its two children, weight, size and smallest point index (the key by which
// the condensed tree orders siblings).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace peptkit::locate::hdbscan_detail {

// An edge of the spanning tree: endpoints a < b, squared weight w2.
struct MstEdge {
    std::uint32_t a = 0, b = 0;
    double w2 = 0.0;
};

class SingleLinkage {
  public:
    // Sorts `edges` (n - 1 of them, n >= 2 points) and builds the tree.
    void build(std::size_t n, std::vector<MstEdge>& edges) {
        n_ = n;
        std::sort(edges.begin(), edges.end(), [](const MstEdge& p, const MstEdge& q) {
            if (p.w2 != q.w2) return p.w2 < q.w2;
            if (p.a != q.a) return p.a < q.a;
            return p.b < q.b;
        });
        const std::size_t merges = n - 1;
        left_.resize(merges);
        right_.resize(merges);
        w2_.resize(merges);
        size_.resize(merges);
        min_point_.resize(merges);
        uf_.resize(n);
        std::iota(uf_.begin(), uf_.end(), std::uint32_t{0});
        uf_size_.assign(n, 1);
        node_of_.resize(n);
        std::iota(node_of_.begin(), node_of_.end(), std::uint32_t{0});
        for (std::size_t k = 0; k < merges; ++k) {
            std::uint32_t ra = find(edges[k].a), rb = find(edges[k].b);
            std::uint32_t l = node_of_[ra], r = node_of_[rb];
            left_[k] = l;
            right_[k] = r;
            w2_[k] = edges[k].w2;
            size_[k] = size(l) + size(r);
            min_point_[k] = std::min(min_point(l), min_point(r));
            if (uf_size_[ra] < uf_size_[rb]) std::swap(ra, rb);
            uf_[rb] = ra;
            uf_size_[ra] += uf_size_[rb];
            node_of_[ra] = static_cast<std::uint32_t>(n + k);
        }
    }

    std::size_t points() const { return n_; }
    std::uint32_t root() const { return static_cast<std::uint32_t>(2 * n_ - 2); }
    bool is_point(std::uint32_t node) const { return node < n_; }
    // For merge nodes (node >= n) only:
    std::uint32_t left(std::uint32_t node) const { return left_[node - n_]; }
    std::uint32_t right(std::uint32_t node) const { return right_[node - n_]; }
    double weight2(std::uint32_t node) const { return w2_[node - n_]; }
    // For every node:
    std::uint32_t size(std::uint32_t node) const { return node < n_ ? 1u : size_[node - n_]; }
    std::uint32_t min_point(std::uint32_t node) const {
        return node < n_ ? node : min_point_[node - n_];
    }

  private:
    std::uint32_t find(std::uint32_t p) {
        std::uint32_t r = p;
        while (uf_[r] != r) r = uf_[r];
        while (uf_[p] != r) {
            std::uint32_t next = uf_[p];
            uf_[p] = r;
            p = next;
        }
        return r;
    }

    std::size_t n_ = 0;
    std::vector<std::uint32_t> left_, right_, size_, min_point_;
    std::vector<double> w2_;
    std::vector<std::uint32_t> uf_, uf_size_, node_of_;
};

}  // namespace peptkit::locate::hdbscan_detail
