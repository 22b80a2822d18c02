// The LIGGGHTS dump reader: a dump written by LIGGGHTS itself (tests/data/liggghts/fall.dump,
// made by fall.in: four beads in free fall) checked against the closed form, the unit
// conversion, the track view of one particle, detection by name and content, and bad dumps.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/track_reader.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::core;

const std::string fixture = std::string(PEPTKIT_SOURCE_DIR) + "/tests/data/liggghts/fall.dump";

using peptkit::testing::error_of;

// The beads of fall.in (SI) and free fall under g = 9.81 m/s^2 along -z.
struct Bead {
    std::int64_t id;
    int type;
    double d;
    double r0[3];
    double v0[3];
};
constexpr Bead beads[] = {
    {1, 1, 0.003, {0.010, 0.020, 0.080}, {0.0, 0.0, 0.0}},
    {2, 1, 0.003, {0.050, 0.050, 0.080}, {0.2, 0.0, 0.5}},
    {3, 2, 0.002, {0.080, 0.030, 0.060}, {0.0, -0.1, 0.0}},
    {4, 2, 0.002, {0.030, 0.080, 0.070}, {-0.1, 0.1, -0.2}},
};
constexpr double g = 9.81, dt = 1e-5;

// Position (mm) and velocity (mm/ms) of bead b at time t (s).
double position_mm(const Bead& b, int a, double t) {
    return 1e3 * (b.r0[a] + b.v0[a] * t - (a == 2 ? 0.5 * g * t * t : 0.0));
}
double velocity(const Bead& b, int a, double t) {
    return b.v0[a] - (a == 2 ? g * t : 0.0);
}

TEST(LiggghtsDump, FramesWrittenByLiggghtsMatchFreeFall) {
    LiggghtsDumpOptions o;
    o.timestep_s = dt;
    LiggghtsDumpReader r(fixture, o);
    DumpFrame f;
    int frames = 0;
    while (r.next(f)) {
        EXPECT_EQ(f.step, 500 * frames);
        const double t = static_cast<double>(f.step) * dt;
        EXPECT_NEAR(f.t, t * 1e3, 1e-12);  // ms, absolute: step x timestep
        for (int a = 0; a < 3; ++a) {
            EXPECT_DOUBLE_EQ(f.box_lo[a], 0.0);
            EXPECT_DOUBLE_EQ(f.box_hi[a], 100.0);  // 0.1 m
        }
        ASSERT_EQ(f.size(), 4u);
        ASSERT_TRUE(f.has_diameter);
        ASSERT_TRUE(f.has_velocity);
        for (const Bead& b : beads) {
            const std::ptrdiff_t i = f.find(b.id);
            ASSERT_GE(i, 0);
            const auto k = static_cast<std::size_t>(i);
            EXPECT_EQ(f.type[k], b.type);
            EXPECT_DOUBLE_EQ(f.diameter[k], b.d * 1e3);
            // LIGGGHTS writes 6 significant digits: 5e-8 m at most for these positions.
            EXPECT_NEAR(f.x[k], position_mm(b, 0, t), 1e-4) << "bead " << b.id << " t " << t;
            EXPECT_NEAR(f.y[k], position_mm(b, 1, t), 1e-4) << "bead " << b.id << " t " << t;
            EXPECT_NEAR(f.z[k], position_mm(b, 2, t), 1e-4) << "bead " << b.id << " t " << t;
            EXPECT_NEAR(f.vx[k], velocity(b, 0, t), 1e-6);
            EXPECT_NEAR(f.vy[k], velocity(b, 1, t), 1e-6);
            EXPECT_NEAR(f.vz[k], velocity(b, 2, t), 1e-6);
        }
        ++frames;
    }
    EXPECT_EQ(frames, 11);
    EXPECT_EQ(r.frames(), 11u);
    EXPECT_EQ(r.done(), r.total());
    // The last frame: bead 2 rose and fell back, 0.08 + 0.5 * 0.05 - 9.81 * 0.05^2 / 2 m.
    EXPECT_NEAR(position_mm(beads[1], 2, 0.05), 92.7375, 1e-9);
}

