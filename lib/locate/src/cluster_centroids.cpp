#include "cluster_centroids.hpp"

#include <algorithm>
#include <cmath>

namespace peptkit::locate {

std::vector<ClusterCentroid> cluster_centroids(std::span<const double> t, std::span<const double> x,
                                               std::span<const double> y, std::span<const double> z,
                                               std::span<const double> error,
                                               std::span<const std::int32_t> labels,
                                               std::span<const double> weights,
                                               std::size_t clusters) {
    std::vector<ClusterCentroid> c(clusters);
    std::vector<double> sum_w(clusters, 0.0);
    for (std::size_t k = 0; k < clusters; ++k) c[k].label = static_cast<std::int32_t>(k);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (labels[i] < 0) continue;
        const auto k = static_cast<std::size_t>(labels[i]);
        ClusterCentroid& g = c[k];
        const double w = weights[i];
        g.t += w * t[i], g.x += w * x[i], g.y += w * y[i], g.z += w * z[i];
        if (!error.empty()) g.mean_error += w * error[i];
        sum_w[k] += w;
        ++g.size;
    }
    for (std::size_t k = 0; k < clusters; ++k) {
        if (!(sum_w[k] > 0.0)) continue;
        ClusterCentroid& g = c[k];
        g.t /= sum_w[k], g.x /= sum_w[k], g.y /= sum_w[k], g.z /= sum_w[k];
        g.mean_error /= sum_w[k];
    }
    // The spread in two passes: the weighted mean distance, then the deviations from it.
    std::vector<double> mean_d(clusters, 0.0), var(clusters, 0.0);
    auto distance = [&](std::size_t i) {
        const ClusterCentroid& g = c[static_cast<std::size_t>(labels[i])];
        const double dx = x[i] - g.x, dy = y[i] - g.y, dz = z[i] - g.z;
        return std::sqrt(dx * dx + dy * dy + dz * dz);
    };
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (labels[i] >= 0) mean_d[static_cast<std::size_t>(labels[i])] += weights[i] * distance(i);
    }
    for (std::size_t k = 0; k < clusters; ++k) {
        if (sum_w[k] > 0.0) mean_d[k] /= sum_w[k];
    }
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (labels[i] < 0) continue;
        const auto k = static_cast<std::size_t>(labels[i]);
        const double d = distance(i) - mean_d[k];
        var[k] += weights[i] * d * d;
    }
    for (std::size_t k = 0; k < clusters; ++k) {
        if (sum_w[k] > 0.0) c[k].spread = std::sqrt(var[k] / sum_w[k]);
    }
    std::vector<ClusterCentroid> kept;
    for (std::size_t k = 0; k < clusters; ++k) {
        if (sum_w[k] > 0.0) kept.push_back(c[k]);
    }
    return kept;
}

void keep_largest(std::vector<ClusterCentroid>& c, std::size_t keep) {
    if (c.size() > keep) {
        std::stable_sort(
            c.begin(), c.end(),
            [](const ClusterCentroid& a, const ClusterCentroid& b) { return a.size > b.size; });
        c.resize(keep);
    }
    std::stable_sort(c.begin(), c.end(),
                     [](const ClusterCentroid& a, const ClusterCentroid& b) { return a.t < b.t; });
}

}  // namespace peptkit::locate
