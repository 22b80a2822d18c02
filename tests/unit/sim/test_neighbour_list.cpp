// The DEM's neighbour list (neighbour_list.hpp) against an O(N^2) search over all pairs, on
// random bidisperse clouds, open and periodic along z (periods of many cells, of three, and of
// fewer, where one cell spans the period); the contact histories carried across a rebuild; the
// skin/2 rebuild criterion, across the periodic seam too; the transposed rows; the same list on
// one and two threads; checkpoint round trips; empty and one-particle lists; bad arguments.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/neighbour_list.hpp"

namespace {

using peptkit::sim::NeighbourList;
using Pair = std::pair<std::uint32_t, std::uint32_t>;

struct Cloud {
    Eigen::Matrix3Xd position;
    Eigen::VectorXd radius;
};

// n spheres of radius 1 mm or 1.5 mm (half each, at random) at uniform positions in the box
// [0, lx] x [0, ly] x [0, lz] (m); overlaps are allowed, so some pairs are in contact.
Cloud random_cloud(std::size_t n, double lx, double ly, double lz, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Cloud c;
    c.position.resize(3, static_cast<Eigen::Index>(n));
    c.radius.resize(static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < c.radius.size(); ++i) {
        c.position.col(i) << lx * u(rng), ly * u(rng), lz * u(rng);
        c.radius(i) = u(rng) < 0.5 ? 1.0e-3 : 1.5e-3;
    }
    return c;
}

// Every pair i < j closer than r_i + r_j + skin, z by the minimum image when period > 0.
std::vector<Pair> all_pairs(const Cloud& c, double skin, double period) {
    std::vector<Pair> out;
    const Eigen::Index n = c.radius.size();
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = i + 1; j < n; ++j) {
            Eigen::Vector3d d = c.position.col(j) - c.position.col(i);
            if (period > 0.0) d.z() -= period * std::round(d.z() / period);
            const double cut = c.radius(i) + c.radius(j) + skin;
            if (d.squaredNorm() < cut * cut) {
                out.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
            }
        }
    }
    return out;
}

// The list's pairs in storage order (row by row, as stored within a row).
std::vector<Pair> listed(const NeighbourList& list) {
    std::vector<Pair> out;
    const auto offset = list.offset();
    const auto partner = list.partner();
    EXPECT_EQ(offset.size(), list.particles() + 1);
    for (std::size_t i = 0; i + 1 < offset.size(); ++i) {
        for (std::uint32_t e = offset[i]; e < offset[i + 1]; ++e) {
            out.emplace_back(static_cast<std::uint32_t>(i), partner[e]);
        }
    }
    return out;
}

// The transposed rows hold each entry once, under its partner, in increasing order.
void expect_transposed_consistent(const NeighbourList& list) {
    const auto partner = list.partner();
    const auto rev_offset = list.rev_offset();
    const auto rev_entry = list.rev_entry();
    ASSERT_EQ(rev_offset.size(), list.particles() + 1);
    ASSERT_EQ(rev_entry.size(), list.pairs());
    EXPECT_EQ(rev_offset[0], 0u);
    EXPECT_EQ(rev_offset.back(), list.pairs());
    std::vector<int> seen(list.pairs(), 0);
    for (std::size_t j = 0; j + 1 < rev_offset.size(); ++j) {
        ASSERT_LE(rev_offset[j], rev_offset[j + 1]);
        for (std::uint32_t k = rev_offset[j]; k < rev_offset[j + 1]; ++k) {
            const std::uint32_t e = rev_entry[k];
            ASSERT_LT(e, list.pairs());
            EXPECT_EQ(partner[e], j);
            if (k > rev_offset[j]) {
                EXPECT_LT(rev_entry[k - 1], e);
            }
            ++seen[e];
        }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
}

constexpr double skin = 0.4e-3;       // m
constexpr double side = 3.4e-3;       // 2 r_max + skin: the smallest cell side, m
constexpr double period_big = 30e-3;  // m, 8 cells along z

TEST(NeighbourList, MatchesAllPairsOnAnOpenCloud) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        const Cloud c = random_cloud(2500, 40e-3, 30e-3, 25e-3, seed);
        NeighbourList list(skin);
        list.build(c.position, c.radius, 0.0);
        const auto expected = all_pairs(c, skin, 0.0);
        ASSERT_GT(expected.size(), 1000u);  // a dense enough cloud to test anything
        EXPECT_EQ(listed(list), expected) << "seed " << seed;
        EXPECT_EQ(list.pairs(), expected.size());
        EXPECT_EQ(list.particles(), 2500u);
        EXPECT_EQ(list.builds(), 1u);
        expect_transposed_consistent(list);
    }
}

