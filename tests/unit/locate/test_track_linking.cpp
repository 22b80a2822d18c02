// Track linking (track_linking.hpp): tracers that cross keep their labels, where Segregate
// joins them; still tracers, gaps in time, short tracks; and the options.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/locate/segregate.hpp"
#include "peptkit/locate/track_linking.hpp"

using peptkit::core::LocationBlock;

namespace {

// Two tracers on straight lines through (100, 100, 100) at t = 50 ms, in directions
// `angle` apart, located alternately every 0.5 ms with Gaussian noise of `noise` mm.
LocationBlock crossing(double angle, double speed, double noise, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, noise);
    LocationBlock l;
    for (int i = 0; i < 200; ++i) {
        const double t = 0.5 * i;
        const int k = i % 2;
        const double a = k * angle;
        const double s = speed * (t - 50.0);
        l.push_back(t, 100 + s * std::cos(a) + g(rng), 100 + s * std::sin(a) + g(rng), 100 + g(rng),
                    0.5, 0, 0);
    }
    return l;
}

// Frames of two locations: the two tracers' at one time.
std::vector<std::size_t> pairs(std::size_t n) {
    std::vector<std::size_t> f;
    for (std::size_t i = 0; i < n; i += 2) f.push_back(i);
    return f;
}

}  // namespace

TEST(TrackLinking, CrossingTracersKeepTheirLabels) {
    for (double angle : {M_PI / 2, M_PI / 4, M_PI / 8}) {
        LocationBlock l = crossing(angle, 1.0, 0.3, 3);
        const auto sum = peptkit::locate::link_tracks(l, pairs(l.size()), {});
        EXPECT_EQ(sum.tracks, 2u) << angle;
        // Every location of tracer 0 (even rows) has one label, tracer 1 the other, except
        // where the two are too close to tell apart (within 5 noise widths of each other).
        for (std::size_t i = 0; i < l.size(); ++i) {
            const double t = 0.5 * static_cast<double>(i);
            const double apart = 2 * std::sin(angle / 2) * std::abs(t - 50.0);
            if (apart < 5 * 0.3) continue;
            ASSERT_EQ(l.label[i], static_cast<int>(i % 2)) << "angle " << angle << ", row " << i;
        }
        // Segregate, by distance alone, makes one track of the two.
        LocationBlock s = crossing(angle, 1.0, 0.3, 3);
        EXPECT_EQ(peptkit::locate::segregate(s, {}).tracks, 1u);
    }
}

TEST(TrackLinking, StillTracersGapsAndShortTracks) {
    LocationBlock l;
    for (int i = 0; i < 40; ++i) {
        l.push_back(i, 0, 0, 0, 0.1, 0, 0);
        l.push_back(i + 0.5, 6, 0, 0, 0.1, 0, 0);  // 6 mm away: nearer its own track
    }
    l.push_back(100, 300, 300, 300, 0.1, 0, 0);  // a stray location: a track of one
    for (int i = 0; i < 10; ++i) l.push_back(200 + i, 0, 0, 0, 0.1, 0, 0);  // tracer 0 again
    std::vector<std::size_t> frames = pairs(80);
    for (std::size_t i = 80; i < l.size(); ++i) frames.push_back(i);
    peptkit::locate::TrackLinkingOptions o;
    auto sum = peptkit::locate::link_tracks(l, frames, o);
    EXPECT_EQ(sum.tracks, 2u);
    EXPECT_EQ(sum.unlabelled, 1u);
    EXPECT_EQ(l.label[80], -1);
    EXPECT_EQ(l.label[81], 0);  // after the gap: still tracer 0, without a time limit
    o.max_time_interval = 50.0;
    sum = peptkit::locate::link_tracks(l, frames, o);
    EXPECT_EQ(sum.tracks, 3u);
    EXPECT_EQ(l.label[81], 2);
    for (int i = 0; i < 80; ++i) EXPECT_EQ(l.label[i], i % 2);
    // One location per frame instead: the second tracer's first location, 6 mm from the first
    // track and no other track open, joins it (why frames matter).
    LocationBlock single = l;
    peptkit::locate::link_tracks(single, {}, {});
    EXPECT_EQ(single.label[1], single.label[0]);
}

TEST(TrackLinking, RefusesLocationsOutOfTimeOrderAndBadOptions) {
    LocationBlock l;
    l.push_back(2.0, 0, 0, 0, 0);
    l.push_back(1.0, 0, 0, 0, 0);
    EXPECT_THROW(peptkit::locate::link_tracks(l, {}, {}), peptkit::core::InputError);
    peptkit::locate::TrackLinkingOptions o;
    o.fit_time = 0.0;
    EXPECT_THROW(o.validate(), peptkit::core::ParameterError);
    o = {};
    o.cut_distance = -1;
    EXPECT_THROW(o.validate(), peptkit::core::ParameterError);
}
