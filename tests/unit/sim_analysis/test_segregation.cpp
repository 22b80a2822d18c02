// The segregation series (segregation_series.hpp, section_table.hpp) of synthetic runs whose
// beads move in a known way: the axial centres of mass (mass-weighted, d^3) and their drift per
// revolution, the counts per section, R(t) / R(0) and the radial index, recovered exactly (to
// rounding) against sums written here; the snapshots' counts agree with the observables' and a
// wrong count in the observables is found; the fallbacks of a file written before the section
// names (the simulation's own writer) and of one without snapshots. A bead's section is the one
// the simulation's drum (section_drum.hpp) gives it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/section_drum.hpp"
#include "peptkit/sim_analysis/run_file.hpp"
#include "peptkit/sim_analysis/section_table.hpp"
#include "peptkit/sim_analysis/segregation_series.hpp"
#include "synthetic_run_file.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::sim_analysis;
using peptkit::testing::CompositeTruth;
using peptkit::testing::SyntheticRun;

// The counts (F, 2, 2) of the run's snapshots, by hand: below z = `junction` the first section.
std::vector<double> hand_counts(const SyntheticRun& r, double junction) {
    const std::size_t n = r.species.size();
    std::vector<double> out;
    for (std::size_t f = 0; f < r.snapshot_time_ms.size(); ++f) {
        std::vector<double> c(4, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const int section = r.position_mm[(f * n + i) * 3 + 2] < junction ? 0 : 1;
            c[static_cast<std::size_t>(2 * section + r.species[i])] += 1.0;
        }
        out.insert(out.end(), c.begin(), c.end());
    }
    return out;
}

}  // namespace

TEST(SimAnalysisSegregation, SectionsAreTheSimulationsDrums) {
    // The analysis' section of a z against the simulation's own (SectionDrum::section_of) for
    // the composite drum with end walls and periodic, at random z inside and outside the drum.
    for (const char* axial : {"walls", "periodic"}) {
        std::string text = peptkit::testing::composite_scenario();
        text.replace(text.find("axial = \"walls\""), 15, std::string("axial = \"") + axial + "\"");
        const peptkit::sim::Scenario s = peptkit::sim::parse_scenario(text, "composite.toml");
        const SectionTable table = sections_of_scenario(s);
        ASSERT_EQ(table.size(), 2u);
        EXPECT_EQ(table.names, (std::vector<std::string>{"section0", "section1"}));
        EXPECT_DOUBLE_EQ(table.bounds[1][0], 8.0);
        EXPECT_DOUBLE_EQ(table.bounds[1][1], 16.0);
        const peptkit::sim::SectionDrum drum(s.drum);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> z(-40.0, 40.0);
        for (int k = 0; k < 10000; ++k) {
            const double zmm = z(rng);
            EXPECT_EQ(static_cast<int>(table.section_of(zmm)),
                      drum.section_of(peptkit::sim::Vec3(0.0, 0.0, zmm * 1e-3)))
                << axial << ", z = " << zmm << " mm";
        }
    }
    SectionTable t;
    t.names = {"a", "b"};
    t.bounds = {{0, 1}, {1, 2}};
    EXPECT_EQ(t.index_of("b"), 1u);
    try {
        t.index_of("pentagon");
        FAIL();
    } catch (const peptkit::core::ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("the drum's sections: a, b"), std::string::npos)
            << e.what();
    }
}