TEST(NeighbourList, MatchesAllPairsWhenPeriodicAlongZ) {
    Cloud c = random_cloud(2500, 40e-3, 30e-3, period_big, 7);
    // A pair across the seam: 0.5 mm and period - 0.5 mm apart by 1 mm through the seam.
    c.position.col(0) << 10e-3, 10e-3, 0.5e-3;
    c.position.col(1) << 10e-3, 10e-3, period_big - 0.5e-3;
    NeighbourList list(skin);
    list.build(c.position, c.radius, period_big);
    const auto expected = all_pairs(c, skin, period_big);
    ASSERT_TRUE(std::binary_search(expected.begin(), expected.end(), Pair{0, 1}));
    // The periodic list has more pairs than the open one: the seam matters.
    ASSERT_GT(expected.size(), all_pairs(c, skin, 0.0).size());
    EXPECT_EQ(listed(list), expected);
    EXPECT_EQ(list.period(), period_big);
    expect_transposed_consistent(list);
}

TEST(NeighbourList, MatchesAllPairsWithFewCellsAlongThePeriod) {
    // Periods of 3, 2.5, 1.5 and 1.2 smallest cell sides: three wrapping cells, then one cell
    // spanning the period (every z separation by the minimum image).
    for (const double cells : {3.01, 2.5, 1.5, 1.2}) {
        const double period = cells * side;
        const Cloud c = random_cloud(1500, 60e-3, 50e-3, period, 11);
        NeighbourList list(skin);
        list.build(c.position, c.radius, period);
        const auto expected = all_pairs(c, skin, period);
        ASSERT_GT(expected.size(), all_pairs(c, skin, 0.0).size()) << cells;
        EXPECT_EQ(listed(list), expected) << cells << " cells";
        expect_transposed_consistent(list);
    }
}

TEST(NeighbourList, MatchesAllPairsForASparseSpreadOutCloud) {
    // A tight cluster and two far strays: the grid over the bounding box would have ~10^15
    // cells of the cut-off's size; they are enlarged instead, and the list stays exact.
    Cloud c = random_cloud(400, 10e-3, 10e-3, 10e-3, 5);
    c.position.col(0) << 1000.0, -500.0, 200.0;
    c.position.col(1) << -1000.0, 500.0, -200.0;
    NeighbourList list(skin);
    list.build(c.position, c.radius, 0.0);
    const auto expected = all_pairs(c, skin, 0.0);
    ASSERT_GT(expected.size(), 100u);
    EXPECT_EQ(listed(list), expected);
}

// A state per entry, as an engine keeps them: carried from the old entries by carried_from().
using States = std::vector<Eigen::Vector3d>;
States carry(const NeighbourList& list, const States& old) {
    States next(list.pairs(), Eigen::Vector3d::Zero());
    for (std::size_t e = 0; e < list.pairs(); ++e) {
        const std::uint32_t from = list.carried_from()[e];
        if (from != NeighbourList::no_entry) next[e] = old.at(from);
    }
    return next;
}

