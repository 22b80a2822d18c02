// The recording-time study (record_time.hpp) against maps made the ordinary way: pept-fields'
// run_fields on the same locations files, or on files cut by hand. At the study's whole set (every
// recording, the whole time) the map is the reference itself (L1 = 0, r = 1); a point of k
// tracers and time T is the map of the first k files of each species cut by hand to T; the
// shortest time from which L1 stays under a threshold, on a study of known L1; the table and the
// chart; the clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/fields/fields_run.hpp"
#include "peptkit/studies/record_time.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
namespace studies = peptkit::studies;

// A tracer on a circle of radius r (mm) about the z axis at height z, a turn per `period` ms,
// sampled every 5 ms from t0 to t1 (ms), written as a pept-locate locations file; only the
// samples with t <= cut_at when given.
std::string circle(const peptkit::testing::TempDir& dir, const std::string& name, double r,
                   double z, double period, double t0, double t1, double cut_at = 1e300) {
    std::ofstream out(dir.file(name));
    out << "t,x,y,z,error\n";
    for (double t = t0; t <= t1 + 1e-9 && t <= cut_at; t += 5.0) {
        const double a = 2.0 * std::numbers::pi * t / period;
        out << t << "," << r * std::cos(a) << "," << r * std::sin(a) << "," << z << ",1\n";
    }
    return dir.file(name);
}

// The map run_fields makes of `species` (NAME=FILE texts) on the study's grid.
fields::FieldsFile ordinary_map(const peptkit::testing::TempDir& dir,
                                const std::vector<std::string>& species) {
    fields::FieldsRunOptions o;
    o.species = species;
    o.output = dir.file("map.h5");
    o.bounds = fields::Bounds{{-40.0, -40.0, -10.0}, {40.0, 40.0, 10.0}};
    o.cell = 4.0;
    o.small = "small";
    o.threads = 1;
    OutputGroup outputs;  // never committed: the map is taken from the summary
    return fields::run_fields(o, outputs).result;
}

const fields::FieldDifference& entry(const studies::RecordTimePoint& p, const std::string& f) {
    const fields::FieldDifference* d = p.find(f);
    if (d == nullptr) throw std::runtime_error("no entry " + f);
    return *d;
}

struct Files {
    std::string small1, small2, large1, large2;
};

Files four_recordings(const peptkit::testing::TempDir& dir) {
    return {circle(dir, "s1.csv", 10.0, -6.0, 1000.0, 0.0, 2000.0),
            circle(dir, "s2.csv", 30.0, 2.0, 800.0, 500.0, 2500.0),  // a later start
            circle(dir, "l1.csv", 20.0, 6.0, 1200.0, 0.0, 2000.0),
            circle(dir, "l2.csv", 35.0, -2.0, 900.0, 0.0, 2000.0)};
}

studies::RecordTimeOptions options_for(const Files& f) {
    studies::RecordTimeOptions o;
    for (const auto& [name, file] : std::vector<std::pair<std::string, std::string>>{
             {"small", f.small1}, {"large", f.large1}, {"small", f.small2}, {"large", f.large2}})
        o.recordings.push_back({name, file, std::nullopt});
    o.small = "small";
    o.threads = 1;
    return o;
}

TEST(StudiesRecordTime, TheWholeSetIsTheReferenceItself) {
    peptkit::testing::TempDir dir;
    const Files f = four_recordings(dir);
    const fields::FieldsFile reference = ordinary_map(
        dir, {"small=" + f.small1, "large=" + f.large1, "small=" + f.small2, "large=" + f.large2});
    studies::RecordTimeOptions o = options_for(f);
    o.tracer_counts = {2};
    o.durations_ms = {2000.0};
    const studies::RecordTimeStudy s = studies::record_time(reference, o);
    ASSERT_EQ(s.points.size(), 1u);
    EXPECT_EQ(s.species, (std::vector<std::string>{"small", "large"}));
    EXPECT_EQ(s.recordings, (std::vector<std::size_t>{2, 2}));
    for (const char* field : {"fields/occupancy", "fields/phi_small", "profiles/z/phi_small",
                              "projections/zy/phi_small", "fields/speed"}) {
        SCOPED_TRACE(field);
        const fields::FieldDifference& d = entry(s.points[0], field);
        EXPECT_GT(d.cells, 0u);
        EXPECT_NEAR(d.l1, 0.0, 1e-12);
        EXPECT_NEAR(d.correlation, 1.0, 1e-9);
        EXPECT_EQ(s.points[0].coverage[static_cast<std::size_t>(&d - s.points[0].fields.data())],
                  1.0);
    }
}

