// Tracks (track.hpp): a tracer's position between samples is the linear interpolation of the
// two around it (checked against the straight line, tracer by tracer of a two-tracer track),
// clamped to the first and last samples outside the span, found the same with or without the
// hint; erase_front removes whole samples of every tracer.
#include <gtest/gtest.h>

#include <cmath>

#include "peptkit/core/track.hpp"

using namespace peptkit::core;

namespace {

// Two tracers on straight lines at constant speed, sampled every 2 ms from t = 10 ms:
// tracer 0 at (t, 2t, -t), tracer 1 at (100 - t, 5, 3t).
TrackSamples two_lines(int samples) {
    TrackSamples s;
    s.tracers = 2;
    for (int i = 0; i < samples; ++i) {
        const double t = 10.0 + 2.0 * i;
        s.t.push_back(t);
        s.x.insert(s.x.end(), {t, 100.0 - t});
        s.y.insert(s.y.end(), {2.0 * t, 5.0});
        s.z.insert(s.z.end(), {-t, 3.0 * t});
    }
    return s;
}

}  // namespace

TEST(TrackSamples, BetweenSamplesEachTracerIsOnItsLine) {
    const TrackSamples s = two_lines(6);  // t = 10 .. 20 ms
    std::size_t hint = 0;
    for (double t = 10.0; t <= 20.0; t += 0.37) {
        double x, y, z;
        track_position_at(s, 0, t, hint, x, y, z);
        EXPECT_NEAR(x, t, 1e-12);
        EXPECT_NEAR(y, 2.0 * t, 1e-12);
        EXPECT_NEAR(z, -t, 1e-12);
        std::size_t fresh = 0;  // no hint: the same answer
        track_position_at(s, 1, t, fresh, x, y, z);
        EXPECT_NEAR(x, 100.0 - t, 1e-12);
        EXPECT_DOUBLE_EQ(y, 5.0);
        EXPECT_NEAR(z, 3.0 * t, 1e-12);
    }
}

TEST(TrackSamples, OutsideTheSpanThePositionIsTheNearestEnds) {
    const TrackSamples s = two_lines(3);  // t = 10, 12, 14 ms
    std::size_t hint = 0;
    double x, y, z;
    track_position_at(s, 1, -50.0, hint, x, y, z);
    EXPECT_EQ(x, 90.0);
    EXPECT_EQ(z, 30.0);
    hint = 0;
    track_position_at(s, 0, 99.0, hint, x, y, z);
    EXPECT_EQ(x, 14.0);
    EXPECT_EQ(y, 28.0);
    TrackSamples none;
    hint = 0;
    track_position_at(none, 0, 1.0, hint, x, y, z);
    EXPECT_TRUE(std::isnan(x) && std::isnan(y) && std::isnan(z));
}

TEST(TrackSamples, EraseFrontRemovesWholeSamplesOfEveryTracer) {
    TrackSamples s = two_lines(5);
    s.erase_front(2);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.t.front(), 14.0);
    ASSERT_EQ(s.x.size(), 6u);
    EXPECT_EQ(s.x[0], 14.0);  // tracer 0 at t = 14
    EXPECT_EQ(s.x[1], 86.0);  // tracer 1 at t = 14
    s.erase_front(10);        // more than there are: all
    EXPECT_TRUE(s.empty());
    EXPECT_TRUE(s.x.empty() && s.y.empty() && s.z.empty());
}
