// The score of labelled locations against several tracers (multi_track_score.hpp): exact
// positions score zero whatever the label names, known offsets give their RMS per axis, a known
// number of label swaps gives that many switches, points between the tracers and noise are
// counted, and every number agrees with a plain recomputation from the definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/studies/multi_track_score.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::studies;

constexpr double span_ms = 400.0;  // ms

// Tracer 0 on a circle of 40 mm in z = 0, tracer 1 on one of 80 mm in z = 10 turning the other
// way: never closer than 40 mm.
TrackSamples two_circles() {
    TrackSamples s;
    s.tracers = 2;
    for (double t = 0.0; t <= span_ms; t += 0.5) {
        s.t.push_back(t);
        const double a = 2 * M_PI * t / 300.0, b = -2 * M_PI * t / 200.0;
        s.x.insert(s.x.end(), {40 * std::cos(a), 80 * std::cos(b)});
        s.y.insert(s.y.end(), {40 * std::sin(a), 80 * std::sin(b)});
        s.z.insert(s.z.end(), {0.0, 10.0});
    }
    return s;
}

std::array<double, 3> at(const TrackSamples& s, std::size_t k, double t) {
    std::size_t hint = 0;
    std::array<double, 3> p{};
    track_position_at(s, k, t, hint, p[0], p[1], p[2]);
    return p;
}

// One location per ms for each tracer, labelled by `label_of(k, t)`, at the tracer's position
// plus `offset(k)`.
LocationBlock follow(const TrackSamples& s,
                     const std::function<std::int32_t(int, double)>& label_of,
                     const std::function<std::array<double, 3>(int)>& offset = {}) {
    LocationBlock b;
    for (double t = 0.0; t <= span_ms; t += 1.0) {
        for (int k = 0; k < 2; ++k) {
            auto p = at(s, static_cast<std::size_t>(k), t);
            if (offset) {
                const auto o = offset(k);
                for (int a = 0; a < 3; ++a) p[a] += o[a];
            }
            b.push_back(t, p[0], p[1], p[2], 0.0, label_of(k, t));
        }
    }
    return b;
}

TEST(MultiTrackScore, ExactPositionsScoreZeroWhateverTheLabelsAreCalled) {
    const TrackSamples s = two_circles();
    for (bool swapped : {false, true}) {
        const auto locs = follow(s, [&](int k, double) { return swapped ? 1 - k : k; });
        const MultiTrackScore r = multi_track_score(locs, s);
        ASSERT_EQ(r.tracers.size(), 2u);
        EXPECT_EQ(r.compared, locs.size());
        EXPECT_EQ(r.skipped, 0u);
        EXPECT_EQ(r.labels, 2u);
        EXPECT_EQ(r.noise, 0u);
        EXPECT_EQ(r.between, 0u);
        EXPECT_EQ(r.switches, 0u);
        EXPECT_EQ(r.rms, 0.0);
        for (int k = 0; k < 2; ++k) {
            const TracerScore& ts = r.tracers[static_cast<std::size_t>(k)];
            EXPECT_EQ(ts.labels, (std::vector<std::int32_t>{swapped ? 1 - k : k}));
            EXPECT_EQ(ts.locations, 401u);
            EXPECT_EQ(ts.coverage, 1.0);
            EXPECT_EQ(ts.rms, 0.0);
            for (double e : ts.rms_axis) EXPECT_EQ(e, 0.0);
            EXPECT_EQ(ts.switches, 0u);
            EXPECT_EQ(ts.between, 0u);
        }
    }
}

