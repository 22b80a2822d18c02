// The DEM's seeded random streams (streams.hpp, through core's Rng): each term's stream is the
// same for the same seed and chunk (reproducible), differs between terms, seeds and chunks
// (independent: no common draws, means and correlations as of independent uniform numbers
// within five standard errors), and the terms' numbers are distinct.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "peptkit/core/random.hpp"
#include "peptkit/sim/streams.hpp"

using namespace peptkit::sim;

namespace {

constexpr Stream streams[] = {Stream::sites, Stream::species, Stream::diameter, Stream::jitter,
                              Stream::tracers};

std::vector<double> draws(std::uint64_t seed, Stream s, std::uint64_t chunk, int n) {
    peptkit::core::Rng rng(seed, s, chunk);
    std::vector<double> out(static_cast<std::size_t>(n));
    for (double& x : out) x = rng.uniform();
    return out;
}

}  // namespace

TEST(Streams, TermsHaveDistinctNumbers) {
    std::set<std::uint64_t> numbers;
    for (Stream s : streams) numbers.insert(static_cast<std::uint64_t>(s));
    EXPECT_EQ(numbers.size(), std::size(streams));
}

TEST(Streams, SameSeedTermAndChunkGiveTheSameNumbers) {
    for (Stream s : streams) {
        EXPECT_EQ(draws(42, s, 0, 1000), draws(42, s, 0, 1000));
        EXPECT_EQ(draws(7, s, 3, 1000), draws(7, s, 3, 1000));
    }
}

TEST(Streams, TermsSeedsAndChunksGiveIndependentNumbers) {
    const int n = 20000;
    std::vector<std::vector<double>> all;
    for (Stream s : streams) {
        all.push_back(draws(1, s, 0, n));
        all.push_back(draws(2, s, 0, n));
        all.push_back(draws(1, s, 1, n));
    }
    // Each stream uniform on [0, 1): mean 1/2 within five standard errors (1/sqrt(12 n)).
    const double se_mean = 1.0 / std::sqrt(12.0 * n);
    for (const auto& a : all) {
        double mean = 0.0;
        for (double x : a) mean += x / n;
        EXPECT_NEAR(mean, 0.5, 5.0 * se_mean);
    }
    // Every two streams uncorrelated (correlation within five standard errors, 1/sqrt(n)) and
    // with no draw in common.
    for (std::size_t i = 0; i < all.size(); ++i) {
        const std::set<double> values(all[i].begin(), all[i].end());
        for (std::size_t j = i + 1; j < all.size(); ++j) {
            double sxy = 0.0;
            int common = 0;
            for (int k = 0; k < n; ++k) {
                const auto u = static_cast<std::size_t>(k);
                sxy += (all[i][u] - 0.5) * (all[j][u] - 0.5);
                common += static_cast<int>(values.count(all[j][u]));
            }
            const double correlation = 12.0 * sxy / n;  // the variance of each is 1/12
            EXPECT_NEAR(correlation, 0.0, 5.0 / std::sqrt(n)) << i << " " << j;
            EXPECT_EQ(common, 0) << i << " " << j;
        }
    }
}