TEST(LiggghtsDump, OneParticleAsATrackThroughTheTrackReader) {
    TrackReaderOptions o;
    o.particle_id = 4;
    o.dump_timestep_s = dt;
    TrackSamples s = read_all_track(fixture, o);
    ASSERT_EQ(s.size(), 11u);
    EXPECT_EQ(s.tracers, 1u);
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double t = 500.0 * static_cast<double>(i) * dt;
        EXPECT_NEAR(s.t[i], 1e3 * t, 1e-12);
        EXPECT_NEAR(s.x[i], position_mm(beads[3], 0, t), 1e-4);
        EXPECT_NEAR(s.y[i], position_mm(beads[3], 1, t), 1e-4);
        EXPECT_NEAR(s.z[i], position_mm(beads[3], 2, t), 1e-4);
    }
    // In chunks of two samples, the same.
    auto r = open_track_reader(fixture, o);
    TrackSamples c;
    while (r->read(c, 2) > 0) {
    }
    EXPECT_EQ(c.t, s.t);
    EXPECT_EQ(c.z, s.z);
}

TEST(LiggghtsDump, TrackNeedsTheIdAndTheTimestep) {
    TrackReaderOptions o;
    o.dump_timestep_s = dt;
    EXPECT_NE(error_of([&] { open_track_reader(fixture, o); }).find("needs the id"),
              std::string::npos);
    o.particle_id = 9;
    EXPECT_NE(error_of([&] {
                  read_all_track(fixture, o);
              }).find("no frame of the dump (11 frames) holds the particle of id 9"),
              std::string::npos);
    o.particle_id = 1;
    o.dump_timestep_s.reset();
    const std::string e = error_of([&] { read_all_track(fixture, o); });
    EXPECT_NE(e.find(fixture + ":9: the frames give steps, not times"), std::string::npos) << e;
    EXPECT_NE(e.find("timestep"), std::string::npos);
    o.dump_timestep_s = -1.0;
    EXPECT_NE(error_of([&] { open_track_reader(fixture, o); }).find("positive number of seconds"),
              std::string::npos);
}

TEST(LiggghtsDump, DetectedByExtensionOrByTheFirstLine) {
    peptkit::testing::TempDir dir;
    std::ifstream in(fixture);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(is_liggghts_dump(fixture));
    EXPECT_TRUE(is_liggghts_dump(dir.write("run.liggghts", "anything")));
    EXPECT_TRUE(is_liggghts_dump(dir.write("run.LAMMPSTRJ", "anything")));
    const std::string by_content = dir.write("dump.fall", text.str());
    EXPECT_TRUE(is_liggghts_dump(by_content));
    EXPECT_TRUE(is_liggghts_dump(dir.write("dump.txt", text.str())));
    EXPECT_FALSE(is_liggghts_dump(dir.write("dump.csv", text.str())));  // CSV by its name
    EXPECT_FALSE(is_liggghts_dump(dir.write("track.txt", "t,x,y,z\n0,1,2,3\n")));
    EXPECT_FALSE(is_liggghts_dump(dir.write("sim.h5", text.str())));
    EXPECT_FALSE(is_liggghts_dump(dir.file("absent.fall")));
    // The track reader opens the file named by content as a dump.
    TrackReaderOptions o;
    o.particle_id = 1;
    o.dump_timestep_s = dt;
    EXPECT_EQ(read_all_track(by_content, o).size(), 11u);
}

// A small dump in memory: frames of `rows` lines under the ATOMS line `columns`.
std::string frame(long step, const std::string& columns, const std::vector<std::string>& rows,
                  long atoms = -1) {
    std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" +
                    std::to_string(atoms < 0 ? static_cast<long>(rows.size()) : atoms) +
                    "\nITEM: BOX BOUNDS pp ff ff\n-0.1 0.1\n0 0.2\n0 0.4\nITEM: ATOMS " + columns +
                    "\n";
    for (const auto& r : rows) s += r + "\n";
    return s;
}