TEST(MultiTrackScore, KnownOffsetsGiveTheirRmsPerAxis) {
    const TrackSamples s = two_circles();
    const auto locs = follow(
        s, [](int k, double) { return k == 0 ? 7 : 3; },
        [](int k) {
            return k == 0 ? std::array<double, 3>{0.3, -0.4, 0.0}
                          : std::array<double, 3>{0.0, 0.0, 1.2};
        });
    const MultiTrackScore r = multi_track_score(locs, s);
    EXPECT_EQ(r.tracers[0].labels, (std::vector<std::int32_t>{7}));
    EXPECT_EQ(r.tracers[1].labels, (std::vector<std::int32_t>{3}));
    EXPECT_NEAR(r.tracers[0].rms, 0.5, 1e-12);
    EXPECT_NEAR(r.tracers[0].rms_axis[0], 0.3, 1e-12);
    EXPECT_NEAR(r.tracers[0].rms_axis[1], 0.4, 1e-12);
    EXPECT_NEAR(r.tracers[0].rms_axis[2], 0.0, 1e-12);
    EXPECT_NEAR(r.tracers[1].rms, 1.2, 1e-12);
    EXPECT_NEAR(r.tracers[1].rms_axis[2], 1.2, 1e-12);
    EXPECT_NEAR(r.rms, std::sqrt((0.25 + 1.44) / 2), 1e-12);
    EXPECT_EQ(r.between, 0u);
    // A 'between' distance under the offsets: every location is near no tracer (0.5 and
    // 1.2 mm > 0.45 mm), covers none and switches nothing; at 0.6 mm only tracer 1's are.
    MultiTrackScoreOptions tight;
    tight.between_mm = 0.45;
    const MultiTrackScore q = multi_track_score(locs, s, tight);
    EXPECT_EQ(q.between, 802u);
    EXPECT_EQ(q.tracers[0].between, 401u);
    EXPECT_EQ(q.tracers[1].between, 401u);
    EXPECT_EQ(q.tracers[0].coverage, 0.0);
    EXPECT_EQ(q.tracers[1].coverage, 0.0);
    EXPECT_NEAR(q.tracers[1].rms, 1.2, 1e-12);  // the error does not depend on it
    tight.between_mm = 0.6;
    const MultiTrackScore h = multi_track_score(locs, s, tight);
    EXPECT_EQ(h.between, 401u);
    EXPECT_EQ(h.tracers[0].between, 0u);
    EXPECT_EQ(h.tracers[0].coverage, 1.0);
    EXPECT_EQ(h.tracers[1].coverage, 0.0);
}

// The labels swap at t = 200 ms and back at 300 ms: two switches along each tracer; the labels
// are matched by their majority (3/4 of the time), and the quarter on the wrong tracer shows in
// the RMS and in the coverage.
TEST(MultiTrackScore, SwappedLabelsGiveSwitchesCoverageAndError) {
    const TrackSamples s = two_circles();
    auto swapped = [](double t) { return t >= 200.0 && t < 300.0; };
    const auto locs = follow(s, [&](int k, double t) { return swapped(t) ? 1 - k : k; });
    const MultiTrackScore r = multi_track_score(locs, s);
    EXPECT_EQ(r.tracers[0].labels, (std::vector<std::int32_t>{0}));
    EXPECT_EQ(r.tracers[1].labels, (std::vector<std::int32_t>{1}));
    EXPECT_EQ(r.tracers[0].switches, 2u);
    EXPECT_EQ(r.tracers[1].switches, 2u);
    EXPECT_EQ(r.switches, 4u);
    // 40 bins of 10 ms; label 0 is near tracer 0 in all but bins 20..29.
    EXPECT_EQ(r.tracers[0].coverage, 0.75);
    EXPECT_EQ(r.tracers[1].coverage, 0.75);
    // The RMS: label 0's locations against tracer 0, the swapped ones being on tracer 1.
    double sum2 = 0.0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < locs.size(); ++i) {
        if (locs.label[i] != 0) continue;
        const auto p = at(s, 0, locs.t[i]);
        sum2 += std::pow(locs.x[i] - p[0], 2) + std::pow(locs.y[i] - p[1], 2) +
                std::pow(locs.z[i] - p[2], 2);
        ++m;
    }
    EXPECT_EQ(r.tracers[0].locations, m);
    EXPECT_NEAR(r.tracers[0].rms, std::sqrt(sum2 / static_cast<double>(m)), 1e-9);
    EXPECT_GT(r.tracers[0].rms, 20.0);
}

// One tracer followed by two labels in turn (a track cut in two), the other by none.
TEST(MultiTrackScore, SplitLabelsAndAnUnfollowedTracer) {
    const TrackSamples s = two_circles();
    LocationBlock locs;
    for (double t = 0.0; t <= span_ms; t += 1.0) {
        const auto p = at(s, 0, t);
        locs.push_back(t, p[0], p[1], p[2], 0.0, t < 100.0 ? 4 : 9);
    }
    const MultiTrackScore r = multi_track_score(locs, s);
    EXPECT_EQ(r.tracers[0].labels, (std::vector<std::int32_t>{4, 9}));
    EXPECT_EQ(r.tracers[0].locations, 401u);
    EXPECT_EQ(r.tracers[0].switches, 1u);
    EXPECT_EQ(r.tracers[0].coverage, 1.0);
    EXPECT_TRUE(r.tracers[1].labels.empty());
    EXPECT_EQ(r.tracers[1].locations, 0u);
    EXPECT_EQ(r.tracers[1].coverage, 0.0);
    EXPECT_TRUE(std::isnan(r.tracers[1].rms));
    EXPECT_TRUE(std::isnan(r.tracers[1].rms_axis[0]));
    EXPECT_EQ(r.labels, 2u);
}

