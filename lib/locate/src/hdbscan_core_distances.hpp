// HDBSCAN's core distances (step 1 of hdbscan.hpp), exact, on the k-d tree of the points
// (hdbscan_kd_tree.hpp): core2(p) = the k-th smallest of the squared distances
// d2(p, q) = (dx*dx + dy*dy) + dz*dz to the other points q (ties counted with their
// multiplicity, so on a lattice it is the distance shared by the k-th and its equals).
//
// A count in a band. The points are done in tree order, so the ones done just before p are
// close to it. For such a q at distance d, the triangle inequality bounds the core distance c of
// p: c_q - d <= c <= c_q + d (the k neighbours of q and q itself are k + 1 points within d + c_q
// of p, at least k of them not p; and the other way round). The bounds from the last
// bound_window points give a band [lower2, upper2] of squared distances, widened by a relative
// 1e-9 so that exact ties (lattices) stay inside. For k < probe_size the upper bound is also
// taken down to the k-th smallest squared distance to the probe_size points around p in tree
// order (the k-th of a subset is no smaller than the k-th of all). One walk down the tree then
//   - skips a node whose box is beyond upper2 (box_min2 > upper2),
//   - counts a node whose box is within lower2 (box_max2 < lower2) by its size alone,
//   - and in the leaves left computes the distances, counting those below lower2 and copying
//     those within the band.
// The box bounds hold bit for bit (hdbscan_kd_tree.hpp), so `below` is exactly the number of
// points q with d2(p, q) < lower2 and the band exactly those within [lower2, upper2]. The k-th
// smallest is the (k - below)-th of the band whenever below < k <= below + |band| (p itself,
// at 0, taken out), which is checked: the bounds only guide, and rounding in them cannot change
// the result. When the check fails (rare: rounding at a bound) the point's
// whole row is computed and std::nth_element selects in it. In the band: select_rank
// (hdbscan_band_select.hpp).
//
// Cost: per point a walk of the tree and the points within the band's outer radius, instead of
// all n. With k a fixed share of n (PEPT-ML takes 7.5 % of the cutpoints for two tracers) that
// is still O(n^2) overall, and the brute force's vectorised rows are faster (hdbscan.cpp,
// kd_tree_pays); with few neighbours among many points it grows about as n k.
#pragma once

#include <atomic>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hdbscan_kd_tree.hpp"

namespace peptkit::locate::hdbscan_detail {

class CoreDistances {
  public:
    // The squared core distances of the tree's points (n >= 2) for 1 <= k <= n - 1: in tree
    // order (tree_order()) and by original index (core2). Polls `stop` every 64 points (throws
    // core::Interrupted when it is set).
    void compute(const KdTree& tree, std::size_t k, const std::atomic<bool>* stop,
                 std::vector<double>& core2);
    const std::vector<double>& tree_order() const { return core2_; }

    static constexpr std::size_t probe_size = 32;

  private:
    double by_row(const KdTree& tree, std::size_t i, std::size_t k);

    std::vector<double> core2_, core_, band_, row_;  // core_: sqrt(core2_), for the bounds
    std::vector<std::uint32_t> stack_;
    double probe_[probe_size + 1];
};

}  // namespace peptkit::locate::hdbscan_detail