TEST(StudiesRecordTime, APointIsTheMapOfItsFirstRecordingsCutByHand) {
    peptkit::testing::TempDir dir;
    const Files f = four_recordings(dir);
    studies::RecordTimeOptions o = options_for(f);
    o.tracer_counts = {1, 2};
    o.durations_ms = {700.0, 2000.0};
    // One tracer a species for 700 ms: the first small and large recordings, each from its own
    // start (both at 0 here), cut by hand at 700 ms.
    const fields::FieldsFile one = ordinary_map(
        dir, {"small=" + circle(dir, "s1cut.csv", 10.0, -6.0, 1000.0, 0.0, 2000.0, 700.0),
              "large=" + circle(dir, "l1cut.csv", 20.0, 6.0, 1200.0, 0.0, 2000.0, 700.0)});
    const studies::RecordTimeStudy a = studies::record_time(one, o);
    ASSERT_EQ(a.points.size(), 4u);
    EXPECT_EQ(a.points[0].tracers, 1u);
    EXPECT_EQ(a.points[0].duration_ms, 700.0);
    EXPECT_NEAR(entry(a.points[0], "fields/occupancy").l1, 0.0, 1e-12);
    EXPECT_NEAR(entry(a.points[0], "fields/phi_small").l1, 0.0, 1e-12);
    EXPECT_GT(entry(a.points[1], "fields/occupancy").l1, 1e-6);  // 1 tracer, 2000 ms: not it
    // Two tracers a species for 700 ms: the second small recording starts at 500 ms, so it is
    // cut at 1200 ms.
    const fields::FieldsFile two = ordinary_map(
        dir, {"small=" + dir.file("s1cut.csv"), "large=" + dir.file("l1cut.csv"),
              "small=" + circle(dir, "s2cut.csv", 30.0, 2.0, 800.0, 500.0, 2500.0, 1200.0),
              "large=" + circle(dir, "l2cut.csv", 35.0, -2.0, 900.0, 0.0, 2000.0, 700.0)});
    const studies::RecordTimeStudy b = studies::record_time(two, o);
    EXPECT_EQ(b.points[2].tracers, 2u);
    EXPECT_EQ(b.points[2].duration_ms, 700.0);
    EXPECT_NEAR(entry(b.points[2], "fields/occupancy").l1, 0.0, 1e-12);
    EXPECT_NEAR(entry(b.points[2], "profiles/z/phi_small").l1, 0.0, 1e-12);
    EXPECT_GT(entry(b.points[0], "fields/occupancy").l1, 1e-6);
    // One tracer a species saw fewer of the two tracers' cells: a coverage below 1 (phi_S is
    // NaN where neither species was seen; the occupancy is 0 there, and covers every cell).
    const fields::FieldDifference& d = entry(b.points[0], "fields/phi_small");
    const double coverage =
        b.points[0].coverage[static_cast<std::size_t>(&d - b.points[0].fields.data())];
    EXPECT_GT(coverage, 0.0);
    EXPECT_LT(coverage, 0.9);
}

TEST(StudiesRecordTime, DefaultCountsAndDurations) {
    peptkit::testing::TempDir dir;
    const Files f = four_recordings(dir);
    const fields::FieldsFile reference = ordinary_map(dir, {"small=" + f.small1});
    const studies::RecordTimeStudy s = studies::record_time(reference, options_for(f));
    EXPECT_EQ(s.tracer_counts, (std::vector<std::size_t>{1, 2}));
    // The shortest span: 2000 ms (every recording spans 2000 ms); 2000 / 32 ... 2000.
    ASSERT_EQ(s.durations_ms.size(), 6u);
    EXPECT_DOUBLE_EQ(s.durations_ms.front(), 62.5);
    EXPECT_DOUBLE_EQ(s.durations_ms.back(), 2000.0);
    EXPECT_EQ(s.points.size(), 12u);
}

