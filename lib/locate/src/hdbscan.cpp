// HDBSCAN on points in three dimensions (the steps, formulas and references are in hdbscan.hpp).
// No Debian C++ library provides HDBSCAN (mlpack has DBSCAN only; the Python `hdbscan` package
// is not in Debian 12), so it is written here from the published definition and the behaviour
// of the `hdbscan` package.
//
// This file: core distances and the minimum spanning tree by brute force, the choice between
// them and the k-d tree's (hdbscan_kd_tree.hpp, hdbscan_core_distances.hpp,
// hdbscan_spanning_tree.hpp), and the labels. The single-linkage tree
// is in hdbscan_linkage.hpp, the condensed tree, stabilities and the selection in
// hdbscan_condensed_tree.hpp.
//
// Distances are compared squared, d2 = (dx*dx + dy*dy) + dz*dz with dx = x_p - x_q (symmetric
// bit for bit), and only lambda takes a square root; so every comparison is exact and the
// same in every loop. The loops are built for AVX2 as well as the portable default when GCC
// targets x86-64 (chosen at load time), without FMA: both variants give the same bits.
//
// Two paths, exact both, giving the same clustering bit for bit (a core distance is the k-th
// smallest value of a row however it is found; any minimum spanning tree gives the same
// condensed tree, hdbscan_condensed_tree.hpp): the k-d tree's when few neighbours are asked of
// many points (kd_tree_pays: its work grows as n k), else the brute force below, whose
// vectorised O(n^2) loops are faster when k is a fixed share of n as in PEPT-ML (7.5 % of the
// cutpoints for two tracers: then any exact k-nearest-neighbour search is O(n^2) as well).
//
// Core distances (step 1), by brute force but selecting among few values. The points are taken
// in Z (Morton) order over their bounding box, so that points done just before are close by.
// For any point q done, the triangle inequality bounds the core distance c of p:
// c_q - |p - q| <= c <= |p - q| + c_q (the k neighbours of q and q itself are k + 1 points
// within |p - q| + c_q of p, at least k of them not p; and the other way round). The bounds from
// the last 32 points done (narrow_band, with square roots: hdbscan_band_select.hpp), widened by
// a relative 1e-9, give a band [lo, hi] of squared distances; one vectorised pass
// computes the row (the point itself included, at 0, and taken out after), counts the values
// below lo and copies those within the band (blocks of 16 without any are skipped). The k-th
// smallest of the row is the (k - below)-th of the band whenever below < k <= below + |band|,
// which is checked, so the bounds only guide and rounding in them cannot change the result (when
// the check fails: std::nth_element on the whole row). The band, about 1.5 k values, goes to
// select_rank (hdbscan_band_select.hpp). The order of the points plays no part in the result: a
// core distance is the k-th smallest value of a row.
//
// Minimum spanning tree (step 3): Prim's algorithm on the complete mutual reachability graph,
// mr2(p, q) = max(core2(p), core2(q), d2(p, q)), computed on the fly: O(n^2) time, O(n) memory.
// It starts at point 0; each step relaxes the points not yet in the tree against the one just
// added (a smaller weight only replaces a larger one, so the earlier tree point is kept on a
// tie) and adds the point of smallest weight, the smallest index on a tie. The points not yet
// in the tree are kept packed in their own arrays (a removed point's place is taken by the
// last), indices held as doubles so that the loops are all-double and vectorise.
//
// Labels and probabilities (steps 8 and 9 of the `hdbscan` package): a point is in the kept
// cluster that is its fall-out cluster or that cluster's nearest ancestor; none: noise (-1).
// When the root is kept (allow_single_cluster), a point is in it iff its lambda >= death(root).
// Probability of a point of cluster C: min(lambda_p, death(C)) / death(C); 1 when death(C) = 0
// or lambda_p = +infinity; 0 for noise. (So in a cluster holding duplicate points, death(C) =
// +infinity and its other points get 0, as in the `hdbscan` package.)
#include "peptkit/locate/hdbscan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "hdbscan_band_select.hpp"
#include "hdbscan_condensed_tree.hpp"
#include "hdbscan_core_distances.hpp"
#include "hdbscan_kd_tree.hpp"
#include "hdbscan_linkage.hpp"
#include "hdbscan_spanning_tree.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "vector_kernel.hpp"

