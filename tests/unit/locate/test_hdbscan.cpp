// HDBSCAN: identity with a plain brute-force reference on many small random cases, ties on a
// lattice (determinism and independence of the point order), known synthetic truth (Gaussian
// blobs in uniform noise), hand-checkable cases (cubes of points, duplicates) and bad input.
//
// The reference builds the cluster hierarchy without a spanning tree: the full mutual
// reachability matrix, then the connected components of {mr <= t} at every distinct level t
// (all n (n - 1) / 2 pairs by mr, joined level by level in a union-find: O(n^2 log n), so it
// also serves for a few thousand points); a component that appears at level t is a node whose
// children are the components just below t that it joins (two or more: equal-weight merges make
// one level). From
// that tree it derives the condensed tree as a list of rows (parent, child, lambda, size), the
// stabilities by summing the rows, the excess-of-mass selection, the labels and the
// probabilities, each the obvious way. Distances are squared as the implementation squares them,
// (dx*dx + dy*dy) + dz*dz, so levels compare exactly.
#include "peptkit/locate/hdbscan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"

using peptkit::locate::HdbscanOptions;
using peptkit::locate::HdbscanResult;
using peptkit::locate::HdbscanSearch;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

struct Cloud {
    std::vector<double> x, y, z;
    std::size_t size() const { return x.size(); }
    void add(double px, double py, double pz) {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
    }
};

HdbscanResult run(const Cloud& c, const HdbscanOptions& o) {
    return peptkit::locate::hdbscan(c.x, c.y, c.z, o);
}

HdbscanOptions options(std::size_t min_cluster_size, std::size_t min_samples = 0,
                       bool allow_single_cluster = false) {
    HdbscanOptions o;
    o.min_cluster_size = min_cluster_size;
    o.min_samples = min_samples;
    o.allow_single_cluster = allow_single_cluster;
    return o;
}

// ---------------------------------------------------------------------------------------------
// The reference

struct Reference {
    HdbscanResult result;
    std::size_t many_way_levels = 0;  // hierarchy nodes joining three or more components
    bool root_selected = false;
};

double lambda_of(double w2) {
    return w2 > 0.0 ? 1.0 / std::sqrt(w2) : infinity;
}

