// Trajectory separation (segregate.hpp): closed-form cases, and the partition against pept's
// own construction (the minimum spanning tree of the windowed graph, cut at the distance),
// written here independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/locate/segregate.hpp"

using peptkit::core::LocationBlock;
using peptkit::locate::SegregateOptions;

namespace {

// pept's way: Kruskal's minimum spanning tree over the edges i -> i+1 .. i+window (weight: the
// distance, or +inf beyond max_time_interval), then the tree's edges shorter than the cut
// joined. Returns a canonical partition: each location's smallest member index.
std::vector<std::size_t> reference_partition(const LocationBlock& l, const SegregateOptions& o) {
    const std::size_t n = l.size();
    struct Edge {
        double w;
        std::size_t a, b;
    };
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j <= std::min(n - 1, i + o.window); ++j) {
            double w = std::hypot(l.x[j] - l.x[i], l.y[j] - l.y[i], l.z[j] - l.z[i]);
            if (l.t[j] - l.t[i] > o.max_time_interval) w = INFINITY;
            edges.push_back({w, i, j});
        }
    }
    std::stable_sort(edges.begin(), edges.end(),
                     [](const Edge& a, const Edge& b) { return a.w < b.w; });
    std::vector<std::size_t> tree_parent(n);
    std::iota(tree_parent.begin(), tree_parent.end(), std::size_t{0});
    auto root = [&](std::vector<std::size_t>& p, std::size_t i) {
        while (p[i] != i) i = p[i];
        return i;
    };
    std::vector<Edge> tree;
    for (const Edge& e : edges) {
        const std::size_t ra = root(tree_parent, e.a), rb = root(tree_parent, e.b);
        if (ra != rb) {
            tree_parent[ra] = rb;
            tree.push_back(e);
        }
    }
    std::vector<std::size_t> cut(n);
    std::iota(cut.begin(), cut.end(), std::size_t{0});
    for (const Edge& e : tree) {
        if (e.w < o.cut_distance) cut[root(cut, e.a)] = root(cut, e.b);
    }
    std::map<std::size_t, std::size_t> smallest;
    for (std::size_t i = 0; i < n; ++i) smallest.try_emplace(root(cut, i), i);
    std::vector<std::size_t> part(n);
    for (std::size_t i = 0; i < n; ++i) part[i] = smallest[root(cut, i)];
    return part;
}

LocationBlock two_tracks(std::size_t per_track, double gap_mm) {
    LocationBlock l;
    for (std::size_t i = 0; i < per_track; ++i) {
        const double t = static_cast<double>(i);
        l.push_back(t, t * 0.5, 0.0, 0.0, 0.1);
        l.push_back(t + 0.5, t * 0.5, gap_mm, 0.0, 0.1);
    }
    return l;
}

}  // namespace

TEST(Segregate, TwoParallelTracksGetTwoLabelsInOrderOfAppearance) {
    LocationBlock l = two_tracks(50, 40.0);
    const auto sum = peptkit::locate::segregate(l, {});
    EXPECT_EQ(sum.tracks, 2u);
    EXPECT_EQ(sum.unlabelled, 0u);
    for (std::size_t i = 0; i < l.size(); ++i) {
        EXPECT_EQ(l.label[i], l.y[i] == 0.0 ? 0 : 1) << i;  // the first location's track is 0
    }
}

TEST(Segregate, CloseTracksJoinAndShortOnesAreUnlabelled) {
    LocationBlock l = two_tracks(50, 5.0);  // closer than the cut distance: one track
    auto sum = peptkit::locate::segregate(l, {});
    EXPECT_EQ(sum.tracks, 1u);
    // Four stray points far away from each other: each a track of one, below the minimum.
    LocationBlock s = two_tracks(20, 40.0);
    for (int k = 0; k < 4; ++k) s.push_back(100.0 + k, 500.0 + 100.0 * k, 0.0, 0.0, 0.1);
    sum = peptkit::locate::segregate(s, {});
    EXPECT_EQ(sum.tracks, 2u);
    EXPECT_EQ(sum.unlabelled, 4u);
    for (std::size_t i = 40; i < 44; ++i) EXPECT_EQ(s.label[i], -1);
}

TEST(Segregate, TimeGapsAndTheWindowSplitTracks) {
    // One tracer standing still, seen for 10 ms, away for 100 ms, then seen again.
    LocationBlock l;
    for (int i = 0; i < 10; ++i) l.push_back(i, 1.0, 2.0, 3.0, 0.1);
    for (int i = 0; i < 10; ++i) l.push_back(110 + i, 1.0, 2.0, 3.0, 0.1);
    SegregateOptions o;
    EXPECT_EQ(peptkit::locate::segregate(l, o).tracks, 1u);  // as pept: space alone joins them
    o.max_time_interval = 50.0;
    EXPECT_EQ(peptkit::locate::segregate(l, o).tracks, 2u);
    EXPECT_EQ(l.label[9], 0);
    EXPECT_EQ(l.label[10], 1);
}

TEST(Segregate, SamePartitionAsTheCutMinimumSpanningTree) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> step(0.0, 3.0);
    std::uniform_real_distribution<double> u(0.0, 200.0);
    for (int trial = 0; trial < 40; ++trial) {
        // Three random walks, interleaved, with some stray points.
        LocationBlock l;
        double p[3][3] = {
            {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
        for (int i = 0; i < 120; ++i) {
            const int k = i % 3;
            for (double& c : p[k]) c += step(rng);
            if (i % 17 == 5) {
                l.push_back(i, u(rng), u(rng), u(rng), 0.0);
            } else {
                l.push_back(i, p[k][0], p[k][1], p[k][2], 0.0);
            }
        }
        SegregateOptions o;
        o.window = 1 + static_cast<std::size_t>(trial % 9);
        o.cut_distance = 4.0 + trial % 5;
        o.min_trajectory_size = 1;
        if (trial % 4 == 0) o.max_time_interval = 2.5;
        const auto want = reference_partition(l, o);
        peptkit::locate::segregate(l, o);
        // The same partition: two locations share a label exactly when they share a piece.
        for (std::size_t i = 0; i < l.size(); ++i) {
            for (std::size_t j = i + 1; j < l.size(); ++j) {
                ASSERT_EQ(l.label[i] == l.label[j], want[i] == want[j])
                    << "trial " << trial << ", locations " << i << " and " << j;
            }
        }
    }
}

TEST(Segregate, RefusesLocationsOutOfTimeOrderAndBadOptions) {
    LocationBlock l;
    l.push_back(2.0, 0, 0, 0, 0);
    l.push_back(1.0, 0, 0, 0, 0);
    EXPECT_THROW(peptkit::locate::segregate(l, {}), peptkit::core::InputError);
    peptkit::locate::sort_by_time(l);
    EXPECT_EQ(l.t[0], 1.0);
    EXPECT_NO_THROW(peptkit::locate::segregate(l, {}));
    SegregateOptions o;
    o.window = 0;
    EXPECT_THROW(o.validate(), peptkit::core::ParameterError);
    o = {};
    o.cut_distance = 0.0;
    EXPECT_THROW(o.validate(), peptkit::core::ParameterError);
}