namespace peptkit::locate {

void HdbscanOptions::validate() const {
    if (min_cluster_size < 2) {
        throw core::ParameterError("HDBSCAN: min_cluster_size must be at least 2 (got " +
                                   std::to_string(min_cluster_size) + ")");
    }
}

namespace {

using hdbscan_detail::CondensedTree;
using hdbscan_detail::CoreDistances;
using hdbscan_detail::KdTree;
using hdbscan_detail::MstEdge;
using hdbscan_detail::narrow_band;
using hdbscan_detail::select_rank;
using hdbscan_detail::SingleLinkage;
using hdbscan_detail::SpanningTree;
using hdbscan_detail::split_at_band;

constexpr double infinity = std::numeric_limits<double>::infinity();
// Core distances: the bounds come from this many points done just before in Z order.
constexpr std::size_t bound_window = 32;

// (PEPTKIT_KERNEL: vector_kernel.hpp.)

// The position of (x, y, z) along a Z-order (Morton) curve over the points' bounding box (from
// lo, scale cells per mm, 2^21 cells a side): the bits of the three cell numbers interleaved.
std::uint64_t z_order(double x, double y, double z, const double lo[3], const double scale[3]) {
    const double v[3] = {x, y, z};
    std::uint64_t cell[3];
    for (int a = 0; a < 3; ++a) {
        double c = (v[a] - lo[a]) * scale[a];
        cell[a] = static_cast<std::uint64_t>(std::clamp(c, 0.0, 2097151.0));
    }
    std::uint64_t code = 0;
    for (int b = 20; b >= 0; --b) {
        for (int a = 0; a < 3; ++a) code = (code << 1) | ((cell[a] >> b) & 1u);
    }
    return code;
}

// Prim's step: relaxes the m points left against the one just added (p, its squared core
// distance c2, its index ip); returns the smallest weight left.
PEPTKIT_KERNEL double relax(const double* x, const double* y, const double* z, const double* core2,
                            double* best, double* from, std::size_t m, double px, double py,
                            double pz, double c2, double ip) {
    double smallest = infinity;
#pragma omp simd reduction(min : smallest)
    for (std::size_t j = 0; j < m; ++j) {
        double dx = px - x[j], dy = py - y[j], dz = pz - z[j];
        double d2 = dx * dx + dy * dy + dz * dz;
        double cc = c2 > core2[j] ? c2 : core2[j];
        double w = cc > d2 ? cc : d2;
        bool better = w < best[j];
        double b = better ? w : best[j];
        best[j] = b;
        from[j] = better ? ip : from[j];
        smallest = b < smallest ? b : smallest;
    }
    return smallest;
}

// The smallest index among the points whose weight is `w`.
PEPTKIT_KERNEL double first_index_at(const double* best, const double* index, std::size_t m,
                                     double w) {
    double first = infinity;
#pragma omp simd reduction(min : first)
    for (std::size_t j = 0; j < m; ++j) {
        double v = best[j] == w ? index[j] : infinity;
        first = v < first ? v : first;
    }
    return first;
}

}  // namespace

struct HdbscanWorkspace::Scratch {
    // The k-d tree's path.
    KdTree tree;
    CoreDistances cores;
    SpanningTree mst;
    // The brute force's path.
    std::vector<double> core2, row, band;
    // Core distances: the points in Z order.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
    std::vector<double> sx, sy, sz, score2, score;  // score: sqrt(score2), for the bounds
    // Prim's points not yet in the tree, packed.
    std::vector<double> px, py, pz, pcore2, best, from, index;
    std::vector<std::uint32_t> place;  // point index -> its place in the packed arrays
    std::vector<MstEdge> edges;
    SingleLinkage linkage;
    CondensedTree condensed;
    std::vector<std::uint32_t> owner;
    std::vector<std::int32_t> cluster_label;