// A study of known L1 for one field.
studies::RecordTimeStudy known(const std::vector<double>& l1) {
    studies::RecordTimeStudy s;
    s.tracer_counts = {1};
    for (std::size_t i = 0; i < l1.size(); ++i) {
        s.durations_ms.push_back(1000.0 * static_cast<double>(i + 1));
        studies::RecordTimePoint p;
        p.tracers = 1;
        p.duration_ms = s.durations_ms.back();
        p.fields.push_back({"fields/phi_small", "1", l1[i], l1[i], 0.5, 10});
        p.coverage.push_back(i == 0 && l1.size() == 3 ? 0.5 : 1.0);
        s.points.push_back(p);
    }
    return s;
}

TEST(StudiesRecordTime, TimeBelowIsWhereTheL1StaysUnderTheThreshold) {
    // Below at 2 s, above again at 3 s, below from 4 s on.
    const studies::RecordTimeStudy s = known({0.3, 0.04, 0.06, 0.03, 0.02});
    EXPECT_EQ(studies::time_below(s, "fields/phi_small", 1, 0.05), std::optional<double>(4000.0));
    EXPECT_EQ(studies::time_below(s, "fields/phi_small", 1, 0.5), std::optional<double>(1000.0));
    EXPECT_FALSE(studies::time_below(s, "fields/phi_small", 1, 0.01));  // never
    EXPECT_FALSE(studies::time_below(s, "fields/speed", 1, 0.05));      // not compared
    EXPECT_FALSE(studies::time_below(s, "fields/phi_small", 2, 0.05));  // no such count
    EXPECT_FALSE(studies::time_below(known({0.01, NAN}), "fields/phi_small", 1, 0.05));
    // Below at 1 s but half the cells seen: counted from 2 s.
    const studies::RecordTimeStudy half = known({0.01, 0.02, 0.03});
    EXPECT_EQ(studies::time_below(half, "fields/phi_small", 1, 0.05),
              std::optional<double>(2000.0));
    EXPECT_EQ(studies::time_below(half, "fields/phi_small", 1, 0.05, 0.5),
              std::optional<double>(1000.0));
}

TEST(StudiesRecordTime, TableAndChart) {
    const studies::RecordTimeStudy s = known({0.3, 0.04, 0.06});
    const std::string table = studies::record_time_table(s);
    EXPECT_EQ(table.substr(0, table.find('\n')),
              "tracers\tduration_s\ttracer_time_s\tlocations\tfield\tunit\tl1\tl2\tcorrelation\t"
              "cells\tcoverage");
    EXPECT_NE(table.find("\n1\t2\t2\t0\tfields/phi_small\t1\t0.04\t0.04\t0.5\t10\t1\n"),
              std::string::npos);
    const plot::Chart c = studies::record_time_chart(s, "fields/phi_small", 0.05);
    ASSERT_EQ(c.series.size(), 2u);  // one count, and the threshold
    EXPECT_EQ(c.series[0].y, (std::vector<double>{0.3, 0.04, 0.06}));
    EXPECT_EQ(c.series[0].x, (std::vector<double>{1.0, 2.0, 3.0}));  // s
    EXPECT_EQ(c.series[1].y, (std::vector<double>{0.05, 0.05}));
    EXPECT_THROW(studies::record_time_chart(s, "fields/speed", 0.05), ParameterError);
}

TEST(StudiesRecordTime, ClearErrors) {
    peptkit::testing::TempDir dir;
    const Files f = four_recordings(dir);
    const fields::FieldsFile reference = ordinary_map(dir, {"small=" + f.small1});
    studies::RecordTimeOptions o = options_for(f);
    auto message = [&](const studies::RecordTimeOptions& bad) {
        try {
            studies::record_time(reference, bad);
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    o.tracer_counts = {3};
    EXPECT_NE(message(o).find("3 tracers of a species, but no species has more than 2"),
              std::string::npos);
    o.tracer_counts = {0};
    EXPECT_NE(message(o).find("tracer counts: 0"), std::string::npos);
    o.tracer_counts = {};
    o.durations_ms = {-1.0};
    EXPECT_NE(message(o).find("durations: -1 ms"), std::string::npos);
    o.durations_ms = {};
    o.small = "medium";
    EXPECT_NE(message(o).find("small species 'medium'"), std::string::npos);
    EXPECT_NE(message(studies::RecordTimeOptions{}).find("recordings: none given"),
              std::string::npos);
}

}  // namespace