TEST(MultiTrackScore, NoiseBetweenTracersAndSkippedLocations) {
    const TrackSamples s = two_circles();
    LocationBlock locs = follow(s, [](int k, double) { return k; });
    const std::size_t followed = locs.size();
    LocationBlock all;
    std::size_t j = 0;
    for (double t = 0.0; t <= span_ms; t += 1.0) {
        all.push_back(locs.at(j++));
        all.push_back(locs.at(j++));
        if (static_cast<int>(t) % 4 != 0) continue;
        // Midway between the tracers (at least 20 mm from each): noise, or labelled 1.
        const auto a = at(s, 0, t), b = at(s, 1, t);
        const std::int32_t l = static_cast<int>(t) % 8 == 0 ? -1 : 1;
        all.push_back(t, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]), 0.0, l);
    }
    // Outside the span, and not finite: skipped.
    all.push_back(span_ms + 1.0, 0, 0, 0, 0, 0);
    LocationBlock with_nan;
    with_nan.push_back(0.0, NAN, 0, 0, 0, 0);
    with_nan.append(all);
    const MultiTrackScore r = multi_track_score(with_nan, s);
    EXPECT_EQ(r.skipped, 2u);
    EXPECT_EQ(r.compared, followed + 101);
    EXPECT_EQ(r.between, 101u);  // every midpoint
    EXPECT_EQ(r.noise, 51u);     // t = 0, 8, ..., 400
    EXPECT_EQ(r.tracers[1].between, 50u);
    EXPECT_EQ(r.tracers[0].between, 0u);
    EXPECT_EQ(r.tracers[1].locations, 401u + 50u);
    EXPECT_EQ(r.tracers[0].rms, 0.0);
    EXPECT_GT(r.tracers[1].rms, 5.0);
    // Points near no tracer neither switch labels nor cover a tracer.
    EXPECT_EQ(r.switches, 0u);
    EXPECT_EQ(r.tracers[1].coverage, 1.0);
}

TEST(MultiTrackScore, WithoutLabelsEachLocationTakesItsNearestTracer) {
    const TrackSamples s = two_circles();
    const auto locs = follow(
        s, [](int, double) { return 0; },
        [](int k) {
            return std::array<double, 3>{0.0, k == 0 ? 0.2 : -0.2, 0.0};
        });
    MultiTrackScoreOptions nearest;
    nearest.labels_from_nearest = true;
    const MultiTrackScore r = multi_track_score(locs, s, nearest);
    EXPECT_EQ(r.tracers[0].labels, (std::vector<std::int32_t>{0}));
    EXPECT_EQ(r.tracers[1].labels, (std::vector<std::int32_t>{1}));
    EXPECT_NEAR(r.tracers[1].rms, 0.2, 1e-12);
    EXPECT_EQ(r.switches, 0u);
    // Read as labels, the single label 0 goes to one tracer and switches along the other.
    const MultiTrackScore as_is = multi_track_score(locs, s);
    EXPECT_EQ(as_is.labels, 1u);
    EXPECT_EQ(as_is.tracers[0].labels, (std::vector<std::int32_t>{0}));  // a tie: the lower k
    EXPECT_GT(as_is.tracers[0].rms, 30.0);
}

