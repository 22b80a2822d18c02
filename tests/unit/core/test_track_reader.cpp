// Track input of the scanner model: CSV and H5MD readers, interpolation, errors against a track.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/studies/track_error.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::core;
using peptkit::studies::track_error;
using peptkit::studies::TrackError;

using peptkit::testing::error_of;

TEST(ForwardTrack, CsvWithHeaderInAnyOrderAndExtraColumns) {
    auto r = make_csv_track_reader_from_memory(
        "mem.csv",
        "# a comment\n\nx, y, z, t, error\r\n1,2,3,0.5,9\n4 5 6 1.5 9\n\t7\t8\t9\t2.5\t9\n");
    TrackSamples s = read_all_track(*r);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.t, (std::vector<double>{0.5, 1.5, 2.5}));
    EXPECT_EQ(s.x, (std::vector<double>{1, 4, 7}));
    EXPECT_EQ(s.z, (std::vector<double>{3, 6, 9}));
    EXPECT_EQ(s.tracers, 1u);
}

TEST(ForwardTrack, CsvErrorsNameTheLine) {
    auto read = [](const std::string& text) {
        return error_of([&] {
            auto r = make_csv_track_reader_from_memory("bad.csv", text);
            read_all_track(*r);
        });
    };
    EXPECT_NE(
        read("0,1,2,3\n").find("bad.csv:1: expected a header line naming the columns t,x,y,z"),
        std::string::npos);
    EXPECT_NE(read("t,x,y\n0,1,2\n").find("bad.csv:1: expected a header"), std::string::npos);
    EXPECT_NE(
        read("t,x,y,z\n0,1,2,3\n1,abc,2,3\n").find("bad.csv:3: column 2: 'abc' is not a number"),
        std::string::npos);
    EXPECT_NE(read("t,x,y,z\n0,1,2,3\n1,2,3\n").find("bad.csv:3: expected 4 columns"),
              std::string::npos);
    EXPECT_NE(read("t,x,y,z\n0,1,2,3\n2,1,2,3\n1,1,2,3\n").find("bad.csv:4: time goes backwards"),
              std::string::npos);
    EXPECT_NE(read("t,x,y,z\n0,nan,2,3\n").find("bad.csv:2:"), std::string::npos);
    EXPECT_NE(read("").find("bad.csv: empty: expected a header line"), std::string::npos);
    EXPECT_NE(error_of([] { open_track_reader("/nonexistent/track.csv"); }).find("cannot open"),
              std::string::npos);
    EXPECT_NE(error_of([] { open_track_reader("track.dat"); }).find("unknown track format"),
              std::string::npos);
}

// A hand-made H5MD track with P tracers, as docs/formats.md describes `sim-tracer run` output.
void write_h5md(const std::string& path, std::size_t T, std::size_t P, const char* unit = "mm",
                bool backwards = false) {
    auto f = h5::File::create(path);
    std::vector<double> pos(T * P * 3), time(T);
    for (std::size_t i = 0; i < T; ++i) {
        time[i] = backwards && i == 3 ? 0.0 : 2.0 * static_cast<double>(i);
        for (std::size_t k = 0; k < P; ++k) {
            for (std::size_t c = 0; c < 3; ++c) {
                pos[(i * P + k) * 3 + c] = 100.0 * static_cast<double>(k) + 10.0 * c + i;
            }
        }
    }
    f.create_group("/h5md");
    auto v = h5::Dataset::write(f, "/particles/tracers/position/value", {T, P, 3}, pos);
    v.set_attribute("unit", unit);
    auto t = h5::Dataset::write(f, "/particles/tracers/position/time", {T}, time);
    t.set_attribute("unit", "ms");
}

TEST(ForwardTrack, H5mdEveryTracerOrTheChosenOnes) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("sim.h5");
    write_h5md(path, 10, 3);
    TrackSamples all = read_all_track(path);
    ASSERT_EQ(all.tracers, 3u);
    ASSERT_EQ(all.size(), 10u);
    EXPECT_EQ(all.t[4], 8.0);
    EXPECT_EQ(all.x[4 * 3 + 2], 204.0);  // sample 4, tracer 2, x
    EXPECT_EQ(all.z[4 * 3 + 1], 124.0);
    TrackReaderOptions one;
    one.tracers = {1};
    TrackSamples t1 = read_all_track(path, one);
    ASSERT_EQ(t1.tracers, 1u);
    EXPECT_EQ(t1.y[5], 115.0);
    // Two of them, in the order asked for: tracer 2 first, then tracer 0.
    TrackReaderOptions two;
    two.tracers = {2, 0};
    TrackSamples t20 = read_all_track(path, two);
    ASSERT_EQ(t20.tracers, 2u);
    ASSERT_EQ(t20.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(t20.x[i * 2 + 0], all.x[i * 3 + 2]);
        EXPECT_EQ(t20.z[i * 2 + 1], all.z[i * 3 + 0]);
    }
    // Read in small pieces: the same samples.
    auto r = open_track_reader(path);
    TrackSamples pieces;
    pieces.tracers = r->tracers();
    while (r->read(pieces, 3) > 0) {
    }
    EXPECT_EQ(pieces.x, all.x);
    one.tracers = {3};
    EXPECT_NE(error_of([&] { open_track_reader(path, one); }).find("tracers 0..2"),
              std::string::npos);
    two.tracers = {0, 5};
    EXPECT_NE(error_of([&] {
                  open_track_reader(path, two);
              }).find("tracer 5: the file holds tracers 0..2"),
              std::string::npos);
}