Reference reference_hdbscan(const Cloud& c, const HdbscanOptions& o) {
    const std::size_t n = c.size();
    Reference ref;
    HdbscanResult& r = ref.result;
    r.labels.assign(n, -1);
    r.probabilities.assign(n, 0.0);
    if (n < 2) return ref;
    std::size_t k = o.min_samples == 0 ? o.min_cluster_size : o.min_samples;
    k = std::max<std::size_t>(1, std::min(k, n - 1));
    const std::size_t m = o.min_cluster_size;

    // Squared distances, core distances, mutual reachability.
    std::vector<std::vector<double>> d2(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
            d2[i][j] = dx * dx + dy * dy + dz * dz;
        }
    }
    std::vector<double> core2(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> others;
        for (std::size_t j = 0; j < n; ++j) {
            if (j != i) others.push_back(d2[i][j]);
        }
        std::sort(others.begin(), others.end());
        core2[i] = others[k - 1];
    }
    auto mr2 = [&](std::size_t i, std::size_t j) {
        return std::max({core2[i], core2[j], d2[i][j]});
    };
    // The hierarchy, level by level: all pairs by mr, and at each distinct level t the
    // components of {mr <= t} from a union-find over the points. Nodes 0 .. n - 1 are the points.
    struct Node {
        double w2 = -1.0;
        std::vector<std::size_t> members;  // ascending
        std::vector<std::size_t> children;
    };
    std::vector<Node> nodes(n);
    for (std::size_t i = 0; i < n; ++i) nodes[i].members = {i};
    struct Pair {
        double mr2;
        std::size_t a, b;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) pairs.push_back({mr2(i, j), i, j});
    }
    std::sort(pairs.begin(), pairs.end(),
              [](const Pair& p, const Pair& q) { return p.mr2 < q.mr2; });
    std::vector<std::size_t> uf(n), node_of(n);  // node_of[root]: the node of its component
    std::iota(uf.begin(), uf.end(), std::size_t{0});
    std::iota(node_of.begin(), node_of.end(), std::size_t{0});
    auto find = [&](std::size_t p) {
        while (uf[p] != p) p = uf[p] = uf[uf[p]];
        return p;
    };
    for (std::size_t g = 0; g < pairs.size();) {
        const double t = pairs[g].mr2;
        std::size_t e = g;
        while (e < pairs.size() && pairs[e].mr2 == t) ++e;
        // The components below t that the pairs at t join, then join them.
        std::vector<std::size_t> old_roots;
        for (std::size_t q = g; q < e; ++q) {
            std::size_t ra = find(pairs[q].a), rb = find(pairs[q].b);
            if (ra == rb) continue;
            old_roots.push_back(ra);
            old_roots.push_back(rb);
        }
        if (old_roots.empty()) {
            g = e;
            continue;
        }
        std::vector<std::pair<std::size_t, std::size_t>> old_nodes;  // (old root, its node)
        for (std::size_t r : old_roots) old_nodes.emplace_back(r, node_of[r]);
        for (std::size_t q = g; q < e; ++q) uf[find(pairs[q].a)] = find(pairs[q].b);
        std::map<std::size_t, std::set<std::size_t>> joined;  // new root -> old nodes
        for (auto [r, node] : old_nodes) joined[find(r)].insert(node);
        for (const auto& [root, parts] : joined) {
            Node node;
            node.w2 = t;
            for (std::size_t part : parts) {
                node.children.push_back(part);
                node.members.insert(node.members.end(), nodes[part].members.begin(),
                                    nodes[part].members.end());
            }
            std::sort(node.members.begin(), node.members.end());
            ref.many_way_levels += node.children.size() > 2;
            node_of[root] = nodes.size();
            nodes.push_back(std::move(node));
        }
        g = e;
    }
    const std::size_t root = node_of[find(0)];
    EXPECT_EQ(nodes[root].members.size(), n);

    // The condensed tree as rows.
    struct Row {
        std::size_t parent, child;  // child: a point, or a cluster when is_cluster
        bool is_cluster;
        double lambda;
        std::size_t size;
    };
    std::vector<Row> rows;
    std::vector<double> birth{0.0};
    std::vector<int> cluster_parent{-1};
    std::vector<std::pair<std::size_t, std::size_t>> queue{{root, 0}};
    for (std::size_t head = 0; head < queue.size(); ++head) {
        auto [id, cl] = queue[head];
        const double lambda = lambda_of(nodes[id].w2);
        std::vector<std::size_t> ch = nodes[id].children;
        std::sort(ch.begin(), ch.end(), [&](std::size_t a, std::size_t b) {
            return nodes[a].members.front() < nodes[b].members.front();
        });
        std::size_t big = 0;
        for (std::size_t a : ch) big += nodes[a].members.size() >= m;
        for (std::size_t a : ch) {
            const std::size_t size = nodes[a].members.size();
            if (size >= m && big >= 2) {
                rows.push_back({cl, birth.size(), true, lambda, size});
                queue.emplace_back(a, birth.size());
                birth.push_back(lambda);
                cluster_parent.push_back(static_cast<int>(cl));
            } else if (size >= m) {
                queue.emplace_back(a, cl);
            } else {
                for (std::size_t p : nodes[a].members) rows.push_back({cl, p, false, lambda, 1});
            }
        }
    }
    const std::size_t nc = birth.size();

    // Stabilities, excess of mass.
    std::vector<double> stability(nc, 0.0), lambda_max(nc, 0.0);
    for (const Row& row : rows) {
        stability[row.parent] += (row.lambda - birth[row.parent]) * static_cast<double>(row.size);
        lambda_max[row.parent] = std::max(lambda_max[row.parent], row.lambda);
    }
    std::vector<double> value = stability;
    std::vector<bool> selected(nc, false);
    auto descends_from = [&](std::size_t d, std::size_t a) {
        for (int p = cluster_parent[d]; p >= 0; p = cluster_parent[p]) {
            if (static_cast<std::size_t>(p) == a) return true;
        }
        return false;
    };
    for (std::size_t cl = nc; cl-- > (o.allow_single_cluster ? 0u : 1u);) {
        double sub = 0.0;
        for (const Row& row : rows) {
            if (row.is_cluster && row.parent == cl) sub += value[row.child];
        }
        if (sub > value[cl]) {
            value[cl] = sub;
        } else {
            selected[cl] = true;
            for (std::size_t d = cl + 1; d < nc; ++d) {
                if (descends_from(d, cl)) selected[d] = false;
            }
        }
    }

    // Labels and probabilities.
    ref.root_selected = selected[0];
    std::vector<int> label_of(nc, -1);
    for (std::size_t cl = 0; cl < nc; ++cl) {
        if (!selected[cl]) continue;
        label_of[cl] = static_cast<int>(r.clusters++);
        r.stability.push_back(stability[cl]);
    }
    for (const Row& row : rows) {
        if (row.is_cluster) continue;
        int cl = static_cast<int>(row.parent);
        while (cl >= 0 && !selected[cl]) cl = cluster_parent[cl];
        if (cl < 0) continue;
        if (cl == 0 && !(row.lambda >= lambda_max[0])) continue;
        r.labels[row.child] = label_of[cl];
        const double lmax = lambda_max[cl];
        r.probabilities[row.child] =
            (lmax == 0.0 || std::isinf(row.lambda)) ? 1.0 : std::min(row.lambda, lmax) / lmax;
    }
    return ref;
}

// Relative agreement (equal infinities agree).
bool close(double a, double b, double rel) {
    if (a == b) return true;
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

void expect_same(const HdbscanResult& got, const HdbscanResult& want, const std::string& what) {
    ASSERT_EQ(got.labels.size(), want.labels.size()) << what;
    EXPECT_EQ(got.clusters, want.clusters) << what;
    EXPECT_EQ(got.labels, want.labels) << what;
    ASSERT_EQ(got.stability.size(), want.stability.size()) << what;
    for (std::size_t c = 0; c < got.stability.size(); ++c) {
        EXPECT_TRUE(close(got.stability[c], want.stability[c], 1e-12))
            << what << ": cluster " << c << " stability " << got.stability[c] << " vs "
            << want.stability[c];
    }
    ASSERT_EQ(got.probabilities.size(), want.probabilities.size()) << what;
    for (std::size_t p = 0; p < got.probabilities.size(); ++p) {
        EXPECT_TRUE(close(got.probabilities[p], want.probabilities[p], 1e-12))
            << what << ": point " << p << " probability " << got.probabilities[p] << " vs "
            << want.probabilities[p];
    }
}

// ---------------------------------------------------------------------------------------------
// Data

// Gaussian blobs (sigma per axis) at the centres, then uniform noise in [-half, half]^3.
Cloud blobs(const std::vector<std::array<double, 3>>& centres, std::size_t per_blob, double sigma,
            std::size_t noise, double half, std::mt19937_64& rng) {
    std::normal_distribution<double> gauss(0.0, sigma);
    std::uniform_real_distribution<double> box(-half, half);
    Cloud c;
    for (const auto& ctr : centres) {
        for (std::size_t i = 0; i < per_blob; ++i) {
            c.add(ctr[0] + gauss(rng), ctr[1] + gauss(rng), ctr[2] + gauss(rng));
        }
    }
    for (std::size_t i = 0; i < noise; ++i) c.add(box(rng), box(rng), box(rng));
    return c;
}

// A small random mixture: 2-4 blobs of random widths and weights plus uniform noise, the points
// in random order, n in [10, 40].
Cloud random_mixture(std::mt19937_64& rng) {
    std::uniform_int_distribution<std::size_t> n_dist(10, 40), blob_dist(2, 4);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const std::size_t n = n_dist(rng), nb = blob_dist(rng);
    const double noise_share = 0.3 * uni(rng);
    std::vector<std::array<double, 4>> blob(nb);  // centre, sigma
    for (auto& b : blob)
        b = {20 * uni(rng) - 10, 20 * uni(rng) - 10, 20 * uni(rng) - 10, 0.3 + 1.5 * uni(rng)};
    std::normal_distribution<double> gauss(0.0, 1.0);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        if (uni(rng) < noise_share) {
            c.add(30 * uni(rng) - 15, 30 * uni(rng) - 15, 30 * uni(rng) - 15);
        } else {
            const auto& b = blob[static_cast<std::size_t>(uni(rng) * static_cast<double>(nb))];
            c.add(b[0] + b[3] * gauss(rng), b[1] + b[3] * gauss(rng), b[2] + b[3] * gauss(rng));
        }
    }
    return c;
}

