// PEPT-ML (pept_ml.hpp, pept_ml_pipeline.hpp) against known synthetic tracers:
// 1, 2, 3 and 5 tracers, standing still or moving past each other, are found,
// located and separated into one labelled track each, with no location between
// them; the stream gives the same locations whatever its chunks; the options
// are checked.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>

#include "memory_streams.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/locate/cutpoints.hpp"
#include "peptkit/locate/pept_ml.hpp"
#include "peptkit/locate/pept_ml_pipeline.hpp"
#include "synthetic_tracers.hpp"

using Eigen::Vector3d;
using peptkit::core::LocationBlock;
using peptkit::core::LorBlock;
using peptkit::testing::moving;
using peptkit::testing::still;
using peptkit::testing::TracerMotion;

namespace {

using peptkit::testing::BlockReader;
using peptkit::testing::MemoryWriter;

LocationBlock run(const LorBlock& lors, const peptkit::locate::PeptMlOptions& o,
                  std::size_t chunk = 0, peptkit::locate::PeptMlSummary* summary = nullptr) {
    BlockReader reader(lors, 5000);
    MemoryWriter w;
    auto s = peptkit::locate::pept_ml_stream(reader, o, w, {}, {}, nullptr, chunk);
    if (summary != nullptr) *summary = s;
    return w.all;
}

// How the labelled locations match the tracers.
struct Score {
    std::size_t labels = 0;          // labels with locations (not -1)
    std::size_t unlabelled = 0;      // locations labelled -1
    std::size_t between = 0;         // locations farther than 5 mm from every tracer
    std::size_t misassigned = 0;     // locations nearer another tracer than their label's
    std::vector<std::size_t> found;  // per tracer: its label's locations
    std::vector<double> rms;         // per tracer: RMS distance of its label's locations (mm)
};

Score score(const LocationBlock& l, const std::vector<TracerMotion>& tracers) {
    Score s;
    const std::size_t k = tracers.size();
    std::map<int, std::vector<std::size_t>> votes;  // label -> nearest-tracer counts
    std::vector<std::size_t> nearest(l.size());
    for (std::size_t i = 0; i < l.size(); ++i) {
        double best = INFINITY;
        for (std::size_t j = 0; j < k; ++j) {
            const double d = (tracers[j](l.t[i]) - Vector3d(l.x[i], l.y[i], l.z[i])).norm();
            if (d < best) best = d, nearest[i] = j;
        }
        if (best > 5.0) ++s.between;
        if (l.label[i] < 0) {
            ++s.unlabelled;
            continue;
        }
        auto& v = votes[l.label[i]];
        v.resize(k, 0);
        ++v[nearest[i]];
    }
    s.labels = votes.size();
    std::map<int, std::size_t> tracer_of;  // label -> the tracer most of its locations are near
    for (const auto& [label, v] : votes) {
        tracer_of[label] =
            static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
    }
    s.found.assign(k, 0);
    s.rms.assign(k, 0.0);
    for (std::size_t i = 0; i < l.size(); ++i) {
        if (l.label[i] < 0) continue;
        const std::size_t j = tracer_of[l.label[i]];
        if (nearest[i] != j) ++s.misassigned;
        ++s.found[j];
        s.rms[j] += (tracers[j](l.t[i]) - Vector3d(l.x[i], l.y[i], l.z[i])).squaredNorm();
    }
    for (std::size_t j = 0; j < k; ++j) {
        if (s.found[j] > 0) s.rms[j] = std::sqrt(s.rms[j] / static_cast<double>(s.found[j]));
    }
    return s;
}

peptkit::locate::PeptMlOptions options_for(std::size_t tracers) {
    peptkit::locate::PeptMlOptions o;
    o.max_tracers = tracers;
    return o;
}

void expect_separated(const Score& s, std::size_t tracers, std::size_t min_each, double max_rms) {
    EXPECT_EQ(s.labels, tracers);
    EXPECT_EQ(s.between, 0u);
    EXPECT_EQ(s.misassigned, 0u);
    for (std::size_t j = 0; j < tracers; ++j) {
        EXPECT_GE(s.found[j], min_each) << "tracer " << j;
        EXPECT_LT(s.rms[j], max_rms) << "tracer " << j;
    }
}

}  // namespace