TEST(SimAnalysisSegregation, KnownDriftAndCountsAreRecoveredExactly) {
    peptkit::testing::TempDir dir;
    const SyntheticRun r = peptkit::testing::composite_run(true);
    const std::string path = dir.file("run.h5");
    peptkit::testing::write_run_file_new_layout(path, r);
    const RunFile file(path);
    EXPECT_TRUE(file.notes().empty()) << file.notes().front();
    EXPECT_EQ(file.sections().names, (std::vector<std::string>{"pentagon", "pentagram"}));
    const SegregationSeries g = segregation_series(file, file.sections().index_of("pentagon"));
    ASSERT_EQ(g.time.size(), 21u);
    EXPECT_EQ(g.large, 0u);
    EXPECT_EQ(g.small, 1u);
    EXPECT_TRUE(g.bidisperse);
    EXPECT_EQ(g.centre_source, "snapshots");

    // Counts: by hand.
    const std::vector<double> hand = hand_counts(r, 0.0);
    EXPECT_EQ(g.count, hand);
    // The centre of mass: sum d^3 z / sum d^3, written here; its drift the beads' speed times
    // the revolution (1 s): -2 mm for the large beads, 0 for the small ones.
    const std::size_t n = r.species.size();
    for (std::size_t f = 0; f < 21; ++f) {
        double m[2] = {0, 0}, mz[2] = {0, 0};
        for (std::size_t i = 0; i < n; ++i) {
            const double w = std::pow(r.diameter_mm[i], 3);
            m[r.species[i]] += w;
            mz[r.species[i]] += w * r.position_mm[(f * n + i) * 3 + 2];
        }
        EXPECT_NEAR(g.centre_z[2 * f], mz[0] / m[0], 1e-12);
        EXPECT_NEAR(g.centre_z[2 * f + 1], mz[1] / m[1], 1e-12);
    }
    EXPECT_NEAR(g.drift[0], CompositeTruth::speed * 1.0, 1e-9);
    EXPECT_NEAR(g.drift[1], 0.0, 1e-9);
    // R(t) / R(0) in the pentagon (section 0), and the radial index: 10 mm over 5 mm where a
    // section holds both sizes.
    const double r0 = hand[0] / hand[1];
    for (std::size_t f = 0; f < 21; ++f) {
        const double* c = hand.data() + 4 * f;
        if (c[1] > 0) {
            EXPECT_NEAR(g.number_ratio[f], (c[0] / c[1]) / r0, 1e-12);
        }
        for (int s = 0; s < 2; ++s) {
            const double ri = g.radial_index[2 * f + static_cast<std::size_t>(s)];
            if (c[2 * s] > 0 && c[2 * s + 1] > 0) {
                EXPECT_NEAR(ri, 2.0, 1e-12);
            } else {
                EXPECT_TRUE(std::isnan(ri));
            }
        }
    }
    // The large beads leave the pentagram for the pentagon over the 2 s: R rises there.
    EXPECT_GT(g.number_ratio.back(), 1.5);
    // The exchange through the pentagon's bounds, by hand: each bead's section in successive
    // snapshots; and entering - leaving summed is the count's change.
    std::vector<double> in(20 * 2, 0.0), out(20 * 2, 0.0);
    for (std::size_t f = 1; f < 21; ++f)
        for (std::size_t i = 0; i < n; ++i) {
            const bool before = r.position_mm[((f - 1) * n + i) * 3 + 2] < 0.0;
            const bool now = r.position_mm[(f * n + i) * 3 + 2] < 0.0;
            if (now && !before) in[(f - 1) * 2 + r.species[i]] += 1.0;
            if (before && !now) out[(f - 1) * 2 + r.species[i]] += 1.0;
        }
    EXPECT_EQ(g.entering, in);
    EXPECT_EQ(g.leaving, out);
    for (std::size_t sp = 0; sp < 2; ++sp) {
        double net = 0.0;
        for (std::size_t f = 0; f < 20; ++f) net += in[2 * f + sp] - out[2 * f + sp];
        EXPECT_EQ(net, hand[4 * 20 + sp] - hand[sp]);
    }
    double large_in = 0.0;
    for (std::size_t f = 0; f < 20; ++f) large_in += in[2 * f];
    EXPECT_GT(large_in, 0.0);                // some large beads do cross (the check is not empty)
    EXPECT_NEAR(g.revolutions, 2.0, 1e-12);  // 2 s at a revolution a second
    // The observables' counts, every 10 ms, agree with the snapshots' at their 21 steps.
    EXPECT_EQ(g.frames_compared, 21u);
    EXPECT_EQ(g.frames_differing, 0u);
    ASSERT_EQ(g.observed_number_ratio.size(), 201u);
    EXPECT_NEAR(g.observed_number_ratio[200], g.number_ratio[20], 1e-12);
}