// The unit cube's 8 corners, shifted.
void add_cube(Cloud& c, double ox, double oy, double oz) {
    for (int i = 0; i < 8; ++i) c.add(ox + (i & 1), oy + ((i >> 1) & 1), oz + ((i >> 2) & 1));
}

// The points in the order perm[0], perm[1], ...
Cloud permuted(const Cloud& c, const std::vector<std::size_t>& perm) {
    Cloud out;
    for (std::size_t i : perm) out.add(c.x[i], c.y[i], c.z[i]);
    return out;
}

// Whether two labellings make the same partition (noise as noise).
bool same_partition(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
    if (a.size() != b.size()) return false;
    std::map<std::int32_t, std::int32_t> ab, ba;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if ((a[i] < 0) != (b[i] < 0)) return false;
        if (a[i] < 0) continue;
        auto [it, fresh] = ab.emplace(a[i], b[i]);
        auto [jt, fresh2] = ba.emplace(b[i], a[i]);
        if (it->second != b[i] || jt->second != a[i]) return false;
    }
    return true;
}

std::size_t count(const std::vector<std::int32_t>& labels, std::int32_t value) {
    return static_cast<std::size_t>(std::count(labels.begin(), labels.end(), value));
}

// ---------------------------------------------------------------------------------------------
// Identity with the reference

TEST(Hdbscan, MatchesTheBruteForceReferenceOnRandomMixtures) {
    std::mt19937_64 rng(4242);
    const std::size_t sizes[] = {2, 3, 4, 5, 7, 10};
    const std::size_t samples[] = {0, 1, 2, 3, 5};
    std::size_t cases = 0, split = 0, single = 0, with_noise = 0, many_way = 0;
    peptkit::locate::HdbscanWorkspace workspace;  // reused across sizes, as in a pipeline
    for (int rep = 0; rep < 150; ++rep) {
        const Cloud c = random_mixture(rng);
        for (std::size_t mcs : sizes) {
            for (std::size_t ms : {samples[rep % 5], samples[(rep + 2) % 5]}) {
                for (bool one : {false, true}) {
                    const HdbscanOptions o = options(mcs, ms, one);
                    const Reference ref = reference_hdbscan(c, o);
                    HdbscanResult got;
                    workspace.cluster(c.x, c.y, c.z, o, got);
                    expect_same(got, ref.result,
                                "case " + std::to_string(rep) + " n " + std::to_string(c.size()) +
                                    " mcs " + std::to_string(mcs) + " ms " + std::to_string(ms) +
                                    (one ? " single" : ""));
                    ++cases;
                    split += got.clusters >= 2;
                    single += ref.root_selected;
                    with_noise += got.clusters > 0 && count(got.labels, -1) > 0;
                    many_way += ref.many_way_levels > 0;
                }
            }
        }
        if (HasFailure()) break;
    }
    // The cases cover what they should: splits, single clusters, noise, and levels where three
    // or more components join at once (ties of core distances).
    EXPECT_EQ(cases, 150u * 6 * 2 * 2);
    EXPECT_GT(split, cases / 10);
    EXPECT_GT(single, 20u);
    EXPECT_GT(with_noise, cases / 10);
    EXPECT_GT(many_way, 5u);
}

// Lattice points: many equal distances and equal core distances.
Cloud lattice_case(std::mt19937_64& rng) {
    Cloud c;
    std::uniform_int_distribution<int> coord(-8, 8), size(2, 3);
    const int blocks = 2 + static_cast<int>(rng() % 2);
    for (int b = 0; b < blocks; ++b) {
        int ox = coord(rng), oy = coord(rng), oz = coord(rng), s = size(rng);
        for (int i = 0; i < s; ++i) {
            for (int j = 0; j < s; ++j) {
                for (int k = 0; k < 3; ++k) c.add(ox + i, oy + j, oz + k);
            }
        }
    }
    for (int i = 0; i < 4; ++i) c.add(2 * coord(rng), 2 * coord(rng), 2 * coord(rng));
    return c;
}