std::vector<DumpFrame> read_dump(const std::string& text, LiggghtsDumpOptions o = {}) {
    if (!o.timestep_s) o.timestep_s = 2e-5;
    LiggghtsDumpReader r("mem.dump", text, o);
    std::vector<DumpFrame> frames;
    DumpFrame f;
    while (r.next(f)) frames.push_back(f);
    return frames;
}

TEST(LiggghtsDump, ColumnsByNameRadiusScaledAndUnsortedRows) {
    // Columns in another order, a radius instead of a diameter, no velocities, extra columns.
    auto f = read_dump(frame(10, "x y z radius type id fx",
                             {"0.01 0.02 0.03 0.001 2 7 5", "-0.01 0 0.04 0.0005 1 3 5"}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_DOUBLE_EQ(f[0].t, 10 * 2e-5 * 1e3);
    EXPECT_FALSE(f[0].has_velocity);
    EXPECT_TRUE(f[0].vx.empty());
    EXPECT_EQ(f[0].id, (std::vector<std::int64_t>{7, 3}));
    EXPECT_EQ(f[0].type, (std::vector<std::int32_t>{2, 1}));
    EXPECT_EQ(f[0].find(3), 1);
    EXPECT_EQ(f[0].find(5), -1);
    EXPECT_DOUBLE_EQ(f[0].diameter[0], 2.0);
    EXPECT_DOUBLE_EQ(f[0].diameter[1], 1.0);
    EXPECT_DOUBLE_EQ(f[0].x[1], -10.0);
    EXPECT_DOUBLE_EQ(f[0].z[1], 40.0);
    // Scaled coordinates: x = xlo + xs (xhi - xlo), in mm; box (-100, 100) x (0, 200) x (0, 400).
    f = read_dump(frame(0, "id type diameter xs ys zs vx vy vz", {"1 1 0.002 0.25 0.5 1 1 2 3"}));
    EXPECT_DOUBLE_EQ(f[0].x[0], -50.0);
    EXPECT_DOUBLE_EQ(f[0].y[0], 100.0);
    EXPECT_DOUBLE_EQ(f[0].z[0], 400.0);
    EXPECT_DOUBLE_EQ(f[0].vz[0], 3.0);  // m/s = mm/ms
    // A frame without atoms (before insertion), then one with; ITEM: TIME takes precedence.
    const std::string timed = "ITEM: UNITS\nsi\nITEM: TIME\n0.5\n";
    std::string text = frame(0, "id type diameter x y z", {});
    text += frame(100, "id type diameter x y z", {"1 1 0.002 0 0 0"});
    text.insert(text.find("ITEM: TIMESTEP\n100") + 19, timed);
    f = read_dump(text);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].size(), 0u);
    EXPECT_DOUBLE_EQ(f[1].t, 500.0);
    // Without a diameter, when none is needed.
    LiggghtsDumpOptions o;
    o.need_diameter = false;
    f = read_dump(frame(0, "id type x y z", {"1 1 0 0 0"}), o);
    EXPECT_FALSE(f[0].has_diameter);
}

