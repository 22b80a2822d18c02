#include "peptkit/locate/segregate.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "require_time_order.hpp"

namespace peptkit::locate {

namespace {

// Union-find with union by size and path halving.
class DisjointSets {
  public:
    explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
        std::iota(parent_.begin(), parent_.end(), std::size_t{0});
    }
    std::size_t find(std::size_t i) {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }
    void join(std::size_t a, std::size_t b) {
        a = find(a), b = find(b);
        if (a == b) return;
        if (size_[a] < size_[b]) std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
    }
    std::size_t size(std::size_t root) const { return size_[root]; }

  private:
    std::vector<std::size_t> parent_, size_;
};

}  // namespace

void SegregateOptions::validate() const {
    if (window < 1) throw core::ParameterError("segregate window: must be at least 1 location");
    if (!(cut_distance > 0.0)) {
        throw core::ParameterError("segregate cut distance: must be positive, got " +
                                   core::format_g(cut_distance) + " mm");
    }
    if (!(max_time_interval > 0.0)) {
        throw core::ParameterError("segregate max time interval: must be positive, got " +
                                   core::format_g(max_time_interval) + " ms");
    }
}

SegregateSummary segregate(core::LocationBlock& l, const SegregateOptions& o) {
    o.validate();
    const std::size_t n = l.size();
    require_time_order(l, "segregate");
    DisjointSets sets(n);
    const double cut2 = o.cut_distance * o.cut_distance;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t last = std::min(n - 1, i + o.window);
        for (std::size_t j = i + 1; j <= last; ++j) {
            if (l.t[j] - l.t[i] > o.max_time_interval) break;  // times only grow
            const double dx = l.x[j] - l.x[i], dy = l.y[j] - l.y[i], dz = l.z[j] - l.z[i];
            if (dx * dx + dy * dy + dz * dz < cut2) sets.join(i, j);
        }
    }
    SegregateSummary sum;
    std::vector<std::int32_t> label_of_root(n, -2);  // -2: not met yet
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t r = sets.find(i);
        if (label_of_root[r] == -2) {
            label_of_root[r] = sets.size(r) >= o.min_trajectory_size
                                   ? static_cast<std::int32_t>(sum.tracks++)
                                   : -1;
        }
        l.label[i] = label_of_root[r];
        if (l.label[i] < 0) ++sum.unlabelled;
    }
    return sum;
}

void sort_by_time(core::LocationBlock& l) {
    std::vector<std::size_t> order(l.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return l.t[a] < l.t[b]; });
    core::LocationBlock sorted;
    sorted.reserve(l.size());
    for (std::size_t i : order) sorted.push_back(l.at(i));
    l = std::move(sorted);
}

}  // namespace peptkit::locate
