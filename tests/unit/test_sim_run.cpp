// A whole run of a small scenario: the H5MD file it writes holds the simulated state (read back
// against an independent Simulation advanced to the same step), opens in the core's track
// reader, and a run interrupted with a checkpoint and resumed writes the same file, value for
// value, as an uninterrupted one.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <string>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/observables.hpp"
#include "peptkit/sim/run.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"

using namespace peptkit;
using namespace peptkit::sim;

namespace {

const char* small_drum = R"(
[drum]
omega = 3.0
rotation = "ROTATION"
axial = "walls"
[[drum.section]]
shape = "polygon"
n = 6
circumradius = 0.012
width = 0.008
[particles]
fill = 0.4
[[particles.species]]
name = "large"
diameter = 0.003
volume_fraction = 0.5
tracers = 2
[[particles.species]]
name = "small"
diameter = 0.002
volume_fraction = 0.5
tracers = 1
[contact]
contact_time = 2.0e-4
[run]
settle = 0.05
duration = 0.06
dt = 1.0e-5
seed = 4
[output]
tracer_interval = 0.002
snapshot_interval = 0.02
observable_interval = 0.005
)";

Scenario scenario(const std::string& rotation) {
    std::string text = small_drum;
    text.replace(text.find("ROTATION"), 8, rotation);
    return parse_scenario(text, "small.toml");
}

std::string temp(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("peptkit_run_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

std::vector<double> values(const std::string& file, const std::string& path) {
    const h5::File f = h5::File::open(file);
    return h5::Dataset::open(f, path).read_all<double>();
}

const std::vector<std::string> series = {
    "/particles/tracers/position/value", "/particles/tracers/position/time",
    "/particles/tracers/velocity/value", "/particles/all/position/value",
    "/observables/kinetic_energy/value", "/observables/kinetic_energy_by_species/value",
    "/observables/centre_of_mass/value", "/observables/section_count/value"};

}  // namespace

TEST(SimRun, FileHoldsTheSimulatedStateInTheLabFrame) {
    for (const std::string rotation : {"gravity", "walls"}) {
        const Scenario s = scenario(rotation);
        const std::string out = temp(rotation + ".h5");
        RunOptions o;
        o.output = out;
        const RunSummary sum = run_scenario(s, o);
        EXPECT_EQ(sum.tracer_records, 31);  // t = 0, 2, ..., 60 ms
        EXPECT_EQ(sum.snapshots, 4);
        EXPECT_EQ(sum.observable_records, 13);

        Simulation sim(s);
        sim.advance(sim.total_steps());
        const double t = sim.time();
        EXPECT_NEAR(t, 0.06, 1e-12);
        const std::vector<double> pos = values(out, "/particles/tracers/position/value");
        ASSERT_EQ(pos.size(), 31u * 3 * 3);
        const ZRotation to_lab = sim.motion().to_lab(t);
        for (std::size_t k = 0; k < 3; ++k) {
            const Vec3 x = to_lab(sim.particles().position.col(sim.tracers()[k])) * 1e3;
            for (int a = 0; a < 3; ++a) {
                EXPECT_EQ(pos[30 * 9 + 3 * k + static_cast<std::size_t>(a)], x[a]) << rotation;
            }
        }
        const Observables obs = observe(sim);
        EXPECT_EQ(values(out, "/observables/kinetic_energy/value").back(), obs.kinetic_energy);
        // Every particle is counted in the drum's one section.
        const std::vector<double> count = values(out, "/observables/section_count/value");
        EXPECT_EQ(count[count.size() - 2] + count.back(),
                  static_cast<double>(sim.particles().size()));

        // The core's track reader takes the file as a track: ms and mm.
        auto reader = open_track_reader(out, {});
        EXPECT_EQ(reader->tracers(), 3u);
        std::filesystem::remove(out);
    }
}

TEST(SimRun, ResumedRunEqualsUninterruptedOne) {
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        const Scenario s = scenario("walls");
        const std::string whole = temp("whole.h5"), resumed = temp("resumed.h5"),
                          check = temp("check.h5");
        RunOptions o;
        o.output = whole;
        run_scenario(s, o);

        std::atomic<bool> stop{false};
        RunOptions first;
        first.output = resumed;
        first.checkpoint = check;
        first.stop = &stop;
        // Stop in the middle of the recording, off any record's step.
        first.after_block = [&stop](std::int64_t step, std::int64_t) {
            if (step >= 5000 + 3123) stop = true;
        };
        EXPECT_THROW(run_scenario(s, first), Interrupted);
        EXPECT_FALSE(std::filesystem::exists(resumed));
        ASSERT_TRUE(std::filesystem::exists(check));

        RunOptions second;
        second.output = resumed;
        second.resume = check;
        run_scenario(checkpoint_scenario(check), second);
        for (const std::string& path : series) {
            EXPECT_EQ(values(whole, path), values(resumed, path)) << path << ", " << threads;
        }
        for (const auto& f : {whole, resumed, check}) std::filesystem::remove(f);
    }
    omp_set_num_threads(2);
}