TEST(Hdbscan, LatticeTiesMatchTheReference) {
    std::mt19937_64 rng(77);
    std::size_t many_way = 0;
    for (int rep = 0; rep < 40; ++rep) {
        const Cloud c = lattice_case(rng);
        for (std::size_t mcs : {2, 4, 6}) {
            for (std::size_t ms : {0, 1, 3}) {
                for (bool one : {false, true}) {
                    const HdbscanOptions o = options(mcs, ms, one);
                    const Reference ref = reference_hdbscan(c, o);
                    many_way += ref.many_way_levels > 0;
                    expect_same(run(c, o), ref.result,
                                "lattice " + std::to_string(rep) + " mcs " + std::to_string(mcs) +
                                    " ms " + std::to_string(ms) + (one ? " single" : ""));
                }
            }
        }
        if (HasFailure()) break;
    }
    EXPECT_GT(many_way, 100u);
}

// The result depends on the points, not on their order: under any permutation the partition is
// the same, each point keeps its probability, and the stabilities are the same numbers (the
// hierarchy is that of the thresholded graph, and every sum is taken in an order the tree fixes).
// Only the numbering of the clusters may change (it follows the smallest point index). Repeated
// calls, with a fresh or a reused workspace, give identical results.
TEST(Hdbscan, LatticeTiesAreDeterministicAndIndependentOfPointOrder) {
    std::mt19937_64 rng(99);
    peptkit::locate::HdbscanWorkspace workspace;
    std::size_t clustered = 0;
    for (int rep = 0; rep < 30; ++rep) {
        const Cloud c = lattice_case(rng);
        for (std::size_t mcs : {2, 4, 6}) {
            for (bool one : {false, true}) {
                const HdbscanOptions o = options(mcs, 0, one);
                const HdbscanResult first = run(c, o);
                clustered += first.clusters > 0;
                HdbscanResult again;
                workspace.cluster(c.x, c.y, c.z, o, again);
                EXPECT_EQ(again.labels, first.labels);
                EXPECT_EQ(again.probabilities, first.probabilities);
                EXPECT_EQ(again.stability, first.stability);
                std::vector<double> sorted_stability = first.stability;
                std::sort(sorted_stability.begin(), sorted_stability.end());
                for (int shuffle = 0; shuffle < 3; ++shuffle) {
                    std::vector<std::size_t> perm(c.size());
                    std::iota(perm.begin(), perm.end(), std::size_t{0});
                    std::shuffle(perm.begin(), perm.end(), rng);
                    const HdbscanResult p = run(permuted(c, perm), o);
                    std::vector<std::int32_t> back(c.size());
                    std::vector<double> prob(c.size());
                    for (std::size_t i = 0; i < perm.size(); ++i) {
                        back[perm[i]] = p.labels[i];
                        prob[perm[i]] = p.probabilities[i];
                    }
                    EXPECT_TRUE(same_partition(back, first.labels)) << "lattice " << rep;
                    EXPECT_EQ(prob, first.probabilities) << "lattice " << rep;
                    std::vector<double> st = p.stability;
                    std::sort(st.begin(), st.end());
                    EXPECT_EQ(st, sorted_stability) << "lattice " << rep;
                }
            }
        }
    }
    EXPECT_GT(clustered, 60u);
}

// ---------------------------------------------------------------------------------------------
// Known synthetic truth

// Blobs of 200 points (sigma 1 mm) with centres 20 mm apart on a line, plus noise making 20 % of
// all the points, uniform in a 100 mm box. Each blob is one cluster holding > 95 % of its points
// (and little else), and the noise is mostly noise.
void expect_blobs_found(std::size_t blob_count, std::size_t mcs, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<std::array<double, 3>> centres;
    for (std::size_t b = 0; b < blob_count; ++b) {
        centres.push_back({20.0 * static_cast<double>(b) - 10.0 * (blob_count - 1.0), 0, 0});
    }
    const std::size_t per = 200, noise = blob_count * per / 4;
    const Cloud c = blobs(centres, per, 1.0, noise, 50.0, rng);
    const HdbscanResult r = run(c, options(mcs));
    const std::string what = std::to_string(blob_count) + " blobs, mcs " + std::to_string(mcs);
    ASSERT_EQ(r.clusters, blob_count) << what;
    std::set<std::int32_t> used;
    for (std::size_t b = 0; b < blob_count; ++b) {
        std::map<std::int32_t, std::size_t> votes;
        for (std::size_t i = b * per; i < (b + 1) * per; ++i) ++votes[r.labels[i]];
        auto best = std::max_element(votes.begin(), votes.end(),
                                     [](auto& p, auto& q) { return p.second < q.second; });
        EXPECT_GE(best->first, 0) << what;
        EXPECT_GT(best->second, per * 95 / 100) << what << ": blob " << b;
        EXPECT_TRUE(used.insert(best->first).second) << what << ": two blobs in one cluster";
        // The cluster is the blob: at most a few noise points join it.
        EXPECT_LE(count(r.labels, best->first), best->second + noise / 20) << what;
    }
    std::size_t noise_as_noise = 0;
    for (std::size_t i = blob_count * per; i < c.size(); ++i) noise_as_noise += r.labels[i] < 0;
    EXPECT_GT(noise_as_noise, noise * 9 / 10) << what;
    for (std::size_t i = 0; i < c.size(); ++i) {
        EXPECT_GE(r.probabilities[i], 0.0);
        EXPECT_LE(r.probabilities[i], 1.0);
        if (r.labels[i] < 0) {
            EXPECT_EQ(r.probabilities[i], 0.0);
        }
    }
    for (double s : r.stability) EXPECT_GT(s, 0.0);
}

TEST(Hdbscan, FindsWellSeparatedBlobsInNoise) {
    for (std::size_t blobs_n : {2, 3, 5}) {
        for (std::size_t mcs : {10, 20, 50}) expect_blobs_found(blobs_n, mcs, 1000 + blobs_n);
    }
}

