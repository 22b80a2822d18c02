// The split of the engine's loops among threads (sim/src/work_split.hpp): contiguous ranges that
// cover every particle once, each thread's share of the cost within one particle's cost of an
// equal share, against a brute-force sum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "work_split.hpp"

namespace {

using peptkit::sim::WorkSplit;

void check_split(const std::vector<double>& cost, int threads) {
    WorkSplit split;
    const auto n = static_cast<std::ptrdiff_t>(cost.size());
    split.plan(n, threads, [&](std::ptrdiff_t i) { return cost[static_cast<std::size_t>(i)]; });
    ASSERT_EQ(split.threads(), threads);
    double total = 0.0, largest = 0.0;
    for (const double c : cost) {
        total += c;
        largest = std::max(largest, c);
    }
    std::ptrdiff_t next = 0;
    for (int t = 0; t < threads; ++t) {
        const auto [first, last] = split.range(t);
        EXPECT_EQ(first, next) << "thread " << t;
        EXPECT_LE(first, last) << "thread " << t;
        double share = 0.0;
        for (std::ptrdiff_t i = first; i < last; ++i) share += cost[static_cast<std::size_t>(i)];
        EXPECT_LE(std::abs(share - total / threads), largest * (1 + 1e-12) + 1e-12)
            << "thread " << t << " of " << threads;
        next = last;
    }
    EXPECT_EQ(next, n);
}

TEST(WorkSplit, EqualCostsGiveEqualCounts) {
    check_split(std::vector<double>(1000, 1.0), 2);
    WorkSplit split;
    split.plan(1000, 4, [](std::ptrdiff_t) { return 1.0; });
    for (int t = 0; t < 4; ++t) EXPECT_EQ(split.range(t).second - split.range(t).first, 250);
}

TEST(WorkSplit, ADenseBedBottomIsSplitByWorkNotCount) {
    // The first third of the particles cost ten times the rest (the bottom of a settled bed):
    // the first thread gets fewer particles, the same work.
    std::vector<double> cost(3000, 1.0);
    std::fill(cost.begin(), cost.begin() + 1000, 10.0);
    check_split(cost, 2);
    WorkSplit split;
    split.plan(3000, 2, [&](std::ptrdiff_t i) { return cost[static_cast<std::size_t>(i)]; });
    EXPECT_EQ(split.range(0).second, 600);  // 6,000 of 12,000 = 600 particles of cost 10
}

TEST(WorkSplit, RandomCostsAnyThreadCount) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 40.0);
    for (int threads = 1; threads <= 9; ++threads) {
        std::vector<double> cost(static_cast<std::size_t>(100 + 37 * threads));
        for (double& c : cost) c = u(rng);
        check_split(cost, threads);
    }
}

TEST(WorkSplit, FewerParticlesThanThreadsAndNoWork) {
    check_split({5.0, 1.0}, 4);
    check_split({}, 3);
    check_split(std::vector<double>(10, 0.0), 2);
}

}  // namespace
