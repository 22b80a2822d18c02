// HDBSCAN's core distances on the k-d tree (the method and why it is exact:
// hdbscan_core_distances.hpp).
#include "hdbscan_core_distances.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hdbscan_band_select.hpp"
#include "peptkit/core/interrupt.hpp"
#include "vector_kernel.hpp"

namespace peptkit::locate::hdbscan_detail {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
// The bounds come from this many points done just before in tree order.
constexpr std::size_t bound_window = 16;
// Below this many neighbours, an upper bound from as many points around p in tree order.
constexpr std::size_t probe_size = CoreDistances::probe_size;

// (PEPTKIT_KERNEL: vector_kernel.hpp.)

// The squared distances from p to the n points into row.
PEPTKIT_KERNEL void distance_row(const double* x, const double* y, const double* z, std::size_t n,
                                 double px, double py, double pz, double* row) {
#pragma omp simd
    for (std::size_t j = 0; j < n; ++j) {
        double dx = px - x[j], dy = py - y[j], dz = pz - z[j];
        row[j] = dx * dx + dy * dy + dz * dz;
    }
}

}  // namespace

void CoreDistances::compute(const KdTree& tree, std::size_t k, const std::atomic<bool>* stop,
                            std::vector<double>& core2) {
    const std::size_t n = tree.size();
    const double *x = tree.x(), *y = tree.y(), *z = tree.z();
    const std::vector<KdTree::Node>& nodes = tree.nodes();
    core2_.resize(n);
    core_.resize(n);
    band_.resize(n);
    row_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if ((i & 63) == 0 && stop != nullptr && stop->load(std::memory_order_relaxed)) {
            throw core::Interrupted();
        }
        const double px = x[i], py = y[i], pz = z[i];
        double lo = 0.0, hi = infinity;
        const std::size_t j0 = i > bound_window ? i - bound_window : 0;
        narrow_band(x + j0, y + j0, z + j0, core_.data() + j0, i - j0, px, py, pz, lo, hi);
        const double lower2 = lo * lo * (1.0 - 1e-9);
        double upper2 = hi * hi * (1.0 + 1e-9);
        // For few neighbours, a tighter upper bound: the k-th smallest squared distance to the
        // probe_size points around p in tree order (the k-th of a subset is no smaller than the
        // k-th of all).
        if (k < probe_size && n > probe_size) {
            const std::size_t j0 =
                std::min(i > probe_size / 2 ? i - probe_size / 2 : 0, n - probe_size - 1);
            distance_row(x + j0, y + j0, z + j0, probe_size + 1, px, py, pz, probe_);
            probe_[i - j0] = probe_[probe_size];  // p itself out
            std::nth_element(probe_, probe_ + (k - 1), probe_ + probe_size);
            upper2 = std::min(upper2, probe_[k - 1]);
        }
        // One walk down the tree: skip what is beyond the band, count what is within its
        // inner radius, look at the rest point by point.
        std::size_t below = 0, in_band = 0;
        stack_.clear();
        stack_.push_back(0);
        while (!stack_.empty()) {
            const std::uint32_t id = stack_.back();
            stack_.pop_back();
            const KdTree::Node& node = nodes[id];
            if (KdTree::box_min2(node, px, py, pz) > upper2) continue;
            if (KdTree::box_max2(node, px, py, pz) < lower2) {
                below += node.end - node.begin;
            } else if (node.right == 0) {
                // row_ is scratch here (by_row fills it whole when it is used).
                below += split_at_band(x + node.begin, y + node.begin, z + node.begin,
                                       node.end - node.begin, px, py, pz, lower2, upper2,
                                       row_.data() + node.begin, band_.data(), in_band);
            } else {
                stack_.push_back(node.right);
                stack_.push_back(id + 1);
            }
        }
        // p itself, at 0: below the band, or in it.
        if (0.0 < lower2) {
            --below;
        } else {
            auto end = band_.begin() + static_cast<std::ptrdiff_t>(in_band);
            *std::find(band_.begin(), end, 0.0) = band_[in_band - 1];
            --in_band;
        }
        double c2;
        if (below < k && k <= below + in_band) {
            c2 = select_rank(band_.data(), in_band, k - 1 - below, lower2, upper2);
        } else {
            c2 = by_row(tree, i, k);
        }
        core2_[i] = c2;
        core_[i] = std::sqrt(c2);
    }
    core2.resize(n);
    const std::uint32_t* index = tree.index();
    for (std::size_t r = 0; r < n; ++r) core2[index[r]] = core2_[r];
}

double CoreDistances::by_row(const KdTree& tree, std::size_t i, std::size_t k) {
    const std::size_t n = tree.size();
    distance_row(tree.x(), tree.y(), tree.z(), n, tree.x()[i], tree.y()[i], tree.z()[i],
                 row_.data());
    row_[i] = row_[n - 1];  // p itself out
    auto at = row_.begin() + static_cast<std::ptrdiff_t>(k - 1);
    std::nth_element(row_.begin(), at, row_.begin() + static_cast<std::ptrdiff_t>(n - 1));
    return *at;
}

}  // namespace peptkit::locate::hdbscan_detail