TEST(LiggghtsDump, BadDumpsNameTheLine) {
    auto error = [](const std::string& text, LiggghtsDumpOptions o = {}) {
        return error_of([&] { read_dump(text, o); });
    };
    const std::string cols = "id type diameter x y z";
    const std::string good = frame(0, cols, {"1 1 0.002 0 0 0", "2 1 0.002 0.01 0 0"});
    // Truncated: the second frame ends after one of its two rows (the file has 21 lines).
    std::string truncated = good + good;
    truncated.replace(truncated.find("ITEM: TIMESTEP\n0", 10), 16, "ITEM: TIMESTEP\n5");
    truncated.resize(truncated.size() - std::string("2 1 0.002 0.01 0 0\n").size());
    EXPECT_NE(
        error(truncated).find("mem.dump:21: the file ends here, inside a frame: expected 2 rows"),
        std::string::npos)
        << error(truncated);
    // A frame cut before the rows and a new frame begun.
    std::string cut = frame(0, cols, {"1 1 0.002 0 0 0"}, 2) + good;
    EXPECT_NE(error(cut).find("mem.dump:11: expected 2 rows of atoms"), std::string::npos)
        << error(cut);
    // A missing column: the ATOMS line (line 9).
    EXPECT_NE(error(frame(0, "id type x y z", {"1 1 0 0 0"}))
                  .find("mem.dump:9: the ATOMS line lacks the column(s) diameter (or radius)"),
              std::string::npos);
    EXPECT_NE(error(frame(0, "id diameter x y", {"1 0.1 0 0"}))
                  .find("mem.dump:9: the ATOMS line names only some of the columns x y z"),
              std::string::npos);
    EXPECT_NE(error(frame(0, "id diameter x y z", {"1 0.1 0 0 0"}))
                  .find("lacks the column(s) type: found 'id diameter x y z'"),
              std::string::npos);
    EXPECT_NE(error(frame(0, "id type diameter x y z vx", {"1 1 0.1 0 0 0 0"}))
                  .find("mem.dump:9: the ATOMS line names only some of the velocity columns"),
              std::string::npos);
    // Non-numeric, wrong column count, non-integer id or type, bad diameter.
    EXPECT_NE(error(frame(0, cols, {"1 1 0.002 0 0 0", "2 1 0.002 abc 0 0"}))
                  .find("mem.dump:11: column 4: 'abc' is not a number"),
              std::string::npos);
    EXPECT_NE(error(frame(0, cols, {"1 1 0.002 0 0"}))
                  .find("mem.dump:10: expected 6 columns as the ATOMS line names, found 5"),
              std::string::npos);
    EXPECT_NE(error(frame(0, cols, {"1.5 1 0.002 0 0 0"})).find("mem.dump:10: id"),
              std::string::npos);
    EXPECT_NE(error(frame(0, cols, {"1 0 0.002 0 0 0"})).find("mem.dump:10: type"),
              std::string::npos);
    EXPECT_NE(error(frame(0, cols, {"1 1 0 0 0 0"})).find("mem.dump:10: diameter"),
              std::string::npos);
    EXPECT_NE(error(frame(0, cols, {"1 1 0.002 0 nan 0"})).find("mem.dump:10: column 5"),
              std::string::npos);
    // Repeated id; steps not increasing; wrong first line; unknown section; empty; units.
    EXPECT_NE(error(frame(0, cols, {"1 1 0.002 0 0 0", "1 1 0.002 0 0 0"}))
                  .find("mem.dump:11: the frame of step 0 (ending here) holds id 1 more than once"),
              std::string::npos);
    EXPECT_NE(error(good + good).find("mem.dump:13: step 0 does not follow step 0"),
              std::string::npos);
    EXPECT_NE(error("t,x,y,z\n0,1,2,3\n").find("mem.dump:1: expected 'ITEM: TIMESTEP'"),
              std::string::npos);
    std::string unknown = good;
    unknown.insert(unknown.find("ITEM: NUMBER"), "ITEM: BONDS\n");
    EXPECT_NE(error(unknown).find("mem.dump:3: unknown section 'ITEM: BONDS'"), std::string::npos);
    EXPECT_NE(error("").find("mem.dump: empty"), std::string::npos);
    EXPECT_NE(error("ITEM: TIMESTEP\nabc\n").find("mem.dump:2: expected the step"),
              std::string::npos);
    std::string cgs = good;
    cgs.insert(cgs.find("ITEM: NUMBER"), "ITEM: UNITS\ncgs\n");
    EXPECT_NE(error(cgs).find("mem.dump:4: units 'cgs'"), std::string::npos);
    // No atom count before the atoms; box bounds with a number missing.
    EXPECT_NE(error("ITEM: TIMESTEP\n0\nITEM: ATOMS id type diameter x y z\n")
                  .find("mem.dump:3: 'ITEM: ATOMS' before 'ITEM: NUMBER OF ATOMS'"),
              std::string::npos);
    std::string box = good;
    box.replace(box.find("0 0.2\n"), 6, "0\n");
    EXPECT_NE(error(box).find("mem.dump:7: expected 2 numbers (box bounds of axis y)"),
              std::string::npos);
}

}  // namespace