TEST(NeighbourList, HistoryOfKeptPairsSurvivesARebuild) {
    const double period = 20e-3;
    Cloud c = random_cloud(2000, 30e-3, 25e-3, period, 21);
    NeighbourList list(skin);
    list.build(c.position, c.radius, period);
    // Mark every contact with its pair: xi = (i, j, 1).
    const auto before = listed(list);
    States state(before.size());
    for (std::size_t e = 0; e < before.size(); ++e) {
        state[e] = {double(before[e].first), double(before[e].second), 1.0};
    }
    // Move each particle by up to 0.6 skin per axis, enough to make and break pairs, wrapping z.
    std::mt19937_64 rng(22);
    std::uniform_real_distribution<double> u(-0.6 * skin, 0.6 * skin);
    for (Eigen::Index i = 0; i < c.radius.size(); ++i) {
        for (int a = 0; a < 3; ++a) c.position(a, i) += u(rng);
        c.position(2, i) -= period * std::floor(c.position(2, i) / period);
    }
    list.build(c.position, c.radius, period);
    const auto after = listed(list);
    EXPECT_EQ(after, all_pairs(c, skin, period));  // dropped pairs are gone, new ones listed
    state = carry(list, state);
    std::size_t kept = 0, fresh = 0;
    for (std::size_t e = 0; e < after.size(); ++e) {
        const Eigen::Vector3d xi = state[e];
        if (std::binary_search(before.begin(), before.end(), after[e])) {
            ++kept;
            EXPECT_EQ(xi, Eigen::Vector3d(after[e].first, after[e].second, 1.0));
        } else {
            ++fresh;
            EXPECT_EQ(xi, Eigen::Vector3d::Zero());
        }
    }
    const std::size_t dropped = before.size() - kept;
    EXPECT_GT(kept, 100u);
    EXPECT_GT(fresh, 10u);
    EXPECT_GT(dropped, 10u);
    EXPECT_EQ(list.builds(), 2u);
}

TEST(NeighbourList, HistoryIsKeptWhenParticlesAreAppended) {
    Cloud c = random_cloud(800, 20e-3, 20e-3, 20e-3, 31);
    NeighbourList list(skin);
    list.build(c.position, c.radius, 0.0);
    const States state(list.pairs(), Eigen::Vector3d(1.0, 2.0, 3.0));
    const auto before = listed(list);
    const Cloud more = random_cloud(900, 20e-3, 20e-3, 20e-3, 31);  // the same 800, then 100
    ASSERT_EQ(more.position.leftCols(800), c.position);
    list.build(more.position, more.radius, 0.0);
    const auto after = listed(list);
    ASSERT_EQ(after, all_pairs(more, skin, 0.0));
    const States next = carry(list, state);
    std::size_t fresh = 0;
    for (std::size_t e = 0; e < after.size(); ++e) {
        const bool old = std::binary_search(before.begin(), before.end(), after[e]);
        fresh += old ? 0 : 1;
        EXPECT_EQ(next[e], old ? Eigen::Vector3d(1.0, 2.0, 3.0) : Eigen::Vector3d::Zero());
    }
    EXPECT_GT(fresh, 10u);
}

TEST(NeighbourList, RebuildIsNeededOnceAParticleMovedHalfTheSkin) {
    Cloud c = random_cloud(300, 20e-3, 20e-3, 20e-3, 41);
    NeighbourList list(skin);
    EXPECT_TRUE(list.needs_rebuild(c.position));  // before any build
    list.build(c.position, c.radius, 0.0);
    EXPECT_FALSE(list.needs_rebuild(c.position));
    Eigen::Matrix3Xd moved = c.position;
    const Eigen::Vector3d direction = Eigen::Vector3d(1.0, -2.0, 2.0) / 3.0;
    moved.col(17) += 0.49 * skin * direction;
    EXPECT_FALSE(list.needs_rebuild(moved));
    moved.col(17) = c.position.col(17) + 0.51 * skin * direction;
    EXPECT_TRUE(list.needs_rebuild(moved));
    // A different number of particles always asks for a rebuild.
    EXPECT_TRUE(list.needs_rebuild(c.position.leftCols(299)));
}

