// HDBSCAN: hierarchical density-based clustering (Campello, Moulavi & Sander, "Density-based
// clustering based on hierarchical density estimates", PAKDD 2013, LNCS 7819, 160-172; the
// semantics of the `hdbscan` package, McInnes, Healy & Astels, JOSS 2 (2017) 205, that the `pept`
// library uses for PEPT-ML), on points in three dimensions.
//
// With k = min_samples:
// 1. core(p): the distance from p to its k-th nearest neighbour, p itself not counted;
// 2. mutual reachability mr(p, q) = max(core(p), core(q), |p - q|);
// 3. a minimum spanning tree of the complete mr graph (exact: Prim's algorithm, or Boruvka's on a
//    k-d tree for few neighbours among many points; which one is found when weights tie does
//    not change the result, see "Ties" below);
// 4. the single-linkage tree from the tree's edges in increasing weight;
// 5. the condensed tree for min_cluster_size m: walking down from the root, a split whose two
//    sides both hold >= m points makes two new clusters; a side with fewer than m points falls
//    out of its parent at lambda = 1 / distance;
// 6. stability(C) = sum over the points and child clusters leaving C of
//    (lambda_leave - lambda_birth(C)) * size;
// 7. excess of mass: from the leaves up, a cluster whose children's summed stability exceeds
//    its own is replaced by them, else it is kept and its descendants dropped (a tie keeps the
//    parent); the root takes part only when allow_single_cluster is set;
// 8. labels 0, 1, ... for the kept clusters in the order of their condensed-tree ids; -1 for
//    noise. With allow_single_cluster and the root kept, a point is in the cluster when its
//    lambda is at least the largest lambda of what leaves the root (its own points or its child
//    clusters: the lambda at which the root ends).
// Everything is in double precision and deterministic: the same points give the same labels.
// Ties: the merges at one mutual reachability level are read as one split of the parent into
// all the parts below that level (the definition of Campello et al.; the package's binary tree
// would depend on its tie order), and sibling clusters are numbered by their smallest point
// index. So the result does not depend on how edges of equal weight are ordered, and the
// partition, probabilities and stabilities not on the order of the points.
// Throws ParameterError for invalid options, coordinate arrays of unequal lengths or a
// coordinate that is not finite.
//
// Cost, O(n) memory for n points: O(n^2) time by brute force (vectorised; Prim's algorithm on
// distances computed on the fly), the choice when k is a sizeable share of n (PEPT-ML with
// one or two tracers); on a k-d tree, work growing about as n k instead (core distances by counting
// in a band, Boruvka's spanning tree after McInnes & Healy, "Accelerated hierarchical density based
// clustering", ICDMW 2017), the choice when few neighbours are asked of many points.
#pragma once

#include <atomic>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace peptkit::locate {

// How the core distances and the spanning tree are found: both ways are exact and give the same
// result bit for bit; only the time differs. automatic: the k-d tree when few neighbours are
// asked of many points (n >= 3500 + 14 k, from measured costs), else the brute force.
enum class HdbscanSearch { automatic, brute_force, kd_tree };

struct HdbscanOptions {
    std::size_t min_cluster_size = 5;
    std::size_t min_samples = 0;  // 0: min_cluster_size; capped at n - 1 for n points
    bool allow_single_cluster = false;
    HdbscanSearch search = HdbscanSearch::automatic;
    // Polled every few dozen points of the core distances and the spanning tree (each O(n)):
    // when set, cluster() throws Interrupted. Not owned; none: not polled.
    const std::atomic<bool>* stop = nullptr;

    // Throws ParameterError: min_cluster_size >= 2.
    void validate() const;
};

struct HdbscanResult {
    std::vector<std::int32_t> labels;   // per point: 0 .. clusters - 1, or -1 (noise)
    std::vector<double> probabilities;  // per point: membership strength in [0, 1] (0: noise)
    std::vector<double> stability;      // per cluster
    std::size_t clusters = 0;
};

// Scratch memory for one thread, reused from call to call. Movable, not copyable.
class HdbscanWorkspace {
  public:
    HdbscanWorkspace();
    ~HdbscanWorkspace();
    HdbscanWorkspace(HdbscanWorkspace&&) noexcept;
    HdbscanWorkspace& operator=(HdbscanWorkspace&&) noexcept;

    // Clusters the points (x[i], y[i], z[i]) (equal lengths). Fewer than 2 points: all noise.
    void cluster(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                 const HdbscanOptions& options, HdbscanResult& out);

  private:
    struct Scratch;
    std::unique_ptr<Scratch> scratch_;
};

// The same with a fresh workspace.
HdbscanResult hdbscan(std::span<const double> x, std::span<const double> y,
                      std::span<const double> z, const HdbscanOptions& options);

}  // namespace peptkit::locate