    void core_distances(std::span<const double> x, std::span<const double> y,
                        std::span<const double> z, std::size_t k);
    const std::atomic<bool>* stop = nullptr;
    // Every 64th `i` of a loop whose every step is O(n), the stop flag.
    void poll(std::size_t i) const {
        if ((i & 63) == 0 && stop != nullptr && stop->load(std::memory_order_relaxed)) {
            throw core::Interrupted();
        }
    }
    void spanning_tree(std::span<const double> x, std::span<const double> y,
                       std::span<const double> z);
    void label(bool allow_single_cluster, HdbscanResult& out);
};

void HdbscanWorkspace::Scratch::core_distances(std::span<const double> x, std::span<const double> y,
                                               std::span<const double> z, std::size_t k) {
    const std::size_t n = x.size();
    // The points in Z order, so that each has one done shortly before it close by (good bounds)
    // and the values of its row within the bounds come in runs.
    double lo[3], hi[3], scale[3];
    const std::span<const double> axes[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
        auto [mn, mx] = std::minmax_element(axes[a].begin(), axes[a].end());
        lo[a] = *mn;
        hi[a] = *mx;
        scale[a] = hi[a] > lo[a] ? 2097151.0 / (hi[a] - lo[a]) : 0.0;
    }
    order.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        order[i] = {z_order(x[i], y[i], z[i], lo, scale), static_cast<std::uint32_t>(i)};
    }
    std::sort(order.begin(), order.end());
    sx.resize(n);
    sy.resize(n);
    sz.resize(n);
    for (std::size_t r = 0; r < n; ++r) {
        sx[r] = x[order[r].second];
        sy[r] = y[order[r].second];
        sz[r] = z[order[r].second];
    }
    score2.resize(n);
    score.resize(n);
    row.resize(n);
    band.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        poll(i);
        // Bounds from the last points done before this one in Z order (nearby, mostly), with a
        // margin that keeps exact ties (lattices) inside.
        double lo = 0.0, hi = infinity;
        const std::size_t w0 = i > bound_window ? i - bound_window : 0;
        narrow_band(sx.data() + w0, sy.data() + w0, sz.data() + w0, score.data() + w0, i - w0,
                    sx[i], sy[i], sz[i], lo, hi);
        const double lower2 = lo * lo * (1.0 - 1e-9);
        const double upper2 = hi * hi * (1.0 + 1e-9);
        // The whole row, the point itself (at distance 0) included, then taken out again.
        std::size_t in_band = 0;
        std::size_t below = split_at_band(sx.data(), sy.data(), sz.data(), n, sx[i], sy[i], sz[i],
                                          lower2, upper2, row.data(), band.data(), in_band);
        if (0.0 < lower2) {
            --below;
        } else {
            *std::find(band.begin(), band.begin() + static_cast<std::ptrdiff_t>(in_band), 0.0) =
                band[in_band - 1];
            --in_band;
        }
        // The k-th smallest of the row is the (k - below)-th of the band when it lies there
        // (every value below the band is smaller than every value in it); else select in the
        // whole row.
        if (below < k && k <= below + in_band) {
            score2[i] = select_rank(band.data(), in_band, k - 1 - below, lower2, upper2);
        } else {
            row[i] = row[n - 1];
            auto at = row.begin() + static_cast<std::ptrdiff_t>(k - 1);
            std::nth_element(row.begin(), at, row.begin() + static_cast<std::ptrdiff_t>(n - 1));
            score2[i] = *at;
        }
        score[i] = std::sqrt(score2[i]);
    }
    core2.resize(n);
    for (std::size_t r = 0; r < n; ++r) core2[order[r].second] = score2[r];
}

void HdbscanWorkspace::Scratch::spanning_tree(std::span<const double> x, std::span<const double> y,
                                              std::span<const double> z) {
    const std::size_t n = x.size();
    // Point 0 is in the tree; the others are packed at places 0 .. n - 2.
    std::size_t m = n - 1;
    px.assign(x.begin() + 1, x.end());
    py.assign(y.begin() + 1, y.end());
    pz.assign(z.begin() + 1, z.end());
    pcore2.assign(core2.begin() + 1, core2.end());
    best.assign(m, infinity);
    from.assign(m, 0.0);
    index.resize(m);
    place.resize(n);
    for (std::size_t j = 0; j < m; ++j) {
        index[j] = static_cast<double>(j + 1);
        place[j + 1] = static_cast<std::uint32_t>(j);
    }
    edges.clear();
    std::size_t p = 0;
    double ax = x[0], ay = y[0], az = z[0], ac2 = core2[0];
    while (m > 0) {
        poll(m);
        double w = relax(px.data(), py.data(), pz.data(), pcore2.data(), best.data(), from.data(),
                         m, ax, ay, az, ac2, static_cast<double>(p));
        auto q = static_cast<std::uint32_t>(first_index_at(best.data(), index.data(), m, w));
        std::size_t at = place[q];
        auto f = static_cast<std::uint32_t>(from[at]);
        edges.push_back({std::min(f, q), std::max(f, q), w});
        p = q;
        ax = px[at];
        ay = py[at];
        az = pz[at];
        ac2 = pcore2[at];
        // The last packed point takes the place of q.
        --m;
        if (at != m) {
            px[at] = px[m];
            py[at] = py[m];
            pz[at] = pz[m];
            pcore2[at] = pcore2[m];
            best[at] = best[m];
            from[at] = from[m];
            index[at] = index[m];
            place[static_cast<std::size_t>(index[at])] = static_cast<std::uint32_t>(at);
        }
    }
}