TEST(PeptMl, OneStillTracerIsOneTrack) {
    const std::vector<TracerMotion> tr{still({300, 250, 356})};
    const auto rec = peptkit::testing::record_tracers(tr, 8000, 0.02, 1.0, 0.2, 1);
    const auto l = run(rec.lors, options_for(1));
    const Score s = score(l, tr);
    expect_separated(s, 1, 40, 1.0);
}

TEST(PeptMl, TwoStillTracersAreTwoTracksWithNothingBetween) {
    const std::vector<TracerMotion> tr{still({280, 250, 356}), still({320, 250, 356})};
    const auto rec = peptkit::testing::record_tracers(tr, 12000, 0.02, 1.0, 0.2, 2);
    peptkit::locate::PeptMlSummary sum;
    const auto l = run(rec.lors, options_for(2), 0, &sum);
    EXPECT_EQ(sum.tracks.tracks, 2u);
    expect_separated(score(l, tr), 2, 50, 1.0);
}

TEST(HeavyPeptMl, ThreeMovingTracersPassingCloseAreThreeTracks) {
    // Two pass within 12 mm of each other at 300 ms; the third moves alone.
    const std::vector<TracerMotion> tr{moving({270, 250, 350}, {0.1, 0, 0}),
                                       moving({330, 262, 350}, {-0.1, 0, 0}),
                                       moving({300, 150, 300}, {0, 0.05, 0.05})};
    const auto rec = peptkit::testing::record_tracers(tr, 30000, 0.02, 1.0, 0.2, 3);
    const Score s = score(run(rec.lors, options_for(3)), tr);
    expect_separated(s, 3, 40, 1.5);
    // pept's Segregate, by distance alone, gives the same tracks when its cut is
    // below 12 mm.
    peptkit::locate::PeptMlOptions o = options_for(3);
    o.separation = peptkit::locate::Separation::segregate;
    o.segregate.cut_distance = 8.0;
    expect_separated(score(run(rec.lors, o), tr), 3, 40, 1.5);
}

TEST(HeavyPeptMl, TracersThatCrossKeepTheirLabels) {
    // Two tracers crossing at right angles through (300, 250, 356) at 300 ms.
    const std::vector<TracerMotion> tr{moving({270, 250, 356}, {0.1, 0, 0}),
                                       moving({300, 220, 356}, {0, 0.1, 0})};
    const auto rec = peptkit::testing::record_tracers(tr, 30000, 0.02, 1.0, 0.2, 4);
    const auto l = run(rec.lors, options_for(2));
    const Score s = score(l, tr);
    EXPECT_EQ(s.labels, 2u);
    EXPECT_EQ(s.between, 0u);
    // Where they are within 3 mm of each other the nearest tracer says little.
    std::size_t m[2][2] = {{0, 0}, {0, 0}};  // [label][nearer tracer]
    for (std::size_t i = 0; i < l.size(); ++i) {
        const double apart = (tr[0](l.t[i]) - tr[1](l.t[i])).norm();
        if (apart < 3.0 || l.label[i] < 0 || l.label[i] > 1) continue;
        const Vector3d p(l.x[i], l.y[i], l.z[i]);
        const int nearer = (tr[0](l.t[i]) - p).norm() < (tr[1](l.t[i]) - p).norm() ? 0 : 1;
        ++m[l.label[i]][nearer];
    }
    EXPECT_EQ(std::min(m[0][1] + m[1][0], m[0][0] + m[1][1]), 0u);
    EXPECT_GT(m[0][0] + m[0][1], 100u);
    EXPECT_GT(m[1][0] + m[1][1], 100u);
    // Segregate joins them.
    peptkit::locate::PeptMlOptions o = options_for(2);
    o.separation = peptkit::locate::Separation::segregate;
    EXPECT_EQ(score(run(rec.lors, o), tr).labels, 1u);
}

TEST(HeavyPeptMl, FiveTracersAreFiveTracks) {
    std::vector<TracerMotion> tr;
    for (int k = 0; k < 5; ++k) {
        const double a = 2 * M_PI * k / 5;
        tr.push_back(moving({300 + 40 * std::cos(a), 250 + 40 * std::sin(a), 356},
                            {0.02 * std::cos(a), 0.02 * std::sin(a), 0}));
    }
    const auto rec = peptkit::testing::record_tracers(tr, 40000, 0.01, 1.0, 0.2, 5);
    const Score s = score(run(rec.lors, options_for(5)), tr);
    expect_separated(s, 5, 30, 1.5);
}

