// The Letter's observables from real runs of the DEM (run.hpp) through the analysis, at CI size:
// - a small pentagon drum (315 beads of 3 mm in a 25 mm pentagon, periodic, a revolution a
//   second; contacts of 2 ms stepped at t_c / 50, as the Letter's at 0.5 ms) for two revolutions:
//   the spectrum of its E(t) peaks at 5 f_rot, the five avalanches of a revolution (the Letter's
//   Fig. 3), within the resolution 1 / T;
// - a small composite drum (a pentagon and a pentagram section of 8 mm, 4 and 2.5 mm beads):
//   the counts per section of /observables/section_count, the analysis' own from the snapshots
//   and a count by hand of the snapshot written, here, all agree.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim/run.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim_analysis/analysis_run.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::sim_analysis;

const char* small_pentagon = R"(
[drum]
omega = 6.283185307179586
rotation = "gravity"
axial = "periodic"
[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.025
width = 0.01
[particles]
fill = 0.5
packing = 0.6
[[particles.species]]
name = "glass"
diameter = 0.003
spread = 0.05
volume_fraction = 1.0
tracers = 1
[contact]
contact_time = 2.0e-3
restitution = 0.8
friction = 0.5
wall_friction = 0.5
[run]
settle = 0.3
duration = 2.0
dt = 4.0e-5
seed = 3
[output]
tracer_interval = 0.1
snapshot_interval = 0.0
observable_interval = 0.005
)";

const char* small_composite = R"(
[drum]
omega = 6.283185307179586
rotation = "gravity"
axial = "walls"
[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.025
width = 0.008
[[drum.section]]
shape = "star"
n = 5
m = 2
circumradius = 0.025
width = 0.008
[particles]
fill = 0.5
packing = 0.6
[[particles.species]]
name = "large"
diameter = 0.004
volume_fraction = 0.5
tracers = 1
[[particles.species]]
name = "small"
diameter = 0.0025
volume_fraction = 0.5
tracers = 1
[contact]
contact_time = 1.0e-3
restitution = 0.8
friction = 0.5
wall_friction = 0.5
[run]
settle = 0.15
duration = 0.2
dt = 2.0e-5
seed = 5
[output]
tracer_interval = 0.05
snapshot_interval = 0.1
observable_interval = 0.01
)";

}  // namespace

// Heavy: 5 s in Release, 80 s under the sanitizers, over code the other tests run too (the DEM,
// the analysis), so the sanitizer pass leaves it out (tests/CMakeLists.txt).
TEST(HeavySimAnalysisLetter, SmallPentagonEnergyPeaksAtFiveTimesTheRotationFrequency) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("pentagon.h5");
    sim::RunOptions o;
    o.output = path;
    sim::run_scenario(sim::parse_scenario(small_pentagon, "small_pentagon.toml"), o);
    // The first 0.2 s left out: the bed starting from rest, before it flows.
    AnalysisOptions a;
    a.start = 0.2;
    const Analysis r = analyse_run(path, a);
    EXPECT_EQ(r.order, 5);
    const double resolution = r.spectrum.resolution / r.f_rot;  // 1 / 1.8 revolutions
    EXPECT_NEAR(resolution, 1.0 / 1.805, 1e-9);
    // Measured: 5.08 f_rot.
    EXPECT_NEAR(r.spectrum.dominant / r.f_rot, 5.0, resolution);
    // The model follows the five avalanches (measured r = 0.76 with the total energy).
    ASSERT_TRUE(r.fit);
    EXPECT_GT(r.fit->correlation, 0.5);
}

TEST(SimAnalysisLetter, SmallCompositeSectionCountsAgreeWithAHandCount) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("composite.h5");
    sim::RunOptions o;
    o.output = path;
    sim::run_scenario(sim::parse_scenario(small_composite, "small_composite.toml"), o);
    const Analysis r = analyse_run(path, {});
    const SegregationSeries& g = r.segregation;
    ASSERT_EQ(g.time.size(), 3u);  // t = 0, 0.1, 0.2 s
    ASSERT_EQ(g.sections, 2u);

    // By hand, from the file: the last snapshot's z (mm, the lab's z is the drum's) and each
    // bead's species; the pentagon from z = 0 to 8 mm, the pentagram from 8 to 16 mm.
    const h5::File f = h5::File::open(path);
    const h5::Dataset pos = h5::Dataset::open(f, "/particles/all/position/value");
    const std::size_t n = pos.shape()[1];
    std::vector<double> x(3 * n);
    pos.read_rows(2, 1, x.data());
    const std::vector<std::int64_t> species =
        h5::Dataset::open(f, "/particles/all/species").read_all<std::int64_t>();
    std::vector<double> hand(4, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double z = x[3 * i + 2];
        EXPECT_GT(z, 0.0);
        EXPECT_LT(z, 16.0);
        hand[(z < 8.0 ? 0 : 2) + static_cast<std::size_t>(species[i])] += 1.0;
    }
    // The observables' record at the same step (every 10 ms: record 20 is t = 0.2 s).
    const std::vector<std::int64_t> steps =
        h5::Dataset::open(f, "/observables/section_count/step").read_all<std::int64_t>();
    const std::vector<std::int64_t> snapshot_steps =
        h5::Dataset::open(f, "/particles/all/position/step").read_all<std::int64_t>();
    ASSERT_EQ(steps[20], snapshot_steps[2]);
    std::vector<double> observed(4);
    h5::Dataset::open(f, "/observables/section_count/value").read_rows(20, 1, observed.data());
    EXPECT_EQ(observed, hand);
    EXPECT_EQ(std::vector<double>(g.count.begin() + 8, g.count.end()), hand);
    EXPECT_EQ(hand[0] + hand[1] + hand[2] + hand[3], static_cast<double>(n));
    EXPECT_GT(hand[0] * hand[1] * hand[2] * hand[3], 0.0);  // both sizes in both sections
    EXPECT_EQ(g.frames_compared, 3u);
    EXPECT_EQ(g.frames_differing, 0u);
    // R(t) / R(0) of the pentagon from those counts.
    std::vector<double> first(4);
    h5::Dataset::open(f, "/observables/section_count/value").read_rows(0, 1, first.data());
    EXPECT_NEAR(g.number_ratio[2], (hand[0] / hand[1]) / (first[0] / first[1]), 1e-12);
}