void HdbscanWorkspace::Scratch::label(bool allow_single_cluster, HdbscanResult& out) {
    const CondensedTree& t = condensed;
    const std::size_t nc = t.clusters();
    const std::size_t n = out.labels.size();
    owner.resize(nc);
    cluster_label.assign(nc, -1);
    std::int32_t next = 0;
    for (std::uint32_t c = 0; c < nc; ++c) {
        if (t.selected(c)) {
            owner[c] = c;
            cluster_label[c] = next++;
            out.stability.push_back(t.stability(c));
        } else {
            owner[c] = c == 0 ? CondensedTree::no_index : owner[t.parent(c)];
        }
    }
    out.clusters = static_cast<std::size_t>(next);
    const bool root_kept = allow_single_cluster && t.selected(0);
    for (std::size_t p = 0; p < n; ++p) {
        const std::uint32_t c = owner[t.point_cluster(p)];
        const double lp = t.point_lambda(p);
        if (c == CondensedTree::no_index || (root_kept && !(lp >= t.death(0)))) {
            out.labels[p] = -1;
            out.probabilities[p] = 0.0;
            continue;
        }
        out.labels[p] = cluster_label[c];
        const double lmax = t.death(c);
        out.probabilities[p] = (lmax == 0.0 || std::isinf(lp)) ? 1.0 : std::min(lp, lmax) / lmax;
    }
}

HdbscanWorkspace::HdbscanWorkspace() : scratch_(std::make_unique<Scratch>()) {}
HdbscanWorkspace::~HdbscanWorkspace() = default;
HdbscanWorkspace::HdbscanWorkspace(HdbscanWorkspace&&) noexcept = default;
HdbscanWorkspace& HdbscanWorkspace::operator=(HdbscanWorkspace&&) noexcept = default;

void HdbscanWorkspace::cluster(std::span<const double> x, std::span<const double> y,
                               std::span<const double> z, const HdbscanOptions& options,
                               HdbscanResult& out) {
    options.validate();
    if (y.size() != x.size() || z.size() != x.size()) {
        throw core::ParameterError("HDBSCAN: the coordinate arrays differ in length (x " +
                                   std::to_string(x.size()) + ", y " + std::to_string(y.size()) +
                                   ", z " + std::to_string(z.size()) + ")");
    }
    const std::size_t n = x.size();
    if (n >= std::numeric_limits<std::uint32_t>::max() / 2) {
        throw core::ParameterError("HDBSCAN: too many points (" + std::to_string(n) + ")");
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i])) {
            throw core::ParameterError("HDBSCAN: point " + std::to_string(i) +
                                       " has a coordinate that is not a finite number");
        }
    }
    out.labels.assign(n, -1);
    out.probabilities.assign(n, 0.0);
    out.stability.clear();
    out.clusters = 0;
    if (n < 2) return;

    std::size_t k = options.min_samples == 0 ? options.min_cluster_size : options.min_samples;
    k = std::max<std::size_t>(1, std::min(k, n - 1));

    Scratch& s = *scratch_;
    s.stop = options.stop;
    const bool kd_tree =
        options.search == HdbscanSearch::kd_tree ||
        (options.search == HdbscanSearch::automatic && hdbscan_detail::kd_tree_pays(n, k));
    if (kd_tree) {
        s.tree.build(x, y, z);
        s.cores.compute(s.tree, k, options.stop, s.core2);
        s.mst.build(s.tree, s.cores.tree_order(), options.stop, s.edges);
    } else {
        s.core_distances(x, y, z, k);
        s.spanning_tree(x, y, z);
    }
    s.linkage.build(n, s.edges);
    s.condensed.build(s.linkage, options.min_cluster_size);
    s.condensed.select(options.allow_single_cluster);
    s.label(options.allow_single_cluster, out);
}

HdbscanResult hdbscan(std::span<const double> x, std::span<const double> y,
                      std::span<const double> z, const HdbscanOptions& options) {
    HdbscanWorkspace workspace;
    HdbscanResult out;
    workspace.cluster(x, y, z, options, out);
    return out;
}

}  // namespace peptkit::locate
