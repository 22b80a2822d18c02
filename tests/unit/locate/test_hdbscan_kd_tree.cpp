// HDBSCAN's k-d tree and the two searches on it (hdbscan_kd_tree.hpp,
// hdbscan_core_distances.hpp, hdbscan_spanning_tree.hpp), white box, against plain brute force
// written here:
//   - the tree: every point in its node's box, children partitioning their parent, small leaves,
//     the index a permutation;
//   - core distances: the k-th smallest of all n - 1 squared distances (std::nth_element), equal
//     bit for bit;
//   - the spanning tree: Prim's algorithm on the full mutual reachability matrix under the same
//     strict order of the edges, (mr2, a, b) with a < b, whose minimum spanning tree is unique:
//     the same edges, bit for bit.
// On random clouds, clustered clouds (Gaussian blobs in noise), lattices with exact ties (equal
// distances, equal core distances), repeated points, flat and degenerate clouds; n = 2 .. 5000
// and k from 1 to n - 1. Distances are squared as the implementation squares them,
// (dx*dx + dy*dy) + dz*dz.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "hdbscan_core_distances.hpp"
#include "hdbscan_kd_tree.hpp"
#include "hdbscan_spanning_tree.hpp"
#include "peptkit/core/interrupt.hpp"

using peptkit::locate::hdbscan_detail::CoreDistances;
using peptkit::locate::hdbscan_detail::KdTree;
using peptkit::locate::hdbscan_detail::MstEdge;
using peptkit::locate::hdbscan_detail::SpanningTree;

namespace {

struct Cloud {
    std::string name;
    std::vector<double> x, y, z;
    std::size_t size() const { return x.size(); }
    void add(double px, double py, double pz) {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
    }
};

double d2(const Cloud& c, std::size_t i, std::size_t j) {
    double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
    return dx * dx + dy * dy + dz * dz;
}

Cloud uniform(std::size_t n, double side, std::mt19937_64& rng) {
    Cloud c{"uniform " + std::to_string(n), {}, {}, {}};
    std::uniform_real_distribution<double> u(-side / 2, side / 2);
    for (std::size_t i = 0; i < n; ++i) c.add(u(rng), u(rng), u(rng));
    return c;
}

// Two or three Gaussian blobs (sigma 1) holding 80 % of the points, the rest uniform noise in a
// box of 100 mm, in shuffled order.
Cloud blobs(std::size_t n, std::mt19937_64& rng) {
    Cloud c{"blobs " + std::to_string(n), {}, {}, {}};
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    const int count = 2 + static_cast<int>(rng() % 2);
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 5 == 0) {
            c.add(u(rng), u(rng), u(rng));
        } else {
            const double cx = 12.0 * static_cast<double>(i % count);
            c.add(cx + g(rng), g(rng), 0.5 * g(rng));
        }
    }
    return c;
}