// Random labels, noise and scatter: every number recomputed plainly from the definitions.
TEST(MultiTrackScore, AgreesWithAPlainRecomputation) {
    TrackSamples s;
    s.tracers = 3;
    for (double t = 5.0; t <= 305.0; t += 0.7) {
        s.t.push_back(t);
        for (int k = 0; k < 3; ++k) {
            const double a = 2 * M_PI * t / (100.0 + 50 * k);
            s.x.push_back((10 + 15 * k) * std::cos(a));
            s.y.push_back((10 + 15 * k) * std::sin(a));
            s.z.push_back(3.0 * k * std::sin(a));
        }
    }
    std::mt19937 rng(5);
    std::normal_distribution<double> blur(0.0, 2.5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    LocationBlock locs;
    for (double t = 0.0; t <= 310.0; t += 0.37) {
        const int k = static_cast<int>(u(rng) * 3);
        std::size_t hint = 0;
        double x = 0, y = 0, z = 0;
        track_position_at(s, static_cast<std::size_t>(k), t, hint, x, y, z);
        const double v = u(rng);
        const std::int32_t l = v < 0.1 ? -1 : v < 0.2 ? (k + 1) % 3 : k + 10;
        locs.push_back(t, x + blur(rng), y + blur(rng), z + blur(rng), 0.0, l);
    }
    MultiTrackScoreOptions opt;
    opt.between_mm = 4.0;
    opt.bin_ms = 7.0;
    const MultiTrackScore r = multi_track_score(locs, s, opt);

    // Plainly: positions, nearest, votes, matches, then each number.
    const std::size_t P = 3;
    std::vector<std::size_t> in;
    std::vector<std::vector<std::array<double, 3>>> pk;
    for (std::size_t i = 0; i < locs.size(); ++i) {
        if (locs.t[i] < s.t.front() || locs.t[i] > s.t.back()) continue;
        in.push_back(i);
        std::vector<std::array<double, 3>> ps;
        for (std::size_t k = 0; k < P; ++k) ps.push_back(at(s, k, locs.t[i]));
        pk.push_back(ps);
    }
    auto dist = [&](std::size_t j, std::size_t k) {
        const std::size_t i = in[j];
        return std::hypot(locs.x[i] - pk[j][k][0], locs.y[i] - pk[j][k][1],
                          locs.z[i] - pk[j][k][2]);
    };
    std::vector<std::size_t> near(in.size());
    for (std::size_t j = 0; j < in.size(); ++j) {
        for (std::size_t k = 1; k < P; ++k) {
            if (dist(j, k) < dist(j, near[j])) near[j] = k;
        }
    }
    EXPECT_EQ(r.compared, in.size());
    EXPECT_EQ(r.skipped, locs.size() - in.size());
    for (std::int32_t l = 10; l < 13; ++l) {
        // Labels 10..12, and 0..2 (the wrong-tracer ones): each to its majority tracer.
        for (std::int32_t label : {l, l - 10}) {
            std::vector<std::size_t> v(P, 0);
            for (std::size_t j = 0; j < in.size(); ++j) {
                if (locs.label[in[j]] == label) ++v[near[j]];
            }
            const auto k =
                static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
            const auto& got = r.tracers[k].labels;
            EXPECT_NE(std::find(got.begin(), got.end(), label), got.end()) << label;
        }
    }
    EXPECT_EQ(r.labels, 6u);
    std::size_t between = 0, noise = 0;
    for (std::size_t j = 0; j < in.size(); ++j) {
        between += dist(j, near[j]) > 4.0 ? 1 : 0;
        noise += locs.label[in[j]] < 0 ? 1 : 0;
    }
    EXPECT_EQ(r.between, between);
    EXPECT_EQ(r.noise, noise);
    for (std::size_t k = 0; k < P; ++k) {
        const auto& labels = r.tracers[k].labels;
        auto mine = [&](std::int32_t l) {
            return std::find(labels.begin(), labels.end(), l) != labels.end();
        };
        double sum2 = 0.0, sx = 0.0;
        std::size_t m = 0, switches = 0, tb = 0;
        std::vector<bool> cov(static_cast<std::size_t>(std::ceil(300.0 / 7.0)), false);
        std::int32_t last = -1;
        for (std::size_t j = 0; j < in.size(); ++j) {
            const std::size_t i = in[j];
            const std::int32_t l = locs.label[i];
            if (near[j] == k && l >= 0 && dist(j, k) <= 4.0) {
                if (last >= 0 && l != last) ++switches;
                last = l;
            }
            if (l < 0 || !mine(l)) continue;
            ++m;
            sum2 += dist(j, k) * dist(j, k);
            sx += std::pow(locs.x[i] - pk[j][k][0], 2);
            tb += dist(j, near[j]) > 4.0 ? 1 : 0;
            if (dist(j, k) <= 4.0) {
                cov[std::min(cov.size() - 1, static_cast<std::size_t>((locs.t[i] - 5.0) / 7.0))] =
                    true;
            }
        }
        const TracerScore& ts = r.tracers[k];
        EXPECT_EQ(ts.locations, m) << k;
        EXPECT_NEAR(ts.rms, std::sqrt(sum2 / static_cast<double>(m)), 1e-9) << k;
        EXPECT_NEAR(ts.rms_axis[0], std::sqrt(sx / static_cast<double>(m)), 1e-9) << k;
        EXPECT_EQ(ts.switches, switches) << k;
        EXPECT_GT(ts.switches, 10u) << k;  // the wrong-tracer labels
        EXPECT_EQ(ts.between, tb) << k;
        EXPECT_DOUBLE_EQ(ts.coverage,
                         static_cast<double>(std::count(cov.begin(), cov.end(), true)) /
                             static_cast<double>(cov.size()))
            << k;
    }
}

TEST(MultiTrackScore, Errors) {
    const TrackSamples s = two_circles();
    LocationBlock none;
    MultiTrackScoreOptions bad;
    bad.between_mm = 0.0;
    EXPECT_THROW(multi_track_score(none, s, bad), ParameterError);
    bad.between_mm = 5.0;
    bad.bin_ms = NAN;
    EXPECT_THROW(multi_track_score(none, s, bad), ParameterError);
    TrackSamples no_tracers;
    no_tracers.tracers = 0;
    EXPECT_THROW(multi_track_score(none, no_tracers), ParameterError);
    // No locations: nothing compared, nothing followed.
    const MultiTrackScore r = multi_track_score(none, s);
    EXPECT_EQ(r.compared, 0u);
    EXPECT_EQ(r.tracers[0].coverage, 0.0);
    EXPECT_TRUE(std::isnan(r.rms));
}

}  // namespace