// Two blobs 3 sigma apart (centres 3 mm apart, sigma 1 mm), 200 points each, 100 noise points.
// They overlap: the density between them falls only to about 2/3 of the peaks, so points leave
// the union gradually as lambda grows and the two cores separate late, with few points left.
// What this gives (fixed seed; the numbers are what this data gives):
//   min_cluster_size 5: the union of both blobs is one cluster (all 400 points) and a few noise
//     points clump into a second;
//   10 and 15: two clusters, one per blob, but only their dense cores (about 55 + 65, and
//     40 + 33 points) -- the rest is noise;
//   20 and 50: no cluster: the union never splits into two parts of >= m points and the root
//     may not be chosen; with allow_single_cluster one cluster, of just the points still in the
//     root at its end (lambda >= the root's largest; about m of them).
// So HDBSCAN with excess of mass does not merge two blobs into two halves; it finds their cores,
// or one cluster, or none -- the reason PEPT-ML adds an artificial cluster to its samples.
TEST(Hdbscan, TwoBlobsThreeSigmaApart) {
    std::mt19937_64 rng(31);
    const Cloud c = blobs({{-1.5, 0, 0}, {1.5, 0, 0}}, 200, 1.0, 100, 50.0, rng);
    struct Tally {
        std::size_t first = 0, second = 0, noise = 0;  // points from blob 1, blob 2, the noise
    };
    auto tally = [&](const HdbscanResult& r, std::int32_t label) {
        Tally t;
        for (std::size_t i = 0; i < c.size(); ++i) {
            if (r.labels[i] != label) continue;
            (i < 200 ? t.first : i < 400 ? t.second : t.noise) += 1;
        }
        return t;
    };
    // 5: the union, and a clump of noise.
    HdbscanResult r = run(c, options(5));
    ASSERT_EQ(r.clusters, 2u);
    Tally u = tally(r, 0);
    EXPECT_EQ(u.first + u.second, 400u);
    EXPECT_EQ(tally(r, 1).first + tally(r, 1).second, 0u);
    // 10 and 15: one cluster per blob, each nearly pure, holding its blob's core.
    for (std::size_t mcs : {10, 15}) {
        r = run(c, options(mcs));
        ASSERT_EQ(r.clusters, 2u) << mcs;
        Tally a = tally(r, 0), b = tally(r, 1);
        EXPECT_GE(a.first, 30u) << mcs;
        EXPECT_LE(a.second + a.noise, 2u) << mcs;
        EXPECT_GE(b.second, 30u) << mcs;
        EXPECT_LE(b.first + b.noise, 2u) << mcs;
        EXPECT_LT(a.first + b.second, 200u) << mcs;  // cores, not whole blobs
    }
    // 20 and 50: nothing, or with a single cluster allowed, about m points of the middle.
    for (std::size_t mcs : {20, 50}) {
        EXPECT_EQ(run(c, options(mcs)).clusters, 0u) << mcs;
        r = run(c, options(mcs, 0, true));
        ASSERT_EQ(r.clusters, 1u) << mcs;
        Tally one = tally(r, 0);
        EXPECT_EQ(one.noise, 0u);
        EXPECT_GE(one.first + one.second, mcs) << mcs;
        EXPECT_LT(one.first + one.second, 2 * mcs) << mcs;
    }
    // The noise stays noise throughout (but for the clump at 5).
    for (std::size_t mcs : {10, 15, 20, 50}) {
        r = run(c, options(mcs));
        std::size_t kept = 0;
        for (std::size_t i = 400; i < c.size(); ++i) kept += r.labels[i] < 0;
        EXPECT_GE(kept, 98u) << mcs;
    }
}

// Larger cases against the reference: the paths of the core-distance selection that small
// cases do not reach (bands of hundreds of values, the Z order over many points), with the
// benchmark's parameters (min_cluster_size n / 10) and small ones; blobs, noise, a lattice.
TEST(Hdbscan, LargerCasesMatchTheReference) {
    std::mt19937_64 rng(2024);
    for (std::size_t n : {300, 1000}) {
        const std::size_t per = n * 2 / 5;
        Cloud c = blobs({{-10, 0, 0}, {10, 0, 0}}, per, 1.0, n - 2 * per, 50.0, rng);
        for (std::size_t mcs : {std::size_t{5}, n / 10}) {
            for (std::size_t ms : {0, 3}) {
                for (bool one : {false, true}) {
                    const HdbscanOptions o = options(mcs, ms, one);
                    expect_same(run(c, o), reference_hdbscan(c, o).result,
                                "n " + std::to_string(n) + " mcs " + std::to_string(mcs) + " ms " +
                                    std::to_string(ms) + (one ? " single" : ""));
                }
            }
        }
    }
    // A lattice: 3 blocks of 6 x 6 x 6 points 1 mm apart and 200 noise points on a 2 mm grid.
    Cloud lat;
    for (int b = 0; b < 3; ++b) {
        for (int i = 0; i < 216; ++i) lat.add(15 * b + i % 6, (i / 6) % 6, i / 36);
    }
    std::uniform_int_distribution<int> cell(-20, 20);
    for (int i = 0; i < 200; ++i) lat.add(2 * cell(rng), 2 * cell(rng), 2 * cell(rng));
    for (std::size_t mcs : {5, 20, 80}) {
        for (bool one : {false, true}) {
            const HdbscanOptions o = options(mcs, 0, one);
            expect_same(run(lat, o), reference_hdbscan(lat, o).result,
                        "lattice mcs " + std::to_string(mcs) + (one ? " single" : ""));
        }
    }
}