// Integer lattice blocks and lattice noise: many exactly equal distances and core distances.
Cloud lattice(std::size_t side, std::mt19937_64& rng) {
    Cloud c{"lattice " + std::to_string(side), {}, {}, {}};
    for (std::size_t i = 0; i < side; ++i) {
        for (std::size_t j = 0; j < side; ++j) {
            for (std::size_t k = 0; k < side; ++k) {
                c.add(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
            }
        }
    }
    std::uniform_int_distribution<int> cell(-10, 10);
    for (std::size_t i = 0; i < side * side; ++i) {
        c.add(2.0 * cell(rng), 2.0 * cell(rng), 0.5 * cell(rng));
    }
    return c;
}

// Points repeated two to four times (core distances of 0), and a few copies of one point.
Cloud repeated(std::size_t n, std::mt19937_64& rng) {
    Cloud base = uniform(n / 3 + 1, 10.0, rng);
    Cloud c{"repeated " + std::to_string(n), {}, {}, {}};
    for (std::size_t i = 0; c.size() < n; ++i) {
        const std::size_t j = i % base.size();
        const std::size_t copies = 1 + rng() % 4;
        for (std::size_t t = 0; t < copies && c.size() < n; ++t)
            c.add(base.x[j], base.y[j], base.z[j]);
    }
    return c;
}

// All the points on a plane (z = 3), or on a line, or all at one place.
Cloud flat(std::size_t n, int kind, std::mt19937_64& rng) {
    Cloud c{"flat " + std::to_string(kind) + " " + std::to_string(n), {}, {}, {}};
    std::uniform_real_distribution<double> u(0.0, 20.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (kind == 0) c.add(u(rng), u(rng), 3.0);
        if (kind == 1) c.add(u(rng), 1.0, 2.0);
        if (kind == 2) c.add(-4.0, 5.0, 6.0);
    }
    return c;
}

std::vector<Cloud> clouds() {
    std::mt19937_64 rng(20261225);
    std::vector<Cloud> all;
    for (std::size_t n : {2, 3, 4, 5, 9, 17, 33, 100, 400}) {
        all.push_back(uniform(n, 10.0, rng));
        all.push_back(blobs(n, rng));
        all.push_back(repeated(n, rng));
    }
    for (std::size_t side : {2, 3, 5, 8}) all.push_back(lattice(side, rng));
    for (int kind = 0; kind < 3; ++kind) {
        for (std::size_t n : {2, 20, 300}) all.push_back(flat(n, kind, rng));
    }
    all.push_back(blobs(2000, rng));
    all.push_back(uniform(1500, 100.0, rng));
    return all;
}

// k = 1, a few small ones, n / 10 (PEPT-ML's share), n - 1; distinct and within [1, n - 1].
std::vector<std::size_t> ks(std::size_t n) {
    std::vector<std::size_t> k = {1, 2, 5, n / 13, n / 10, n / 2, n - 1};
    for (auto& v : k) v = std::clamp<std::size_t>(v, 1, n - 1);
    std::sort(k.begin(), k.end());
    k.erase(std::unique(k.begin(), k.end()), k.end());
    return k;
}

std::vector<double> brute_core2(const Cloud& c, std::size_t k) {
    const std::size_t n = c.size();
    std::vector<double> core2(n), row;
    for (std::size_t i = 0; i < n; ++i) {
        row.clear();
        for (std::size_t j = 0; j < n; ++j) {
            if (j != i) row.push_back(d2(c, i, j));
        }
        std::nth_element(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(k - 1), row.end());
        core2[i] = row[k - 1];
    }
    return core2;
}

// Prim's algorithm under the strict order (w2, a, b), a < b the points' positions pos[i] (the
// k-d tree's order): the unique minimum spanning tree; edges by point index.
std::vector<MstEdge> brute_mst(const Cloud& c, const std::vector<double>& core2,
                               const std::vector<std::uint32_t>& pos) {
    const std::size_t n = c.size();
    struct Key {
        double w2;
        std::uint32_t a, b;
        bool operator<(const Key& o) const {
            if (w2 != o.w2) return w2 < o.w2;
            if (a != o.a) return a < o.a;
            return b < o.b;
        }
    };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Key> best(n, {inf, 0xffffffffu, 0xffffffffu});
    std::vector<std::size_t> from(n, 0);
    std::vector<char> in(n, 0);
    std::vector<MstEdge> edges;
    std::size_t p = 0;
    in[0] = 1;
    for (std::size_t step = 1; step < n; ++step) {
        for (std::size_t j = 0; j < n; ++j) {
            if (in[j]) continue;
            const double w = std::max({core2[p], core2[j], d2(c, p, j)});
            const Key e{w, std::min(pos[p], pos[j]), std::max(pos[p], pos[j])};
            if (e < best[j]) {
                best[j] = e;
                from[j] = p;
            }
        }
        std::size_t q = n;
        for (std::size_t j = 0; j < n; ++j) {
            if (!in[j] && (q == n || best[j] < best[q])) q = j;
        }
        in[q] = 1;
        edges.push_back({static_cast<std::uint32_t>(std::min(q, from[q])),
                         static_cast<std::uint32_t>(std::max(q, from[q])), best[q].w2});
        p = q;
    }
    return edges;
}

std::vector<std::uint32_t> positions(const KdTree& tree) {
    std::vector<std::uint32_t> pos(tree.size());
    for (std::uint32_t r = 0; r < tree.size(); ++r) pos[tree.index()[r]] = r;
    return pos;
}

void sort_edges(std::vector<MstEdge>& e) {
    std::sort(e.begin(), e.end(), [](const MstEdge& p, const MstEdge& q) {
        if (p.w2 != q.w2) return p.w2 < q.w2;
        if (p.a != q.a) return p.a < q.a;
        return p.b < q.b;
    });
}

}  // namespace

TEST(HdbscanKdTree, NodesHoldTheirPointsInTheirBoxes) {
    KdTree tree;  // reused, as the workspace does
    for (const Cloud& c : clouds()) {
        tree.build(c.x, c.y, c.z);
        const std::size_t n = c.size();
        ASSERT_EQ(tree.size(), n) << c.name;
        std::vector<std::uint32_t> index(tree.index(), tree.index() + n);
        std::vector<std::uint32_t> sorted = index;
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i) << c.name;
        for (std::size_t r = 0; r < n; ++r) {
            EXPECT_EQ(tree.x()[r], c.x[index[r]]);
            EXPECT_EQ(tree.y()[r], c.y[index[r]]);
            EXPECT_EQ(tree.z()[r], c.z[index[r]]);
        }
        const auto& nodes = tree.nodes();
        ASSERT_EQ(nodes[0].begin, 0u);
        ASSERT_EQ(nodes[0].end, n);
        for (std::size_t id = 0; id < nodes.size(); ++id) {
            const KdTree::Node& node = nodes[id];
            ASSERT_LT(node.begin, node.end) << c.name;
            if (node.right == 0) {
                EXPECT_LE(node.end - node.begin, KdTree::leaf_size) << c.name;
            } else {
                ASSERT_GT(node.right, id + 1);
                ASSERT_LT(node.right, nodes.size());
                EXPECT_EQ(nodes[id + 1].begin, node.begin);
                EXPECT_EQ(nodes[id + 1].end, nodes[node.right].begin);
                EXPECT_EQ(nodes[node.right].end, node.end);
                EXPECT_GT(node.end - node.begin, KdTree::leaf_size);
            }
            for (std::uint32_t r = node.begin; r < node.end; ++r) {
                const double p[3] = {tree.x()[r], tree.y()[r], tree.z()[r]};
                for (int a = 0; a < 3; ++a) {
                    EXPECT_LE(node.lo[a], p[a]);
                    EXPECT_GE(node.hi[a], p[a]);
                }
            }
        }
    }
}