TEST(SimAnalysisSegregation, AWrongCountInTheObservablesIsFound) {
    peptkit::testing::TempDir dir;
    SyntheticRun r = peptkit::testing::composite_run(true);
    r.section_count[50 * 4 + 1] += 1.0;  // record 50 (500 ms, a snapshot's step): one small more
    r.section_count[51 * 4 + 1] += 1.0;  // record 51 (510 ms): no snapshot there
    peptkit::testing::write_run_file_new_layout(dir.file("run.h5"), r);
    const RunFile file(dir.file("run.h5"));
    const SegregationSeries g = segregation_series(file, 0);
    EXPECT_EQ(g.frames_compared, 21u);
    EXPECT_EQ(g.frames_differing, 1u);
    EXPECT_EQ(g.largest_count_difference, 1.0);
}

TEST(SimAnalysisSegregation, AnOlderFileGetsTheScenariosSections) {
    // Written by the simulation's own writer, without the section names and bounds: the
    // sections are the scenario's (the pentagon from z = 0), said in the notes; the counts and
    // drift the same as above.
    peptkit::testing::TempDir dir;
    const SyntheticRun r = peptkit::testing::composite_run(false);
    peptkit::testing::write_run_file_old_layout(dir.file("old.h5"), r);
    const RunFile file(dir.file("old.h5"));
    EXPECT_EQ(file.sections().names, (std::vector<std::string>{"section0", "section1"}));
    EXPECT_FALSE(file.energy_is_translational());
    ASSERT_EQ(file.notes().size(), 2u);
    EXPECT_NE(file.notes()[0].find("sections named by index"), std::string::npos);
    EXPECT_NE(file.notes()[1].find("includes the beads' rotation"), std::string::npos);
    const SegregationSeries g = segregation_series(file, 0);
    EXPECT_EQ(g.count, hand_counts(r, 8.0));
    EXPECT_NEAR(g.drift[0], CompositeTruth::speed, 1e-9);
    EXPECT_EQ(g.frames_compared, 21u);
    EXPECT_EQ(g.frames_differing, 0u);
}

TEST(SimAnalysisSegregation, WithoutSnapshotsTheObservablesCentresAreUsed) {
    peptkit::testing::TempDir dir;
    SyntheticRun r = peptkit::testing::composite_run(true);
    // The centres of mass every 10 ms, written as the observables hold them (S, 3) in mm.
    for (std::size_t k = 0; k < r.time_ms.size(); ++k) {
        const double t = r.time_ms[k] * 1e-3;
        double m = 0.0, mz = 0.0;
        for (int i = 0; i < CompositeTruth::large; ++i) {
            const double w = std::pow(CompositeTruth::large_diameter(i), 3);
            m += w;
            mz += w * (CompositeTruth::large_z0(i) + CompositeTruth::speed * t);
        }
        r.centre_of_mass_mm.insert(r.centre_of_mass_mm.end(), {0.0, 0.0, mz / m, 0.0, 0.0, -0.75});
    }
    r.snapshot_time_ms.clear();
    peptkit::testing::write_run_file_new_layout(dir.file("run.h5"), r);
    const RunFile file(dir.file("run.h5"));
    EXPECT_FALSE(file.has_snapshots());
    const SegregationSeries g = segregation_series(file, 0);
    EXPECT_EQ(g.centre_source, "/observables/centre_of_mass");
    EXPECT_EQ(g.centre_time.size(), 201u);
    EXPECT_NEAR(g.drift[0], CompositeTruth::speed, 1e-9);
    EXPECT_NEAR(g.centre_z[1], -0.75, 1e-12);
    EXPECT_TRUE(g.count.empty());
    EXPECT_EQ(g.observed_number_ratio.size(), 201u);
    EXPECT_EQ(g.frames_compared, 0u);
}