// The k-d tree's path (HdbscanSearch::kd_tree) against the same reference: lattice blocks
// (ties), Gaussian blobs, repeated points, noise.
TEST(Hdbscan, KdTreePathMatchesTheReference) {
    std::mt19937_64 rng(1225);
    Cloud c = blobs({{-10, 30, 0}, {10, 30, 0}}, 400, 1.0, 100, 50.0, rng);
    for (std::size_t i = 0; i < 50; ++i) c.add(c.x[i], c.y[i], c.z[i]);  // repeated points
    for (int b = 0; b < 5; ++b) {
        for (int i = 0; i < 216; ++i) c.add(15 * b + i % 6, (i / 6) % 6, i / 36);
    }
    std::uniform_int_distribution<int> cell(-20, 20);
    while (c.size() < 2000) c.add(2 * cell(rng), 2 * cell(rng), 2 * cell(rng));
    HdbscanOptions o = options(100, 20);
    o.search = HdbscanSearch::kd_tree;
    const HdbscanResult got = run(c, o);
    EXPECT_GE(got.clusters, 2u);
    EXPECT_GT(count(got.labels, -1), 0u);
    expect_same(got, reference_hdbscan(c, o).result, "kd-tree path");
}

// The brute force and the k-d tree give the same result bit for bit (labels, probabilities,
// stabilities), though their spanning trees differ where weights tie: random mixtures, lattices,
// blobs in noise with repeated points, n from 2 to 3000 and min_samples from 1 to n - 1.
TEST(Hdbscan, BothSearchesGiveTheSameResult) {
    std::mt19937_64 rng(2512);
    std::vector<Cloud> clouds;
    for (int rep = 0; rep < 20; ++rep) {
        clouds.push_back(random_mixture(rng));
        clouds.push_back(lattice_case(rng));
    }
    for (std::size_t n : {2, 3, 60, 600, 3000}) {
        const std::size_t per = n * 2 / 5;
        Cloud c = blobs({{-10, 0, 0}, {10, 0, 0}}, per, 1.0, n - 2 * per, 50.0, rng);
        for (std::size_t i = 0; i < n / 20; ++i) c.add(c.x[i], c.y[i], c.z[i]);
        clouds.push_back(c);
    }
    std::size_t split = 0;
    peptkit::locate::HdbscanWorkspace brute, tree;  // each reused, as in a pipeline
    for (const Cloud& c : clouds) {
        const std::size_t n = c.size();
        for (std::size_t ms : {std::size_t{1}, std::size_t{4}, n / 13, n}) {
            for (bool one : {false, true}) {
                HdbscanOptions o = options(std::max<std::size_t>(2, n / 10), ms, one);
                HdbscanResult a, b;
                o.search = HdbscanSearch::brute_force;
                brute.cluster(c.x, c.y, c.z, o, a);
                o.search = HdbscanSearch::kd_tree;
                tree.cluster(c.x, c.y, c.z, o, b);
                const std::string what =
                    "n " + std::to_string(n) + " ms " + std::to_string(ms) + (one ? " single" : "");
                EXPECT_EQ(a.labels, b.labels) << what;
                EXPECT_EQ(a.probabilities, b.probabilities) << what;
                EXPECT_EQ(a.stability, b.stability) << what;
                EXPECT_EQ(a.clusters, b.clusters) << what;
                split += a.clusters >= 2;
            }
        }
        if (HasFailure()) break;
    }
    EXPECT_GT(split, 20u);
}

// ---------------------------------------------------------------------------------------------
// Hand-checkable cases

TEST(Hdbscan, FewerThanTwoPointsAreNoise) {
    for (bool one : {false, true}) {
        Cloud c;
        HdbscanResult r = run(c, options(2, 0, one));
        EXPECT_TRUE(r.labels.empty());
        EXPECT_EQ(r.clusters, 0u);
        c.add(1, 2, 3);
        r = run(c, options(2, 0, one));
        EXPECT_EQ(r.labels, std::vector<std::int32_t>{-1});
        EXPECT_EQ(r.probabilities, std::vector<double>{0.0});
        EXPECT_EQ(r.clusters, 0u);
        EXPECT_TRUE(r.stability.empty());
    }
}

// The 8 corners of a unit cube with min_samples 3: every core distance is 1 (three neighbours at
// 1), every edge of the cube has mutual reachability 1, so all 8 points join at one level,
// lambda 1, and leave the root together. No split: without allow_single_cluster nothing is a
// cluster; with it the root is one cluster of all 8, stability (1 - 0) * 8 = 8, probability 1.
TEST(Hdbscan, OneTightBlobIsNoiseUnlessASingleClusterIsAllowed) {
    Cloud c;
    add_cube(c, 0, 0, 0);
    HdbscanResult r = run(c, options(4, 3, false));
    EXPECT_EQ(r.clusters, 0u);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(8, -1));
    EXPECT_EQ(r.probabilities, std::vector<double>(8, 0.0));
    r = run(c, options(4, 3, true));
    EXPECT_EQ(r.clusters, 1u);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(8, 0));
    EXPECT_EQ(r.probabilities, std::vector<double>(8, 1.0));
    EXPECT_EQ(r.stability, std::vector<double>{8.0});
}

// The cube and one point far away at (101, 0.5, 0.5): its core distance is the distance to the
// cube's face x = 1, sqrt(10000.5), so it leaves the root at lambda 1 / sqrt(10000.5) while the
// cube goes on and ends at lambda 1. A single cluster keeps only the points with lambda >= the
// root's largest, 1: the cube, not the outlier. stability = 1 / sqrt(10000.5) + 8.
TEST(Hdbscan, SingleClusterLeavesOutThePointsThatFellOutEarly) {
    Cloud c;
    add_cube(c, 0, 0, 0);
    c.add(101, 0.5, 0.5);
    HdbscanResult r = run(c, options(4, 3, false));
    EXPECT_EQ(r.clusters, 0u);
    EXPECT_EQ(count(r.labels, -1), 9u);
    r = run(c, options(4, 3, true));
    ASSERT_EQ(r.clusters, 1u);
    std::vector<std::int32_t> want(8, 0);
    want.push_back(-1);
    EXPECT_EQ(r.labels, want);
    EXPECT_DOUBLE_EQ(r.stability[0], 8.0 + 1.0 / std::sqrt(10000.5));
    EXPECT_EQ(r.probabilities[8], 0.0);
}