TEST(HdbscanCoreDistances, EqualTheBruteForceBitForBit) {
    KdTree tree;
    CoreDistances cores;  // reused across clouds and k
    std::vector<double> core2;
    std::size_t checked = 0;
    for (const Cloud& c : clouds()) {
        tree.build(c.x, c.y, c.z);
        for (std::size_t k : ks(c.size())) {
            cores.compute(tree, k, nullptr, core2);
            const std::vector<double> want = brute_core2(c, k);
            ASSERT_EQ(core2, want) << c.name << " k " << k;
            for (std::size_t r = 0; r < c.size(); ++r) {
                ASSERT_EQ(cores.tree_order()[r], want[tree.index()[r]]) << c.name << " k " << k;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 150u);
}

TEST(HdbscanCoreDistances, LargeClusteredCloud) {
    std::mt19937_64 rng(5000);
    const Cloud c = blobs(5000, rng);
    KdTree tree;
    tree.build(c.x, c.y, c.z);
    CoreDistances cores;
    std::vector<double> core2;
    for (std::size_t k : {std::size_t{5}, std::size_t{375}}) {
        cores.compute(tree, k, nullptr, core2);
        EXPECT_EQ(core2, brute_core2(c, k)) << "k " << k;
    }
}

TEST(HdbscanCoreDistances, StopFlagInterrupts) {
    std::mt19937_64 rng(3);
    const Cloud c = uniform(200, 10.0, rng);
    KdTree tree;
    tree.build(c.x, c.y, c.z);
    CoreDistances cores;
    std::vector<double> core2;
    std::atomic<bool> stop{true};
    EXPECT_THROW(cores.compute(tree, 5, &stop, core2), peptkit::core::Interrupted);
}

TEST(HdbscanSpanningTree, EqualsTheUniqueTreeOfTheBruteForce) {
    KdTree tree;
    CoreDistances cores;
    SpanningTree mst;  // reused across clouds and k
    std::vector<double> core2;
    std::vector<MstEdge> edges;
    std::size_t checked = 0, tied = 0;
    for (const Cloud& c : clouds()) {
        tree.build(c.x, c.y, c.z);
        for (std::size_t k : ks(c.size())) {
            cores.compute(tree, k, nullptr, core2);
            mst.build(tree, cores.tree_order(), nullptr, edges);
            std::vector<MstEdge> want = brute_mst(c, core2, positions(tree));
            ASSERT_EQ(edges.size(), c.size() - 1) << c.name << " k " << k;
            sort_edges(edges);
            sort_edges(want);
            for (std::size_t e = 0; e < want.size(); ++e) {
                ASSERT_EQ(edges[e].a, want[e].a) << c.name << " k " << k << " edge " << e;
                ASSERT_EQ(edges[e].b, want[e].b) << c.name << " k " << k << " edge " << e;
                ASSERT_EQ(edges[e].w2, want[e].w2) << c.name << " k " << k << " edge " << e;
                tied += e > 0 && want[e].w2 == want[e - 1].w2;
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 150u);
    EXPECT_GT(tied, 1000u);  // the cases are full of equal weights
}

TEST(HdbscanSpanningTree, LargeClusteredCloud) {
    std::mt19937_64 rng(4999);
    const Cloud c = blobs(5000, rng);
    KdTree tree;
    tree.build(c.x, c.y, c.z);
    CoreDistances cores;
    SpanningTree mst;
    std::vector<double> core2;
    std::vector<MstEdge> edges;
    cores.compute(tree, 375, nullptr, core2);
    mst.build(tree, cores.tree_order(), nullptr, edges);
    std::vector<MstEdge> want = brute_mst(c, core2, positions(tree));
    sort_edges(edges);
    sort_edges(want);
    ASSERT_EQ(edges.size(), want.size());
    for (std::size_t e = 0; e < want.size(); ++e) {
        ASSERT_EQ(edges[e].a, want[e].a) << e;
        ASSERT_EQ(edges[e].b, want[e].b) << e;
        ASSERT_EQ(edges[e].w2, want[e].w2) << e;
    }
}

TEST(HdbscanSpanningTree, StopFlagInterrupts) {
    std::mt19937_64 rng(4);
    const Cloud c = uniform(200, 10.0, rng);
    KdTree tree;
    tree.build(c.x, c.y, c.z);
    CoreDistances cores;
    std::vector<double> core2;
    cores.compute(tree, 5, nullptr, core2);
    SpanningTree mst;
    std::vector<MstEdge> edges;
    std::atomic<bool> stop{true};
    EXPECT_THROW(mst.build(tree, cores.tree_order(), &stop, edges), peptkit::core::Interrupted);
}
