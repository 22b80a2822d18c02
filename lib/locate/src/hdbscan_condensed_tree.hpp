// The condensed tree of HDBSCAN (steps 5 to 7 of hdbscan.hpp): the single-linkage tree
// (hdbscan_linkage.hpp) read from the root down for a smallest cluster size m, the stability of
// every cluster, and the excess-of-mass selection.
//
// Levels. A merge at squared distance w2 is at lambda = 1 / sqrt(w2) (1/mm; +infinity when
// w2 = 0, i.e. duplicate points whose core distance is 0). A chain of merges of equal weight is
// one level: its "children" are the subtrees below that weight that it joins (two or more).
// These are exactly the connected components of the mutual reachability graph just below the
// level, so the tree read this way does not depend on how ties between edges were broken (nor on
// which minimum spanning tree was found). Siblings are ordered by their smallest point index.
//
// Condensing (Campello, Moulavi & Sander 2013, section 3; the `hdbscan` package's rule when
// there are two children). Cluster 0 is the root (born at lambda 0). Visiting the levels
// breadth-first from the root (FIFO, siblings in order), a level of cluster C with children of
// sizes s_1 .. s_r:
//   - two or more children with s_i >= m: each of them is a new cluster (ids handed out in
//     visiting order, so every parent has a smaller id than its children, and the children of
//     one cluster have consecutive ids), born at lambda; the smaller children's points fall out
//     of C at lambda; C ends here;
//   - exactly one child with s_i >= m: the others' points fall out of C at lambda, and C goes on
//     as that child;
//   - none: all the points fall out of C at lambda, and C ends here.
// Each point falls out of exactly one cluster, at one lambda. death(C) is the lambda at which C
// ends, the largest lambda of anything leaving C.
//
// Stability: stability(C) = sum over what leaves C (points and child clusters) of
// (lambda_leave - birth(C)) * size, accumulated level by level from the root down (one product per
// level: the summation order is fixed by the tree, not by point indices). Births are finite (a
// level at w2 = 0 joins single points only, none of which can be a cluster since m >= 2), so
// stabilities are finite or +infinity, never NaN.
//
// Excess of mass: for the clusters in decreasing id (children first), S = the sum of the
// children's (already updated) values, added in increasing order; if S > value(C), C is dropped
// and value(C) = S, else C is kept (a tie keeps the parent) and its descendants are dropped. The
// root takes part only with allow_single_cluster. Double precision throughout (the `hdbscan`
// package holds S in a 32-bit float).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "hdbscan_linkage.hpp"

namespace peptkit::locate::hdbscan_detail {

inline double lambda_of(double w2) {
    return w2 > 0.0 ? 1.0 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
}

class CondensedTree {
  public:
    static constexpr std::uint32_t no_index = 0xffffffffu;

    void build(const SingleLinkage& tree, std::size_t min_cluster_size) {
        const std::size_t n = tree.points();
        const std::uint32_t m = static_cast<std::uint32_t>(
            std::min<std::size_t>(min_cluster_size, std::numeric_limits<std::uint32_t>::max()));
        parent_.assign(1, no_index);
        birth_.assign(1, 0.0);
        death_.assign(1, 0.0);
        stability_.assign(1, 0.0);
        first_child_.assign(1, no_index);
        child_count_.assign(1, 0);
        point_cluster_.assign(n, no_index);
        point_lambda_.assign(n, 0.0);
        queue_.clear();
        queue_.push_back({tree.root(), 0});
        for (std::size_t head = 0; head < queue_.size(); ++head) {
            const Visit v = queue_[head];
            const double w2 = tree.weight2(v.node);
            const double lambda = lambda_of(w2);
            gather_children(tree, v.node, w2);
            std::size_t big = 0;
            for (std::uint32_t c : children_) big += tree.size(c) >= m;
            double leaving = 0.0;
            if (big >= 2) {
                first_child_[v.cluster] = static_cast<std::uint32_t>(parent_.size());
                child_count_[v.cluster] = static_cast<std::uint32_t>(big);
                for (std::uint32_t c : children_) {
                    leaving += tree.size(c);
                    if (tree.size(c) >= m) {
                        auto id = static_cast<std::uint32_t>(parent_.size());
                        parent_.push_back(v.cluster);
                        birth_.push_back(lambda);
                        death_.push_back(lambda);
                        stability_.push_back(0.0);
                        first_child_.push_back(no_index);
                        child_count_.push_back(0);
                        queue_.push_back({c, id});
                    } else {
                        fall_out(tree, c, v.cluster, lambda);
                    }
                }
            } else {
                for (std::uint32_t c : children_) {
                    if (tree.size(c) >= m) {
                        queue_.push_back({c, v.cluster});
                    } else {
                        leaving += tree.size(c);
                        fall_out(tree, c, v.cluster, lambda);
                    }
                }
            }
            stability_[v.cluster] += (lambda - birth_[v.cluster]) * leaving;
            death_[v.cluster] = lambda;
        }
    }

