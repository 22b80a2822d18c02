// The simulation's H5MD output: the layout of docs/formats.md, SI in and mm/ms out, and the
// tracer tracks read back by the core's track reader (as `sim-tracer lors` reads them).
#include <gtest/gtest.h>

#include <cmath>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/sim/h5md_file.hpp"
#include "peptkit/sim/units.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::core::h5::Dataset;
using peptkit::core::h5::File;
namespace sim = peptkit::sim;

// Two tracers on circles of radius 0.03 m and 0.05 m at 10 revolutions per second, recorded every
// 1 ms for 0.1 s; positions in m, as the DEM holds them.
std::string write_tracers(const peptkit::testing::TempDir& dir, std::size_t steps = 101) {
    const std::string path = dir.file("sim.h5");
    sim::H5mdFile out(path, "test");
    sim::H5mdParticles p;
    p.species = {0, 1};
    p.diameter_m = {0.004, 0.0025};
    p.id = {17, 42};
    p.periodic = {false, false, true};
    out.add_particles("tracers", p);
    out.set_parameters({"large", "small"}, {0.004, 0.0025}, "[drum]\nomega = 1.0\n");
    auto& pos = out.add_series("/particles/tracers/position", {2, 3}, "mm", sim::mm_per_m, 16);
    auto& vel = out.add_series("/particles/tracers/velocity", {2, 3}, "mm ms-1",
                               sim::mm_per_ms_per_m_per_s, 16);
    for (std::size_t i = 0; i < steps; ++i) {
        const double t = 1e-3 * static_cast<double>(i), w = 20 * M_PI, a = w * t;
        const double r[2] = {0.03, 0.05};
        std::vector<double> x, v;
        for (double rk : r) {
            x.insert(x.end(), {rk * std::cos(a), rk * std::sin(a), 0.01});
            v.insert(v.end(), {-w * rk * std::sin(a), w * rk * std::cos(a), 0.0});
        }
        pos.append(static_cast<std::int64_t>(100 * i), t, x);
        vel.append(static_cast<std::int64_t>(100 * i), t, v);
    }
    out.commit();
    return path;
}

TEST(SimH5md, TracersReadBackAsATrackInMillimetresAndMilliseconds) {
    peptkit::testing::TempDir dir;
    const std::string path = write_tracers(dir);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"sim.h5"}));
    const peptkit::core::TrackSamples all = peptkit::core::read_all_track(path);
    ASSERT_EQ(all.tracers, 2u);
    ASSERT_EQ(all.size(), 101u);
    EXPECT_DOUBLE_EQ(all.t[50], 50.0);             // ms
    EXPECT_NEAR(all.x[50 * 2 + 1], -50.0, 1e-12);  // tracer 1 at half a turn: (-50, 0) mm
    EXPECT_NEAR(all.y[25 * 2 + 0], 30.0, 1e-12);   // tracer 0 at a quarter turn
    EXPECT_DOUBLE_EQ(all.z[7], 10.0);
    peptkit::core::TrackReaderOptions one;
    one.tracers = {1};
    const peptkit::core::TrackSamples t1 = peptkit::core::read_all_track(path, one);
    EXPECT_NEAR(t1.x[0], 50.0, 1e-12);
}

TEST(SimH5md, LayoutAttributesAndUnits) {
    peptkit::testing::TempDir dir;
    const File f = File::open(write_tracers(dir));
    const auto h5md = f.open_group("/h5md");
    EXPECT_EQ(h5md.numeric_attribute<std::int32_t>("version"), (std::vector<std::int32_t>{1, 1}));
    EXPECT_EQ(f.open_group("/h5md/author").string_attribute("name"), "test");
    EXPECT_EQ(f.open_group("/h5md/creator").string_attribute("name"), "peptkit");
    const auto box = f.open_group("/particles/tracers/box");
    EXPECT_EQ(box.numeric_attribute<std::int32_t>("dimension"), (std::vector<std::int32_t>{3}));
    const auto value = Dataset::open(f, "/particles/tracers/position/value");
    EXPECT_EQ(value.shape(), (std::vector<hsize_t>{101, 2, 3}));
    EXPECT_EQ(value.string_attribute("unit"), "mm");
    EXPECT_EQ(Dataset::open(f, "/particles/tracers/position/time").string_attribute("unit"), "ms");
    const auto step = Dataset::open(f, "/particles/tracers/position/step").read_all<std::int64_t>();
    ASSERT_EQ(step.size(), 101u);
    EXPECT_EQ(step[100], 10000);
    const auto vel = Dataset::open(f, "/particles/tracers/velocity/value");
    EXPECT_EQ(vel.string_attribute("unit"), "mm ms-1");
    // Speed omega r (m/s = mm/ms) of tracer 1.
    const auto v = vel.read_all<double>();
    EXPECT_NEAR(std::hypot(v[3], v[4]), 20 * M_PI * 0.05, 1e-12);
    EXPECT_EQ(Dataset::open(f, "/particles/tracers/id").read_all<std::int64_t>(),
              (std::vector<std::int64_t>{17, 42}));
    EXPECT_EQ(Dataset::open(f, "/particles/tracers/species").read_all<std::int32_t>(),
              (std::vector<std::int32_t>{0, 1}));
    EXPECT_EQ(Dataset::open(f, "/particles/tracers/diameter").read_all<double>(),
              (std::vector<double>{4.0, 2.5}));
    EXPECT_EQ(Dataset::open(f, "/parameters/species_name").read_strings(),
              (std::vector<std::string>{"large", "small"}));
    EXPECT_EQ(f.open_group("/parameters").string_attribute("scenario"), "[drum]\nomega = 1.0\n");
}

TEST(SimH5md, UncommittedLeavesNothingAndBadRecordsAreRefused) {
    peptkit::testing::TempDir dir;
    {
        sim::H5mdFile out(dir.file("x.h5"), "test");
        auto& s = out.add_series("/observables/kinetic_energy", {}, "J", 1.0);
        s.append(0, 0.0, std::vector<double>{1.0});
        EXPECT_THROW(s.append(1, 0.001, std::vector<double>{1.0, 2.0}),
                     peptkit::core::ParameterError);
        sim::H5mdParticles bad;
        bad.species = {0, 1};
        bad.diameter_m = {0.004};
        EXPECT_THROW(out.add_particles("all", bad), peptkit::core::ParameterError);
    }
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
