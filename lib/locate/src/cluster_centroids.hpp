// The centroid of each cluster of a labelled set of points: what both PEPT-ML passes make of a
// clustering (pept's Centroids, weighted). Labels 0 .. clusters - 1 (-1: noise, left out).
//
// Each point is weighted by its membership strength (HDBSCAN's probability: 1 for the points
// that stay in the cluster to its end, less for those that leave it early). pept averages a
// cluster's points with equal weights, so the stray points HDBSCAN keeps at a cluster's edge
// (a real member is any point that falls out of it, however early) pull its centroid: in the
// static 2-tracer recording, by up to 5 mm towards the other tracer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace peptkit::locate {

struct ClusterCentroid {
    double t = 0.0, x = 0.0, y = 0.0, z = 0.0;
    double mean_error = 0.0;  // the weighted mean of the points' `error` (when given)
    // The weighted population standard deviation of the points' distances from the centroid.
    double spread = 0.0;
    std::size_t size = 0;
    std::int32_t label = 0;
};

// Points (t[i], x[i], y[i], z[i]) with labels[i] and weights[i] (> 0 for the members of a
// cluster); `error` may be empty. One centroid per cluster with a positive total weight, in
// label order.
std::vector<ClusterCentroid> cluster_centroids(std::span<const double> t, std::span<const double> x,
                                               std::span<const double> y, std::span<const double> z,
                                               std::span<const double> error,
                                               std::span<const std::int32_t> labels,
                                               std::span<const double> weights,
                                               std::size_t clusters);

// Keeps the `keep` largest (by size; equal sizes by label), in their order of time.
void keep_largest(std::vector<ClusterCentroid>& centroids, std::size_t keep);

}  // namespace peptkit::locate