TEST(HeavyPeptMl, TheStreamGivesTheSameLocationsWhateverItsChunks) {
    const std::vector<TracerMotion> tr{still({280, 250, 356}),
                                       moving({320, 250, 356}, {0, 0.02, 0})};
    const auto rec = peptkit::testing::record_tracers(tr, 10000, 0.02, 1.0, 0.2, 9);
    const auto whole = run(rec.lors, options_for(2), 1u << 20);
    ASSERT_GT(whole.size(), 20u);
    for (std::size_t chunk : {400u, 401u, 4999u}) {
        const auto l = run(rec.lors, options_for(2), chunk);
        ASSERT_EQ(l.size(), whole.size()) << chunk;
        EXPECT_EQ(l.t, whole.t);
        EXPECT_EQ(l.x, whole.x);
        EXPECT_EQ(l.error, whole.error);
        EXPECT_EQ(l.label, whole.label);
        EXPECT_EQ(l.cluster_size, whole.cluster_size);
    }
}

TEST(PeptMl, OptionsAreChecked) {
    peptkit::locate::PeptMlOptions o;
    EXPECT_NO_THROW(o.resolved().validate());
    EXPECT_EQ(o.resolved().sample_size, 200u);
    EXPECT_EQ(o.resolved().overlap, 150u);
    o.max_tracers = 3;
    EXPECT_EQ(o.resolved().sample_size, 600u);
    EXPECT_EQ(o.resolved().second.window, 90u);
    EXPECT_EQ(o.resolved().second.overlap, 89u);
    EXPECT_EQ(o.resolved().segregate.window, 60u);
    o.sample_size = 100;
    o.overlap = 100;
    EXPECT_THROW(o.resolved().validate(), peptkit::core::ParameterError);
    // A sample is at most Birmingham's 1,000,000 LORs (2e6 was accepted).
    o = {};
    o.sample_size = 1'000'000;
    EXPECT_NO_THROW(o.resolved().validate());
    o.sample_size = 2'000'000;
    EXPECT_THROW(o.resolved().validate(), peptkit::core::ParameterError);
    o = {};
    o.first.true_fraction = 0.0;
    EXPECT_THROW(o.resolved().validate(), peptkit::core::ParameterError);
    o = {};
    o.cutpoints.max_distance = -1.0;
    EXPECT_THROW(o.resolved().validate(), peptkit::core::ParameterError);
    // The first pass's cluster sizes follow the true fraction per tracer.
    const auto h = peptkit::locate::ClusterPassOptions{}.for_points(1000, 2);
    EXPECT_EQ(h.min_cluster_size, 75u);
    EXPECT_EQ(h.min_samples, 75u);
    EXPECT_EQ(peptkit::locate::ClusterPassOptions{}.for_points(5, 2).min_cluster_size, 2u);
}

// The stop flag is heard inside a sample, in its cutpoints and its clustering (a sample of a
// few thousand LORs took over 10 s deaf to Ctrl-C), and through the passes' parallel loops.
TEST(PeptMl, ASampleStopsWhenAsked) {
    const std::vector<TracerMotion> tr{still({300, 250, 356})};
    const auto rec = peptkit::testing::record_tracers(tr, 2000, 0.02, 1.0, 0.2, 1);
    peptkit::locate::PeptMlOptions o = options_for(1).resolved();
    std::atomic<bool> stop{true};
    o.stop = &stop;
    peptkit::locate::PeptMlWorkspace ws;
    LocationBlock out;
    EXPECT_THROW(ws.locate(rec.lors.view().sub(0, o.sample_size), o, out),
                 peptkit::core::Interrupted);
    EXPECT_THROW(peptkit::locate::pept_ml_first_pass(rec.lors.view(), o, out),
                 peptkit::core::Interrupted);
    peptkit::locate::CutpointOptions c;
    c.stop = &stop;
    EXPECT_THROW(peptkit::locate::find_cutpoints(rec.lors.view().sub(0, 500), c),
                 peptkit::core::Interrupted);
    stop = false;
    EXPECT_GT(ws.locate(rec.lors.view().sub(0, o.sample_size), o, out), 0u);
}