TEST(NeighbourList, RebuildCriterionUsesTheMinimumImageAcrossTheSeam) {
    const double period = 20e-3;
    Cloud c = random_cloud(200, 20e-3, 20e-3, period, 43);
    c.position(2, 5) = period - 0.1 * skin;
    NeighbourList list(skin);
    list.build(c.position, c.radius, period);
    Eigen::Matrix3Xd moved = c.position;
    moved(2, 5) = 0.3 * skin;  // wrapped: it moved 0.4 skin through the seam, not the period
    EXPECT_FALSE(list.needs_rebuild(moved));
    moved(2, 5) = 0.45 * skin;  // 0.55 skin through the seam
    EXPECT_TRUE(list.needs_rebuild(moved));
    // The same jump on an open list is a move of nearly the period.
    NeighbourList open(skin);
    open.build(c.position, c.radius, 0.0);
    moved(2, 5) = 0.3 * skin;
    EXPECT_TRUE(open.needs_rebuild(moved));
}

TEST(NeighbourList, SameListOnOneAndTwoThreads) {
    const double period = 25e-3;
    Cloud c = random_cloud(6000, 50e-3, 40e-3, period, 51);  // 12 blocks of rows
    const int threads = omp_get_max_threads();
    auto run = [&](int t) {
        omp_set_num_threads(t);
        NeighbourList list(skin);
        list.build(c.position, c.radius, period);
        Cloud moved = c;
        moved.position.array() += 0.3 * skin;  // a uniform shift: pairs at the boundary change
        list.build(moved.position, moved.radius, period);
        return list;
    };
    const NeighbourList one = run(1);
    const NeighbourList two = run(2);
    omp_set_num_threads(threads);
    ASSERT_GT(one.pairs(), 1000u);
    EXPECT_TRUE(std::ranges::equal(one.offset(), two.offset()));
    EXPECT_TRUE(std::ranges::equal(one.partner(), two.partner()));
    EXPECT_TRUE(std::ranges::equal(one.rev_offset(), two.rev_offset()));
    EXPECT_TRUE(std::ranges::equal(one.rev_entry(), two.rev_entry()));
    EXPECT_TRUE(std::ranges::equal(one.carried_from(), two.carried_from()));
}

TEST(NeighbourList, EmptyAndSingleParticle) {
    NeighbourList list(skin);
    EXPECT_EQ(list.particles(), 0u);
    EXPECT_EQ(list.offset().size(), 1u);
    list.build(Eigen::Matrix3Xd(3, 0), Eigen::VectorXd(0), 0.0);
    EXPECT_EQ(list.particles(), 0u);
    EXPECT_EQ(list.pairs(), 0u);
    EXPECT_EQ(list.offset().size(), 1u);
    EXPECT_EQ(list.rev_offset().size(), 1u);
    EXPECT_FALSE(list.needs_rebuild(Eigen::Matrix3Xd(3, 0)));
    list.build(Eigen::Matrix3Xd(3, 0), Eigen::VectorXd(0), 5e-3);  // periodic and empty

    Eigen::Matrix3Xd one(3, 1);
    one << 0.1, -0.2, 0.3;
    list.build(one, Eigen::VectorXd::Constant(1, 1e-3), 0.0);
    EXPECT_EQ(list.particles(), 1u);
    EXPECT_EQ(list.pairs(), 0u);
    EXPECT_TRUE(std::ranges::equal(list.offset(), std::vector<std::uint32_t>{0, 0}));
    EXPECT_TRUE(std::ranges::equal(list.rev_offset(), std::vector<std::uint32_t>{0, 0}));
    EXPECT_FALSE(list.needs_rebuild(one));
    // Two coincident particles are a pair (distance 0).
    Eigen::Matrix3Xd two(3, 2);
    two << 0.1, 0.1, -0.2, -0.2, 0.3, 0.3;
    list.build(two, Eigen::VectorXd::Constant(2, 1e-3), 0.0);
    EXPECT_EQ(listed(list), (std::vector<Pair>{{0, 1}}));
}

