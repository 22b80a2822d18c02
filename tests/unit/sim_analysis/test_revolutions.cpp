// A record cut into revolutions (revolutions.hpp) against intervals counted here by hand: a
// record sampled every 0.1 s from 0.25 s to 2.95 s cut into T = 1 s from 0 gives the intervals
// 0, 1, 2 holding 8, 10 and 10 samples (coverage 0.8, 1, 1: the first is the record's end);
// another origin shifts the cut; the cut of each sample is floor((t - t0) / T), checked for
// every sample of a record; a gap leaves the empty interval out.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "peptkit/sim_analysis/revolutions.hpp"

using peptkit::sim_analysis::Interval;
using peptkit::sim_analysis::split_record;

namespace {

std::vector<double> samples(double from, double step, int n) {
    std::vector<double> t;
    for (int k = 0; k < n; ++k) t.push_back(from + step * k);
    return t;
}

}  // namespace

TEST(SplitRecord, WholeRevolutionsHaveFullCoverageAndTheEndsTheirShare) {
    // 0.25, 0.35, ..., 2.95: 28 samples at 0.1 s (the samples at x.05 keep clear of the cuts).
    const std::vector<double> t = samples(0.25, 0.1, 28);
    const std::vector<Interval> v = split_record(t, 0.1, 0.0, 1.0);
    ASSERT_EQ(v.size(), 3u);
    const long index[] = {0, 1, 2};
    const std::size_t first[] = {0, 8, 18}, count[] = {8, 10, 10};
    const double coverage[] = {0.8, 1.0, 1.0};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(v[k].index, index[k]);
        EXPECT_DOUBLE_EQ(v[k].start, static_cast<double>(k));
        EXPECT_DOUBLE_EQ(v[k].end, static_cast<double>(k) + 1.0);
        EXPECT_EQ(v[k].first, first[k]);
        EXPECT_EQ(v[k].count, count[k]);
        EXPECT_NEAR(v[k].coverage, coverage[k], 1e-12);
    }
    // From t0 = 0.5 with T = 0.5 the same record gives six intervals, the first from 0 (k = -1).
    const std::vector<Interval> w = split_record(t, 0.1, 0.5, 0.5);
    ASSERT_EQ(w.size(), 6u);
    EXPECT_EQ(w.front().index, -1);
    EXPECT_DOUBLE_EQ(w.front().start, 0.0);
    EXPECT_EQ(w.front().count, 3u);  // 0.25, 0.35, 0.45
    EXPECT_NEAR(w.front().coverage, 0.6, 1e-12);
    EXPECT_EQ(w.back().index, 4);
}

TEST(SplitRecord, EachSampleFallsInTheIntervalOfItsTimeAndGapsAreLeftOut) {
    // Samples every 0.013 s with a gap from 1.0 to 3.5 s, cut at T = 0.7 s from 0.2 s.
    std::vector<double> t = samples(0.0, 0.013, 77);
    for (double x : samples(3.5, 0.013, 100)) t.push_back(x);
    const double t0 = 0.2, T = 0.7;
    const std::vector<Interval> v = split_record(t, 0.013, t0, T);
    std::size_t seen = 0;
    for (const Interval& i : v) {
        EXPECT_EQ(i.first, seen);  // in order, contiguous, none empty
        EXPECT_GT(i.count, 0u);
        for (std::size_t s = i.first; s < i.first + i.count; ++s) {
            EXPECT_EQ(static_cast<long>(std::floor((t[s] - t0) / T)), i.index) << t[s];
            EXPECT_GE(t[s], i.start);
            EXPECT_LT(t[s], i.end);
        }
        EXPECT_LE(i.coverage, 1.0);
        seen += i.count;
    }
    EXPECT_EQ(seen, t.size());
    // The gap (1.0 to 3.5 s) holds the intervals 2 and 3 (1.6 to 3.0 s): left out.
    for (const Interval& i : v) {
        EXPECT_NE(i.index, 2);
        EXPECT_NE(i.index, 3);
    }
    EXPECT_TRUE(split_record({}, 0.1, 0.0, 1.0).empty());
}