// Two unit cubes 49 mm apart (nearest corners): both are clusters born at lambda 1/49 and ending
// at 1, stability (1 - 1/49) * 8 each. The cluster holding the smaller point index is label 0.
TEST(Hdbscan, TwoCubesAreTwoClustersNumberedBySmallestPoint) {
    for (bool one : {false, true}) {
        Cloud c;
        add_cube(c, 50, 0, 0);  // points 0 .. 7
        add_cube(c, 0, 0, 0);   // points 8 .. 15
        const HdbscanResult r = run(c, options(4, 3, one));
        ASSERT_EQ(r.clusters, 2u);
        std::vector<std::int32_t> want(8, 0);
        want.resize(16, 1);
        EXPECT_EQ(r.labels, want);
        EXPECT_DOUBLE_EQ(r.stability[0], (1.0 - 1.0 / 49.0) * 8.0);
        EXPECT_DOUBLE_EQ(r.stability[1], (1.0 - 1.0 / 49.0) * 8.0);
        EXPECT_EQ(r.probabilities, std::vector<double>(16, 1.0));
    }
}

// Excess of mass with a tie: two unit cubes 2 mm apart (mutual reachability 2 between them, so
// they split from the root at lambda 1/2 and end at 1). As a single cluster the root has
// stability 1/2 * 16 = 8, and the children (1 - 1/2) * 8 = 4 each, summing to 8 exactly: a tie
// keeps the parent, so allow_single_cluster gives one cluster of all 16 (every point left at
// lambda 1 >= the root's largest, 1/2). Without it the root may not be chosen: two clusters.
TEST(Hdbscan, ExcessOfMassTieKeepsTheParent) {
    Cloud c;
    add_cube(c, 0, 0, 0);
    add_cube(c, 3, 0, 0);
    HdbscanResult r = run(c, options(4, 3, true));
    ASSERT_EQ(r.clusters, 1u);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(16, 0));
    EXPECT_EQ(r.stability, std::vector<double>{8.0});
    r = run(c, options(4, 3, false));
    ASSERT_EQ(r.clusters, 2u);
    EXPECT_EQ(r.stability, (std::vector<double>{4.0, 4.0}));
}

// Probability of a point that leaves its cluster before the end: cube B (points 0-7) at x = 50,
// cube A (8-15) at the origin, and P = (-1, 0, 0) (point 16). With k = 3, core(P) = sqrt 2 (its
// neighbours are at 1, sqrt 2, sqrt 2), so P joins A at mutual reachability sqrt 2, below the
// cube's level 1. The clusters are born at lambda 1/49; A's cluster loses P at 1/sqrt 2 and ends
// at 1: P's probability is (1/sqrt 2) / 1, the corners' 1; stability(A) = (1/sqrt 2 - 1/49) * 1 +
// (1 - 1/49) * 8. Label 0 is B's (it holds point 0).
TEST(Hdbscan, ProbabilityOfAPointThatLeavesEarly) {
    Cloud c;
    add_cube(c, 50, 0, 0);
    add_cube(c, 0, 0, 0);
    c.add(-1, 0, 0);
    const HdbscanResult r = run(c, options(4, 3));
    ASSERT_EQ(r.clusters, 2u);
    std::vector<std::int32_t> want(8, 0);
    want.resize(17, 1);
    EXPECT_EQ(r.labels, want);
    for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(r.probabilities[i], 1.0);
    EXPECT_DOUBLE_EQ(r.probabilities[16], 1.0 / std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(r.stability[0], (1.0 - 1.0 / 49.0) * 8.0);
    EXPECT_DOUBLE_EQ(r.stability[1],
                     (1.0 / std::sqrt(2.0) - 1.0 / 49.0) + (1.0 - 1.0 / 49.0) * 8.0);
}

// min_samples = 0 means min_cluster_size, capped at n - 1. Points at 0, 1 and 3 on a line with
// min_cluster_size 5: k = 2, so the core distances are 3, 2 and 3 and every mutual reachability
// is 3: one level, lambda 1/3, stability 3 * 1/3 = 1 as a single cluster. (With k = 1 the points
// 0 and 1 would join first at 1 and the stability would be 3/2.)
TEST(Hdbscan, MinSamplesDefaultsToMinClusterSizeCappedAtNMinusOne) {
    Cloud c;
    c.add(0, 0, 0);
    c.add(1, 0, 0);
    c.add(3, 0, 0);
    HdbscanResult r = run(c, options(5, 0, true));
    ASSERT_EQ(r.clusters, 1u);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(3, 0));
    EXPECT_DOUBLE_EQ(r.stability[0], 1.0);
    r = run(c, options(5, 1, true));
    ASSERT_EQ(r.clusters, 1u);
    EXPECT_DOUBLE_EQ(r.stability[0], 1.5);
    EXPECT_EQ(run(c, options(5, 0, false)).clusters, 0u);
}