TEST(NeighbourList, RestoredListBehavesAsTheOriginal) {
    const double period = 20e-3;
    Cloud c = random_cloud(1500, 30e-3, 25e-3, period, 61);
    NeighbourList a(skin);
    a.build(c.position, c.radius, period);
    States state(a.pairs());
    for (std::size_t e = 0; e < a.pairs(); ++e) state[e] = {double(e), 0.5, -1.0};

    NeighbourList b(skin);
    b.restore({a.offset().begin(), a.offset().end()}, {a.partner().begin(), a.partner().end()},
              a.reference_position(), a.period(), a.builds());
    EXPECT_EQ(listed(b), listed(a));
    EXPECT_TRUE(std::ranges::equal(b.rev_offset(), a.rev_offset()));
    EXPECT_TRUE(std::ranges::equal(b.rev_entry(), a.rev_entry()));
    EXPECT_EQ(b.builds(), a.builds());
    EXPECT_EQ(b.period(), period);
    Eigen::Matrix3Xd moved = c.position;
    moved.col(3).x() += 0.45 * skin;
    EXPECT_FALSE(b.needs_rebuild(moved));
    moved.col(3).x() += 0.1 * skin;
    EXPECT_TRUE(b.needs_rebuild(moved));
    // Rebuilt at new positions, both carry the same states over.
    moved.array() += 0.5 * skin;
    moved.row(2) =
        moved.row(2).unaryExpr([&](double z) { return z - period * std::floor(z / period); });
    a.build(moved, c.radius, period);
    b.build(moved, c.radius, period);
    ASSERT_EQ(listed(b), listed(a));
    EXPECT_TRUE(std::ranges::equal(b.carried_from(), a.carried_from()));
    const States carried = carry(a, state);
    EXPECT_GT(std::ranges::count_if(carried, [](const auto& x) { return x.y() == 0.5; }), 100);
}

TEST(NeighbourList, RestoreRejectsWhatIsNotAList) {
    const Eigen::Matrix3Xd ref = Eigen::Matrix3Xd::Zero(3, 3);
    NeighbourList list(skin);
    using Rows = std::vector<std::uint32_t>;
    EXPECT_NO_THROW(list.restore(Rows{0, 2, 3, 3}, Rows{1, 2, 2}, ref, 0.0, 1));
    EXPECT_THROW(list.restore(Rows{0, 2, 3}, Rows{1, 2, 2}, ref, 0.0, 1),
                 peptkit::core::ParameterError);  // N + 1 offsets
    EXPECT_THROW(list.restore(Rows{0, 2, 3, 3}, Rows{2, 1, 2}, ref, 0.0, 1),
                 peptkit::core::ParameterError);  // unsorted row
    EXPECT_THROW(list.restore(Rows{0, 1, 3, 3}, Rows{1, 0, 2}, ref, 0.0, 1),
                 peptkit::core::ParameterError);  // partner j < i
    EXPECT_THROW(list.restore(Rows{0, 2, 3, 3}, Rows{1, 3, 2}, ref, 0.0, 1),
                 peptkit::core::ParameterError);  // partner out of range
    EXPECT_THROW(list.restore(Rows{0, 2, 1, 3}, Rows{1, 2, 2}, ref, 0.0, 1),
                 peptkit::core::ParameterError);  // decreasing offsets
    EXPECT_THROW(list.restore(Rows{0, 2, 3, 3}, Rows{1, 2, 2}, ref, -1.0, 1),
                 peptkit::core::ParameterError);  // negative period
}

TEST(NeighbourList, RejectsBadArguments) {
    EXPECT_THROW(NeighbourList(0.0), peptkit::core::ParameterError);
    EXPECT_THROW(NeighbourList(-1e-3), peptkit::core::ParameterError);
    EXPECT_THROW(NeighbourList(std::nan("")), peptkit::core::ParameterError);
    NeighbourList list(skin);
    Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 4);
    const Eigen::VectorXd r = Eigen::VectorXd::Constant(4, 1e-3);
    EXPECT_THROW(list.build(x, r.head(3), 0.0), peptkit::core::ParameterError);
    EXPECT_THROW(list.build(x, r, -1.0), peptkit::core::ParameterError);
    EXPECT_THROW(list.build(x, -r, 0.0), peptkit::core::ParameterError);
    x(1, 2) = std::nan("");
    EXPECT_THROW(list.build(x, r, 0.0), peptkit::core::ParameterError);
    EXPECT_EQ(list.builds(), 0u);  // nothing half built
}

}  // namespace
