// Every shipped scenario (data-samples/scenarios and its letter/ folder) reads and validates; the
// mesh drum builds (its sections' widths checked against its STL file). The Letter's cases keep
// to the Letter's parameters (Omega = pi/2 rad/s by turning gravity, circumradius 59.5 mm, e,
// mu = 0.5, dt = t_c / 50, the composite drums' junction at z = 0 with the first section at
// z < 0) and each says in its header the figure it is for and how long it runs, which must be
// its duration.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"

namespace {

namespace sim = peptkit::sim;
namespace fs = std::filesystem;

std::vector<fs::path> scenario_files(const fs::path& folder) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        if (entry.path().extension() == ".toml") out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

const fs::path shipped = fs::path(PEPTKIT_SOURCE_DIR) / "data-samples" / "scenarios";

}  // namespace

TEST(SimShippedScenarios, EveryOneReadsAndValidates) {
    const std::vector<fs::path> files = scenario_files(shipped);
    int letter = 0;
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.string());
        sim::Scenario s;
        ASSERT_NO_THROW(s = sim::read_scenario(f.string()));
        EXPECT_NO_THROW(sim::validate(s, f.string()));
        // --print's text reads back to the same scenario.
        EXPECT_EQ(sim::parse_scenario(sim::to_toml(s), f.string()), s);
        if (sim::is_mesh_drum(s.drum)) {
            // The mesh is read and split into its sections (their widths against the STL).
            s.run.settle = 0.0;
            s.particles.fill = 0.05;
            EXPECT_NO_THROW(sim::Simulation{s});
        }
        letter += f.parent_path().filename() == "letter";
    }
    EXPECT_GE(files.size(), 30u);
    EXPECT_EQ(letter, 23);
}

TEST(SimShippedScenarios, TheLettersCasesKeepToTheLetter) {
    const std::regex runs(R"(then (\d+) s \((\d+) revolutions\) recorded)");
    for (const fs::path& f : scenario_files(shipped / "letter")) {
        SCOPED_TRACE(f.string());
        const sim::Scenario s = sim::read_scenario(f.string());
        EXPECT_EQ(s.drum.omega, std::numbers::pi / 2);
        EXPECT_EQ(s.drum.rotation, sim::RotationMode::gravity);
        EXPECT_FALSE(s.drum.fictitious_forces);
        for (const sim::SectionSpec& sec : s.drum.sections) EXPECT_EQ(sec.circumradius, 0.0595);
        EXPECT_EQ(s.contact.friction, 0.5);
        EXPECT_EQ(s.contact.wall_friction, 0.5);
        EXPECT_TRUE(s.contact.restitution == 0.8 || s.contact.restitution == 0.88);
        EXPECT_TRUE(s.contact.contact_time == 5e-4 || s.contact.contact_time == 1e-4);
        EXPECT_NEAR(s.run.dt, s.contact.contact_time / 50, 1e-18);
        if (s.drum.sections.size() == 2) {
            // The junction at z = 0: the first section below it.
            EXPECT_EQ(s.drum.z_start, -s.drum.sections[0].width);
            EXPECT_EQ(s.drum.axial, sim::AxialBoundary::walls);
        }
        // The header names the figure and the run's length, which is the duration's.
        const std::string& text = s.source_text;
        EXPECT_EQ(
            text.rfind("# Fig. ", 0) == 0 || text.rfind("# A convex control of Fig. 6", 0) == 0,
            true)
            << text.substr(0, 80);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(text, m, runs));
        EXPECT_EQ(std::stod(m[1]), s.run.duration);
        EXPECT_EQ(4.0 * std::stod(m[2]), s.run.duration);  // a revolution in 4 s
        EXPECT_EQ(s.run.settle, 1.0);
    }
}