TEST(ForwardTrack, H5mdRefusesWhatIsNotAnH5mdTrack) {
    peptkit::testing::TempDir dir;
    const std::string lors = dir.file("lors.h5");
    {
        auto f = h5::File::create(lors);
        h5::Dataset::write(f, "/lors", {2, 7}, std::vector<double>(14, 0.0));
    }
    const std::string e = error_of([&] { open_track_reader(lors); });
    EXPECT_NE(e.find(lors + ": not an H5MD track: no /particles/tracers/position/value"),
              std::string::npos)
        << e;
    const std::string m = dir.file("metres.h5");
    write_h5md(m, 5, 1, "m");
    EXPECT_NE(error_of([&] { open_track_reader(m); }).find("unit 'm', expected 'mm'"),
              std::string::npos);
    const std::string b = dir.file("back.h5");
    write_h5md(b, 6, 1, "mm", true);
    EXPECT_NE(error_of([&] { read_all_track(b); }).find("row 3: time goes backwards"),
              std::string::npos);
    const std::string text = dir.write("text.h5", "not hdf5 at all");
    EXPECT_NE(error_of([&] { open_track_reader(text); }).find("not a readable HDF5 file"),
              std::string::npos);
}

TEST(ForwardTrack, InterpolationAndErrorAgainstATrack) {
    TrackSamples s;
    s.push_back(0.0, 0.0, 0.0, 0.0);
    s.push_back(10.0, 10.0, 0.0, 0.0);
    s.push_back(20.0, 10.0, 20.0, 0.0);
    std::size_t hint = 0;
    double x, y, z;
    track_position_at(s, 0, 5.0, hint, x, y, z);
    EXPECT_DOUBLE_EQ(x, 5.0);
    track_position_at(s, 0, 15.0, hint, x, y, z);
    EXPECT_DOUBLE_EQ(y, 10.0);
    track_position_at(s, 0, -5.0, hint, x, y, z);  // clamped
    EXPECT_DOUBLE_EQ(x, 0.0);
    track_position_at(s, 0, 25.0, hint, x, y, z);
    EXPECT_DOUBLE_EQ(y, 20.0);

    peptkit::core::LocationBlock locs;
    for (double t : {2.0, 12.0, 18.0}) {
        hint = 0;
        track_position_at(s, 0, t, hint, x, y, z);
        locs.push_back(t, x + 3.0, y, z + 4.0, 0.0);  // 3 mm off along x, 4 mm along z: 5 mm
    }
    locs.push_back(30.0, 0.0, 0.0, 0.0, 0.0);  // after the track's end
    const TrackError e = track_error(locs, s);
    EXPECT_EQ(e.compared, 3u);
    EXPECT_EQ(e.skipped, 1u);
    EXPECT_NEAR(e.rms, 5.0, 1e-12);
    EXPECT_NEAR(e.median, 5.0, 1e-12);
    EXPECT_NEAR(e.bias[0], 3.0, 1e-12);
    EXPECT_NEAR(e.bias[2], 4.0, 1e-12);
}

TEST(ForwardTrack, TrackErrorPerAxisSeparatesScatterFromBias) {
    TrackSamples s;
    s.push_back(0.0, 0.0, 0.0, 0.0);
    s.push_back(10.0, 10.0, 0.0, 0.0);
    peptkit::core::LocationBlock locs;
    // x errs by +1, -1, +1, -1 (no bias, RMS 1), y by 0.5 each time (bias = RMS = 0.5), z by
    // +3, -1, +3, -1 (bias 1, RMS sqrt(5)).
    const double dx[] = {1.0, -1.0, 1.0, -1.0}, dz[] = {3.0, -1.0, 3.0, -1.0};
    for (int i = 0; i < 4; ++i) {
        const double t = 1.0 + 2.0 * i;
        locs.push_back(t, t + dx[i], 0.5, dz[i], 0.0);
    }
    const TrackError e = track_error(locs, s);
    ASSERT_EQ(e.compared, 4u);
    EXPECT_NEAR(e.bias[0], 0.0, 1e-12);
    EXPECT_NEAR(e.rms_axis[0], 1.0, 1e-12);
    EXPECT_NEAR(e.bias[1], 0.5, 1e-12);
    EXPECT_NEAR(e.rms_axis[1], 0.5, 1e-12);
    EXPECT_NEAR(e.bias[2], 1.0, 1e-12);
    EXPECT_NEAR(e.rms_axis[2], std::sqrt(5.0), 1e-12);
    // The 3D RMS is the root of the sum of the squared per-axis ones.
    EXPECT_NEAR(e.rms * e.rms,
                e.rms_axis[0] * e.rms_axis[0] + e.rms_axis[1] * e.rms_axis[1] +
                    e.rms_axis[2] * e.rms_axis[2],
                1e-12);
}

TEST(ForwardTrack, APeptLocateLocationsFileIsATrack) {
    peptkit::testing::TempDir dir;
    const std::string p =
        dir.write("loc.csv", "t,x,y,z,error\n0,1,2,3,0.5\n1,2,3,4,0.5\n2,3,4,5,0.5\n");
    TrackSamples s = read_all_track(p);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s.z[2], 5.0);
}

}  // namespace