// Duplicates. Identical points are at distance 0; with at least k copies besides itself a point
// has core distance 0, the copies join at level 0, lambda = +infinity, and a cluster holding them
// has stability +infinity (births are finite, so never infinity - infinity). No NaN anywhere.
TEST(Hdbscan, DuplicatePoints) {
    // All identical: one level at 0; a single cluster of all, stability +inf, probability 1.
    Cloud same;
    for (int i = 0; i < 6; ++i) same.add(2, 2, 2);
    HdbscanResult r = run(same, options(3));
    EXPECT_EQ(r.clusters, 0u);
    EXPECT_EQ(count(r.labels, -1), 6u);
    r = run(same, options(3, 0, true));
    ASSERT_EQ(r.clusters, 1u);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(6, 0));
    EXPECT_EQ(r.probabilities, std::vector<double>(6, 1.0));
    EXPECT_EQ(r.stability[0], infinity);

    // Two stacks of 10 copies: two clusters of infinite stability, also with a single cluster
    // allowed (the children's inf beats the root's finite stability).
    Cloud two;
    for (int i = 0; i < 10; ++i) two.add(0, 0, 0);
    for (int i = 0; i < 10; ++i) two.add(5, 0, 0);
    for (bool one : {false, true}) {
        r = run(two, options(5, 0, one));
        ASSERT_EQ(r.clusters, 2u);
        std::vector<std::int32_t> want(10, 0);
        want.resize(20, 1);
        EXPECT_EQ(r.labels, want);
        EXPECT_EQ(r.stability, (std::vector<double>{infinity, infinity}));
        EXPECT_EQ(r.probabilities, std::vector<double>(20, 1.0));
    }

    // Blobs with copies inside: 3 copies (fewer than k: finite core distances) in one blob,
    // 6 copies (core distance 0) in the other. As the reference; the cluster holding the six
    // copies has death +inf, so its other points get probability min(lambda, inf) / inf = 0
    // (the `hdbscan` package's formula) and the copies 1.
    std::mt19937_64 rng(5);
    Cloud mix = blobs({{-10, 0, 0}, {10, 0, 0}}, 30, 1.0, 5, 20.0, rng);
    for (int i = 0; i < 3; ++i) mix.add(mix.x[0], mix.y[0], mix.z[0]);
    for (int i = 0; i < 6; ++i) mix.add(mix.x[30], mix.y[30], mix.z[30]);
    for (bool one : {false, true}) {
        const HdbscanOptions o = options(5, 5, one);
        r = run(mix, o);
        expect_same(r, reference_hdbscan(mix, o).result, "duplicates in blobs");
        ASSERT_EQ(r.clusters, 2u);
        for (double p : r.probabilities) EXPECT_FALSE(std::isnan(p));
        EXPECT_TRUE(std::isfinite(r.stability[r.labels[0]]));
        EXPECT_EQ(r.stability[r.labels[30]], infinity);
        for (std::size_t i = mix.size() - 6; i < mix.size(); ++i) {
            EXPECT_EQ(r.labels[i], r.labels[30]);
            EXPECT_EQ(r.probabilities[i], 1.0);
        }
        EXPECT_EQ(r.probabilities[31], 0.0);
    }

    // Two identical points: k = 1, core distance 0; they join at lambda inf and leave together.
    Cloud pair;
    pair.add(1, 1, 1);
    pair.add(1, 1, 1);
    EXPECT_EQ(run(pair, options(2)).clusters, 0u);
    r = run(pair, options(2, 0, true));
    EXPECT_EQ(r.labels, (std::vector<std::int32_t>{0, 0}));
    EXPECT_EQ(r.stability, std::vector<double>{infinity});
}

// A workspace reused across calls of different sizes gives what a fresh one gives; a moved
// workspace still works.
TEST(Hdbscan, WorkspaceReuse) {
    std::mt19937_64 rng(8);
    peptkit::locate::HdbscanWorkspace ws;
    for (int rep = 0; rep < 10; ++rep) {
        const Cloud c = rep % 3 == 0 ? blobs({{0, 0, 0}, {8, 0, 0}}, 40 + rep, 1.0, 10, 20.0, rng)
                                     : random_mixture(rng);
        const HdbscanOptions o = options(5, 0, rep % 2 == 0);
        HdbscanResult a;
        ws.cluster(c.x, c.y, c.z, o, a);
        const HdbscanResult b = run(c, o);
        EXPECT_EQ(a.labels, b.labels);
        EXPECT_EQ(a.probabilities, b.probabilities);
        EXPECT_EQ(a.stability, b.stability);
    }
    peptkit::locate::HdbscanWorkspace moved = std::move(ws);
    Cloud cube;
    add_cube(cube, 0, 0, 0);
    HdbscanResult r;
    moved.cluster(cube.x, cube.y, cube.z, options(4, 3, true), r);
    EXPECT_EQ(r.labels, std::vector<std::int32_t>(8, 0));
}

// ---------------------------------------------------------------------------------------------
// Bad input

TEST(Hdbscan, ValidateRejectsTooSmallClusters) {
    for (std::size_t bad : {0, 1}) {
        try {
            options(bad).validate();
            ADD_FAILURE() << "min_cluster_size " << bad << " accepted";
        } catch (const peptkit::core::ParameterError& e) {
            EXPECT_NE(std::string(e.what()).find("min_cluster_size must be at least 2 (got " +
                                                 std::to_string(bad) + ")"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_NO_THROW(options(2).validate());
    EXPECT_NO_THROW(options(2, 1000).validate());
    Cloud cube;
    add_cube(cube, 0, 0, 0);
    EXPECT_THROW(run(cube, options(1)), peptkit::core::ParameterError);
}

TEST(Hdbscan, RejectsUnequalArraysAndNonFiniteCoordinates) {
    Cloud c;
    add_cube(c, 0, 0, 0);
    Cloud shorter = c;
    shorter.z.pop_back();
    EXPECT_THROW(run(shorter, options(2)), peptkit::core::ParameterError);
    for (double bad : {std::nan(""), infinity, -infinity}) {
        Cloud b = c;
        b.y[5] = bad;
        try {
            run(b, options(2));
            ADD_FAILURE() << "accepted " << bad;
        } catch (const peptkit::core::ParameterError& e) {
            EXPECT_NE(std::string(e.what()).find("point 5"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