    // Clusters 0 (the root) .. clusters() - 1.
    std::size_t clusters() const { return parent_.size(); }
    std::uint32_t parent(std::uint32_t c) const { return parent_[c]; }
    double birth(std::uint32_t c) const { return birth_[c]; }
    double death(std::uint32_t c) const { return death_[c]; }
    double stability(std::uint32_t c) const { return stability_[c]; }
    // The cluster a point falls out of, and at which lambda.
    std::uint32_t point_cluster(std::size_t p) const { return point_cluster_[p]; }
    double point_lambda(std::size_t p) const { return point_lambda_[p]; }

    // Excess-of-mass selection; then selected(c) tells the clusters kept.
    void select(bool allow_single_cluster) {
        const std::size_t nc = clusters();
        value_.assign(stability_.begin(), stability_.end());
        keep_.assign(nc, 0);
        const std::size_t last = allow_single_cluster ? 0 : 1;
        for (std::size_t c = nc; c-- > last;) {
            double sub = 0.0;
            if (child_count_[c] > 0) {
                sums_.assign(value_.begin() + first_child_[c],
                             value_.begin() + first_child_[c] + child_count_[c]);
                std::sort(sums_.begin(), sums_.end());
                for (double s : sums_) sub += s;
            }
            if (sub > value_[c]) {
                value_[c] = sub;
            } else {
                keep_[c] = 1;
            }
        }
        // A kept cluster drops its descendants (parents have smaller ids).
        covered_.assign(nc, 0);
        for (std::size_t c = 1; c < nc; ++c) {
            const std::uint32_t p = parent_[c];
            covered_[c] = covered_[p] || keep_[p];
            if (covered_[c]) keep_[c] = 0;
        }
    }
    bool selected(std::uint32_t c) const { return keep_[c] != 0; }

  private:
    struct Visit {
        std::uint32_t node;
        std::uint32_t cluster;
    };

    // children_ = the subtrees joined at this level, by smallest point index.
    void gather_children(const SingleLinkage& tree, std::uint32_t node, double w2) {
        children_.clear();
        stack_.clear();
        stack_.push_back(tree.right(node));
        stack_.push_back(tree.left(node));
        while (!stack_.empty()) {
            std::uint32_t c = stack_.back();
            stack_.pop_back();
            if (!tree.is_point(c) && tree.weight2(c) == w2) {
                stack_.push_back(tree.right(c));
                stack_.push_back(tree.left(c));
            } else {
                children_.push_back(c);
            }
        }
        std::sort(children_.begin(), children_.end(), [&](std::uint32_t p, std::uint32_t q) {
            return tree.min_point(p) < tree.min_point(q);
        });
    }

    // Every point under `node` leaves `cluster` at `lambda`.
    void fall_out(const SingleLinkage& tree, std::uint32_t node, std::uint32_t cluster,
                  double lambda) {
        stack_.clear();
        stack_.push_back(node);
        while (!stack_.empty()) {
            std::uint32_t c = stack_.back();
            stack_.pop_back();
            if (tree.is_point(c)) {
                point_cluster_[c] = cluster;
                point_lambda_[c] = lambda;
            } else {
                stack_.push_back(tree.right(c));
                stack_.push_back(tree.left(c));
            }
        }
    }

    std::vector<std::uint32_t> parent_, first_child_, child_count_;
    std::vector<double> birth_, death_, stability_;
    std::vector<std::uint32_t> point_cluster_;
    std::vector<double> point_lambda_;
    std::vector<double> value_, sums_;
    std::vector<std::uint8_t> keep_, covered_;
    std::vector<Visit> queue_;
    std::vector<std::uint32_t> children_, stack_;
};

}  // namespace peptkit::locate::hdbscan_detail
