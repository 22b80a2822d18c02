// Recording tracks into a LOR file (record_tracks): the file holds what the scanner model gives
// in memory for the same track and options, nothing is written when the activities do not fit
// the tracers or the run is stopped, and several files record over the span they share.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>

#include "peptkit/core/combined_track_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/studies/record_tracks.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;
using namespace peptkit::studies;

// A circle of radius 40 mm, one turn a second, from t0 to t1 ms.
TrackSamples circle(double t0, double t1) {
    TrackSamples s;
    for (double t = t0; t <= t1; t += 1.0) {
        const double ph = 2 * M_PI * t / 1000.0;
        s.push_back(t, 40.0 * std::cos(ph), 40.0 * std::sin(ph), 0.0);
    }
    return s;
}

const Scanner& forte() {
    static const Scanner s = Scanner::adac_forte(600.0, Physics{});
    return s;
}

TEST(RecordTracks, TheFileHoldsWhatTheModelGivesInMemory) {
    peptkit::testing::TempDir dir;
    const std::string out = dir.file("rec.h5");
    SimulationOptions o;
    o.seed = 7;
    auto reader = make_memory_track_reader(circle(0.0, 200.0), "circle");
    std::uint64_t calls = 0;
    const RecordedTracks r = record_tracks(forte(), *reader, {"circle"}, o, out,
                                           [&](const SimulationProgress&) { ++calls; });
    EXPECT_GT(calls, 0u);
    EXPECT_FALSE(r.trimmed);
    LorBlock lors = read_all_lors(out);
    LorBlock mem;
    TruthBlock truth;
    simulate_track(forte(), circle(0.0, 200.0), o, mem, truth);
    ASSERT_GT(mem.size(), 100u);
    EXPECT_EQ(r.simulation.lors, mem.size());
    EXPECT_EQ(lors.t, mem.t);
    EXPECT_EQ(lors.x1, mem.x1);
    EXPECT_EQ(lors.y1, mem.y1);
    EXPECT_EQ(lors.z1, mem.z1);
    EXPECT_EQ(lors.x2, mem.x2);
    EXPECT_EQ(lors.y2, mem.y2);
    EXPECT_EQ(lors.z2, mem.z2);
}

TEST(RecordTracks, ActivitiesThatDoNotFitTheTracersWriteNothing) {
    peptkit::testing::TempDir dir;
    SimulationOptions o;
    o.tracer_activity_mbq = {5.0, 5.0, 5.0};  // three values, one tracer
    auto reader = make_memory_track_reader(circle(0.0, 50.0), "circle");
    EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, o, dir.file("rec.csv")),
                 ParameterError);
    o.tracer_activity_mbq.clear();
    o.activity_mbq = 1e6;  // beyond the model's bound
    EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, o, dir.file("rec.csv")),
                 ParameterError);
    o.activity_mbq = -1.0;
    EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, o, dir.file("rec.csv")),
                 ParameterError);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(RecordTracks, AStoppedRunLeavesNoOutput) {
    peptkit::testing::TempDir dir;
    {
        std::atomic<bool> stop{true};  // before the first batch
        auto reader = make_memory_track_reader(circle(0.0, 100.0), "circle");
        EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, SimulationOptions{},
                                   dir.file("rec.csv"), {}, &stop),
                     Interrupted);
    }
    {
        std::atomic<bool> stop{false};  // while it runs, at its first progress report
        auto reader = make_memory_track_reader(circle(0.0, 400.0), "circle");
        EXPECT_THROW(record_tracks(
                         forte(), *reader, {"circle"}, SimulationOptions{}, dir.file("rec.h5"),
                         [&](const SimulationProgress&) { stop = true; }, &stop),
                     Interrupted);
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(RecordTracks, TheActivitiesAreCheckedBeforeTheOutputIsOpened) {
    peptkit::testing::TempDir dir;
    SimulationOptions o;
    o.tracer_activity_mbq = {5.0, 5.0};  // two values, one tracer
    auto reader = make_memory_track_reader(circle(0.0, 50.0), "circle");
    // The output's folder does not exist: opening it first would be an OutputError.
    EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, o, dir.file("missing/rec.csv")),
                 ParameterError);
    o.tracer_activity_mbq.clear();
    EXPECT_THROW(record_tracks(forte(), *reader, {"circle"}, o, dir.file("missing/rec.csv")),
                 OutputError);
}

TEST(RecordTracks, TheProvenanceNamesTheTrackAndTheSeed) {
    peptkit::testing::TempDir dir;
    SimulationOptions o;
    o.seed = 11;
    auto reader = make_memory_track_reader(circle(0.0, 50.0), "circle");
    record_tracks(forte(), *reader, {"the-drum.h5"}, o, dir.file("rec.csv"));
    std::ifstream in(dir.file("rec.provenance.txt"));
    std::string all, line;
    while (std::getline(in, line)) all += line + "\n";
    EXPECT_NE(all.find("input: the-drum.h5\n"), std::string::npos) << all;
    EXPECT_NE(all.find("seed: 11;"), std::string::npos) << all;
    EXPECT_NE(all.find("tracers: 1\n"), std::string::npos) << all;
}

TEST(RecordTracks, SeveralFilesAreRecordedOverTheSpanTheyShare) {
    peptkit::testing::TempDir dir;
    const auto write_csv = [&](const std::string& name, double t0, double t1) {
        std::ofstream f(dir.file(name));
        f << "t,x,y,z\n";
        const TrackSamples s = circle(t0, t1);
        for (std::size_t i = 0; i < s.size(); ++i)
            f << s.t[i] << ',' << s.x[i] << ',' << s.y[i] << ',' << s.z[i] << '\n';
        return dir.file(name);
    };
    const std::vector<std::string> files = {write_csv("a.csv", 0.0, 150.0),
                                            write_csv("b.csv", 50.0, 300.0)};
    auto reader = open_combined_track_reader(files);
    const RecordedTracks r =
        record_tracks(forte(), *reader, files, SimulationOptions{}, dir.file("rec.csv"));
    EXPECT_TRUE(r.trimmed);
    EXPECT_DOUBLE_EQ(r.shared_begin_ms, 50.0);
    EXPECT_DOUBLE_EQ(r.shared_end_ms, 150.0);
    EXPECT_EQ(r.simulation.tracers, 2u);
    const LorBlock lors = read_all_lors(dir.file("rec.csv"));
    ASSERT_EQ(lors.size(), r.simulation.lors);
    ASSERT_GT(lors.size(), 0u);
    EXPECT_GE(lors.t.front(), 50.0);
    EXPECT_LE(lors.t.back(), 150.0);
}

}  // namespace
