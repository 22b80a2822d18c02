// Scenario files: the documented example parses to its values, absent keys take their
// defaults, every impossible input is refused with a message naming the file and the key,
// to_toml() reads back to the same scenario, and the particle counts follow
// N_s = round(F V p phi_s / V_s) checked against hand computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/scenario_reference.hpp"
#include "peptkit/sim/species_counts.hpp"
#include "temp_dir.hpp"

namespace {

namespace sim = peptkit::sim;
using peptkit::core::InputError;
using peptkit::core::ParameterError;

// A scenario with every section of the format (its keys: docs/scenarios.md), comments and all.
const char* const formats_example = R"(
[drum]
omega = 1.5707963            # rotation rate, rad/s (0: no rotation)
gravity = 9.81               # m/s^2
rotation = "gravity"         # "gravity": gravity turns in the drum frame (as in the paper);
                             # "walls": the walls turn in the lab frame (exact: no force neglected)
axial = "walls"              # "walls": solid end walls; "periodic": periodic along the axis

[[drum.section]]             # one or more sections, placed one after another along z
shape = "star"               # "circle" | "polygon" | "star" | "mesh"
n = 5                        # polygon/star: number of vertices (points)
m = 2                        # star only: connect every m-th point ({5/2} is the pentagram)
circumradius = 0.0595        # m, centre to tip
angle = 0.0                  # rad, orientation of the first vertex from +y
width = 0.011                # m, axial length of this section
# file = "drum.stl"          # mesh only: a triangle mesh in metres

[particles]
fill = 0.5                   # fraction of the drum volume filled by the settled bed
packing = 0.6                # solid fraction assumed for the bed when counting particles
density = 2500.0             # kg/m^3

[[particles.species]]
name = "large"
diameter = 0.004             # m
spread = 0.0                 # relative uniform spread of diameters (0.3/3.5 for the paper's mono beads)
volume_fraction = 0.5        # share of the solid volume
tracers = 1                  # how many of these particles are recorded as tracers
# count = 1                  # exact number of particles of this species, instead of fill and
                             # volume_fraction (for tests and small experiments)

[[particles.species]]
name = "small"
diameter = 0.0025
volume_fraction = 0.5
tracers = 1

[contact]                    # linear spring-dashpot with Coulomb friction
contact_time = 1.0e-4        # s
restitution = 0.8
friction = 0.5               # sliding, particle-particle and particle-wall
rolling_friction = 0.0
wall_friction = 0.5

[run]
settle = 1.0                 # s of settling before rotation starts (not recorded)
duration = 8.0               # s recorded after settling
dt = 0.0                     # s; 0 chooses contact_time / 50
seed = 1

[output]
tracer_interval = 0.001      # s between tracer records
snapshot_interval = 0.05     # s between all-particle snapshots (0: none)
observable_interval = 0.005  # s between observable records
)";

// A small valid scenario that the error cases below alter one line at a time: the Letter's
// composite drum (pentagon then pentagram, 1-based lines 3-7 and 8-13) with two species.
const char* const base_scenario = R"([drum]
omega = 0
[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.05
width = 0.02
[[drum.section]]
shape = "star"
n = 5
m = 2
circumradius = 0.05
width = 0.02
[particles]
fill = 0.5
[[particles.species]]
name = "large"
diameter = 0.004
volume_fraction = 0.5
tracers = 1
[[particles.species]]
name = "small"
diameter = 0.0025
volume_fraction = 0.5
[contact]
contact_time = 1e-4
[run]
dt = 0.0
[output]
tracer_interval = 0.001
)";

const char* const mesh_scenario = R"([drum]
[[drum.section]]
shape = "mesh"
file = "drum.stl"
[[particles.species]]
name = "beads"
diameter = 0.003
)";

// `text` with its first `from` replaced by `to` (which must be there: a case that altered
// nothing would test nothing).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

TEST(SimScenario, TheFormatExampleParsesToItsValues) {
    const sim::Scenario s = sim::parse_scenario(formats_example, "paper.toml");
    EXPECT_EQ(s.source_path, "paper.toml");
    EXPECT_EQ(s.source_text, formats_example);
    EXPECT_DOUBLE_EQ(s.drum.omega, 1.5707963);
    EXPECT_DOUBLE_EQ(s.drum.gravity, 9.81);
    EXPECT_EQ(s.drum.rotation, sim::RotationMode::gravity);
    EXPECT_EQ(s.drum.axial, sim::AxialBoundary::walls);
    ASSERT_EQ(s.drum.sections.size(), 1u);
    const sim::SectionSpec& star = s.drum.sections[0];
    EXPECT_EQ(star.shape, sim::SectionShape::star);
    EXPECT_EQ(star.n, 5);
    EXPECT_EQ(star.m, 2);
    EXPECT_DOUBLE_EQ(star.circumradius, 0.0595);
    EXPECT_DOUBLE_EQ(star.angle, 0.0);
    EXPECT_DOUBLE_EQ(star.width, 0.011);
    EXPECT_TRUE(star.file.empty());
    EXPECT_DOUBLE_EQ(s.particles.fill, 0.5);
    EXPECT_DOUBLE_EQ(s.particles.packing, 0.6);
    EXPECT_DOUBLE_EQ(s.particles.density, 2500.0);
    ASSERT_EQ(s.particles.species.size(), 2u);
    const sim::SpeciesSpec& large = s.particles.species[0];
    const sim::SpeciesSpec& small = s.particles.species[1];
    EXPECT_EQ(large.name, "large");
    EXPECT_DOUBLE_EQ(large.diameter, 0.004);
    EXPECT_DOUBLE_EQ(large.spread, 0.0);
    EXPECT_DOUBLE_EQ(large.volume_fraction, 0.5);
    EXPECT_EQ(large.tracers, 1);
    EXPECT_FALSE(large.count.has_value());
    EXPECT_EQ(small.name, "small");
    EXPECT_DOUBLE_EQ(small.diameter, 0.0025);
    EXPECT_DOUBLE_EQ(small.volume_fraction, 0.5);
    EXPECT_EQ(small.tracers, 1);
    EXPECT_DOUBLE_EQ(s.contact.contact_time, 1e-4);
    EXPECT_DOUBLE_EQ(s.contact.restitution, 0.8);
    EXPECT_DOUBLE_EQ(s.contact.friction, 0.5);
    EXPECT_DOUBLE_EQ(s.contact.rolling_friction, 0.0);
    EXPECT_DOUBLE_EQ(s.contact.wall_friction, 0.5);
    EXPECT_DOUBLE_EQ(s.run.settle, 1.0);
    EXPECT_DOUBLE_EQ(s.run.duration, 8.0);
    EXPECT_DOUBLE_EQ(s.run.dt, 0.0);
    EXPECT_DOUBLE_EQ(s.effective_dt(), 2e-6);
    EXPECT_EQ(s.run.seed, 1u);
    EXPECT_DOUBLE_EQ(s.output.tracer_interval, 0.001);
    EXPECT_DOUBLE_EQ(s.output.snapshot_interval, 0.05);
    EXPECT_DOUBLE_EQ(s.output.observable_interval, 0.005);
}

// The complete example of docs/scenarios.md is a valid scenario of the Letter's composite drum.
TEST(SimScenario, TheReferenceExampleParses) {
    std::ifstream in(std::string(PEPTKIT_SOURCE_DIR) + "/docs/scenarios.md");
    ASSERT_TRUE(in) << "docs/scenarios.md";
    std::stringstream doc;
    doc << in.rdbuf();
    const std::string text = doc.str();
    const auto begin = text.find("```toml\n");
    ASSERT_NE(begin, std::string::npos);
    const auto end = text.find("```\n", begin + 8);
    ASSERT_NE(end, std::string::npos);
    const sim::Scenario s = sim::parse_scenario(text.substr(begin + 8, end - begin - 8), "doc");
    ASSERT_EQ(s.drum.sections.size(), 2u);
    EXPECT_EQ(s.drum.sections[0].shape, sim::SectionShape::polygon);
    EXPECT_EQ(s.drum.sections[1].shape, sim::SectionShape::star);
    EXPECT_EQ(s.drum.axial, sim::AxialBoundary::periodic);
    ASSERT_EQ(s.particles.species.size(), 2u);
    EXPECT_DOUBLE_EQ(s.particles.species[0].spread + s.particles.species[1].spread, 0.0);
}

TEST(SimScenario, AbsentKeysTakeTheirDefaults) {
    const char* const minimal = R"([drum]
[[drum.section]]
circumradius = 0.05
width = 0.02
[particles]
[[particles.species]]
name = "beads"
diameter = 0.003
)";
    const sim::Scenario s = sim::parse_scenario(minimal, "minimal.toml");
    const sim::Scenario defaults;
    EXPECT_EQ(s.drum.omega, defaults.drum.omega);
    EXPECT_EQ(s.drum.gravity, 9.81);
    EXPECT_EQ(s.drum.rotation, sim::RotationMode::gravity);
    EXPECT_EQ(s.drum.axial, sim::AxialBoundary::walls);
    ASSERT_EQ(s.drum.sections.size(), 1u);
    EXPECT_EQ(s.drum.sections[0].shape, sim::SectionShape::circle);
    EXPECT_EQ(s.drum.sections[0].n, 0);
    EXPECT_EQ(s.drum.sections[0].angle, 0.0);
    EXPECT_EQ(s.particles.fill, 0.5);
    EXPECT_EQ(s.particles.packing, 0.6);
    EXPECT_EQ(s.particles.density, 2500.0);
    ASSERT_EQ(s.particles.species.size(), 1u);
    EXPECT_EQ(s.particles.species[0].spread, 0.0);
    EXPECT_EQ(s.particles.species[0].volume_fraction, 1.0);
    EXPECT_EQ(s.particles.species[0].tracers, 0);
    EXPECT_FALSE(s.particles.species[0].count.has_value());
    EXPECT_EQ(s.contact, defaults.contact);
    EXPECT_EQ(s.run, defaults.run);
    EXPECT_EQ(s.output, defaults.output);
    EXPECT_EQ(s.contact.contact_time, 1e-4);
    EXPECT_EQ(s.run.duration, 8.0);
    EXPECT_EQ(s.output.snapshot_interval, 0.05);
}

TEST(SimScenario, IntegersAreAcceptedWhereNumbersAreExpected) {
    const sim::Scenario s = sim::parse_scenario(
        replaced(replaced(base_scenario, "omega = 0", "omega = 2\ngravity = 10"), "fill = 0.5",
                 "fill = 1"),
        "int.toml");
    EXPECT_EQ(s.drum.omega, 2.0);
    EXPECT_EQ(s.drum.gravity, 10.0);
    EXPECT_EQ(s.particles.fill, 1.0);
}

struct BadCase {
    const char* from;
    const char* to;
    const char* key;     // the key the message names
    const char* phrase;  // and what it says about it
};

void expect_refused(const std::string& text, const std::string& path, const BadCase& c) {
    SCOPED_TRACE(std::string(c.from) + " -> " + c.to);
    try {
        sim::parse_scenario(text, path);
        ADD_FAILURE() << "accepted";
    } catch (const ParameterError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
        EXPECT_NE(what.find(std::string(c.key) + ":"), std::string::npos) << what;
        EXPECT_NE(what.find(c.phrase), std::string::npos) << what;
    }
}

TEST(SimScenario, ImpossibleInputsAreRefusedNamingTheFileAndTheKey) {
    const BadCase cases[] = {
        // Keys that do not exist, or that the shape does not use.
        {"m = 2", "m = 2\nshapee = \"star\"", "drum.section[1].shapee", "unknown key"},
        {"[run]", "[runn]\n[run]", "runn", "unknown key (allowed at the top: drum, particles"},
        {"fill = 0.5", "fil = 0.5", "particles.fil", "unknown key"},
        {"tracers = 1", "tracer = 1", "particles.species[0].tracer", "unknown key"},
        {"dt = 0.0", "dt = 0.0\nsteps = 3", "run.steps", "unknown key"},
        {"n = 5\ncirc", "n = 5\nm = 2\ncirc", "drum.section[0].m", "not used by a polygon"},
        // Wrong types.
        {"fill = 0.5", "fill = \"half\"", "particles.fill", "expected a number, got a string"},
        {"n = 5", "n = 5.0", "drum.section[0].n", "expected an integer, got a number"},
        {"tracers = 1", "tracers = true", "particles.species[0].tracers",
         "expected an integer, got a boolean"},
        {"name = \"large\"", "name = 4", "particles.species[0].name",
         "expected a string, got an integer"},
        // Unknown names.
        {"shape = \"star\"", "shape = \"squre\"", "drum.section[1].shape",
         "\"squre\" is not a shape (allowed: \"circle\", \"polygon\", \"star\", \"mesh\")"},
        {"omega = 0", "omega = 0\nrotation = \"spin\"", "drum.rotation", "is not a rotation mode"},
        {"omega = 0", "omega = 0\naxial = \"open\"", "drum.axial", "is not an axial boundary"},
        // Missing keys.
        {"circumradius = 0.05\nwidth = 0.02\n[[drum.section]]", "width = 0.02\n[[drum.section]]",
         "drum.section[0].circumradius", "missing"},
        {"m = 2\n", "", "drum.section[1].m", "missing"},
        {"diameter = 0.004", "", "particles.species[0].diameter", "missing"},
        // Values out of range.
        {"n = 5\ncirc", "n = 100000\ncirc", "drum.section[0].n",
         "100000 is out of range (allowed: n <= 10000"},
        {"dt = 0.0", "dt = 0.0\nduration = 1e14", "run.duration",
         "1e+14 s is 5e+19 steps of dt = 2e-06 s (allowed: at most 2^53"},
        {"dt = 0.0", "dt = 0.0\nsettle = 1e300", "run.settle", "1e+300 s is"},
        {"diameter = 0.004", "diameter = -0.004", "particles.species[0].diameter",
         "-0.004 m is out of range (allowed: diameter > 0 m)"},
        {"diameter = 0.004", "diameter = 0", "particles.species[0].diameter", "out of range"},
        {"diameter = 0.004", "diameter = 0.004\nspread = 1.0", "particles.species[0].spread",
         "(allowed: 0 <= spread < 1"},
        {"diameter = 0.004", "diameter = 0.004\nspread = -0.1", "particles.species[0].spread",
         "out of range"},
        {"fill = 0.5", "fill = 0", "particles.fill", "(allowed: 0 < fill <= 1"},
        {"fill = 0.5", "fill = 1.5", "particles.fill", "1.5 is out of range"},
        {"fill = 0.5", "fill = 0.5\npacking = 0.75", "particles.packing",
         "(allowed: 0 < packing <= 0.74"},
        {"fill = 0.5", "fill = 0.5\npacking = 0", "particles.packing", "out of range"},
        {"fill = 0.5", "fill = 0.5\ndensity = -1", "particles.density", "out of range"},
        {"volume_fraction = 0.5\ntracers", "volume_fraction = 0.4\ntracers", "particles.species",
         "the volume fractions sum to 0.9 (allowed: a sum of 1"},
        {"volume_fraction = 0.5\ntracers", "volume_fraction = 0.5000001\ntracers",
         "particles.species", "sum to 1.0000001"},
        {"volume_fraction = 0.5\ntracers", "count = 10\ntracers", "particles.species",
         "sum to 0.5"},
        {"volume_fraction = 0.5\ntracers", "count = 10\nvolume_fraction = 0.5\ntracers",
         "particles.species[0].volume_fraction", "not used with count"},
        {"tracers = 1", "tracers = -1", "particles.species[0].tracers", "out of range"},
        {"volume_fraction = 0.5\ntracers = 1", "count = 3\ntracers = 4",
         "particles.species[0].tracers", "4 is more than the 3 particles"},
        {"volume_fraction = 0.5\ntracers = 1", "count = 0\ntracers = 0",
         "particles.species[0].count", "(allowed: count >= 1)"},
        {"name = \"small\"", "name = \"large\"", "particles.species[1].name",
         "is already the name of another species"},
        {"name = \"large\"", "name = \"\"", "particles.species[0].name", "empty"},
        // Shapes.
        {"m = 2", "m = 3", "drum.section[1].m",
         "3 is out of range for n = 5 (allowed: 2 <= m < n/2"},
        {"m = 2", "m = 1", "drum.section[1].m", "out of range"},
        {"n = 5\ncirc", "n = 2\ncirc", "drum.section[0].n", "(allowed: n >= 3 for a polygon)"},
        {"n = 5\nm = 2", "n = 4\nm = 2", "drum.section[1].n", "(allowed: n >= 5 for a star)"},
        {"width = 0.02", "width = 0", "drum.section[0].width", "out of range"},
        {"circumradius = 0.05", "circumradius = -1", "drum.section[0].circumradius",
         "out of range"},
        {"omega = 0", "omega = inf", "drum.omega", "inf rad/s is out of range (allowed: a finite"},
        {"omega = 0", "omega = 0\ngravity = nan", "drum.gravity", "out of range"},
        // Contact, run, output.
        {"contact_time = 1e-4", "contact_time = 0", "contact.contact_time", "out of range"},
        {"contact_time = 1e-4", "contact_time = 1e-4\nrestitution = 0", "contact.restitution",
         "(allowed: 0 < restitution <= 1)"},
        {"contact_time = 1e-4", "contact_time = 1e-4\nrestitution = 1.01", "contact.restitution",
         "out of range"},
        {"contact_time = 1e-4", "contact_time = 1e-4\nfriction = -0.1", "contact.friction",
         "(allowed: friction >= 0)"},
        {"contact_time = 1e-4", "contact_time = 1e-4\nrolling_friction = -1",
         "contact.rolling_friction", "out of range"},
        {"contact_time = 1e-4", "contact_time = 1e-4\nwall_friction = -1", "contact.wall_friction",
         "out of range"},
        {"dt = 0.0", "dt = -1e-6", "run.dt", "out of range"},
        // The message names the pair whose contact is the shortest (here every pair has the
        // beads' contact_time; the first, two large beads).
        {"dt = 0.0", "dt = 2e-5", "run.dt",
         "run.dt = 2e-05 s is above contact_time/10 = 1e-05 s of the pair [\"large\", "
         "\"large\"]: the contact would be integrated in fewer than 10 steps"},
        {"dt = 0.0", "dt = 0.0\nduration = 0", "run.duration", "(allowed: duration > 0 s)"},
        {"dt = 0.0", "dt = 0.0\nsettle = -1", "run.settle", "(allowed: settle >= 0 s)"},
        {"dt = 0.0", "dt = 0.0\nseed = -1", "run.seed", "(allowed: an integer from 0"},
        {"tracer_interval = 0.001", "tracer_interval = 0", "output.tracer_interval",
         "out of range"},
        {"tracer_interval = 0.001", "tracer_interval = 0.001\nobservable_interval = -1",
         "output.observable_interval", "out of range"},
        {"tracer_interval = 0.001", "tracer_interval = 0.001\nsnapshot_interval = -1",
         "output.snapshot_interval", "out of range"},
        {"tracer_interval = 0.001", "tracer_interval = 1e-6", "output.tracer_interval",
         "1e-06 s is below the time step dt = 2e-06 s"},
        {"tracer_interval = 0.001", "tracer_interval = 0.001\nsnapshot_interval = 1e-6",
         "output.snapshot_interval", "is below the time step"},
    };
    for (const BadCase& c : cases)
        expect_refused(replaced(base_scenario, c.from, c.to), "bad.toml", c);
    expect_refused(replaced(replaced(base_scenario, "[contact]\ncontact_time = 1e-4\n", ""),
                            "[drum]\n", "contact = 3\n[drum]\n"),
                   "bad.toml", {"", "", "contact", "expected a table, got an integer"});
    // The base itself is valid, and so is a snapshot interval of 0 (no snapshots).
    EXPECT_NO_THROW(sim::parse_scenario(base_scenario, "bad.toml"));
    EXPECT_NO_THROW(sim::parse_scenario(
        replaced(base_scenario, "tracer_interval = 0.001", "snapshot_interval = 0"), "bad.toml"));
}

TEST(SimScenario, UnknownKeysAreNamedWithTheirLine) {
    try {
        sim::parse_scenario(replaced(base_scenario, "m = 2", "m = 2\nshapee = \"star\""), "f.toml");
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("f.toml:12: drum.section[1].shapee: unknown key", 0),
                  0u)
            << e.what();
    }
}

TEST(SimScenario, EverySpeciesWithACountNeedsNoVolumeFractions) {
    const std::string text = replaced(
        replaced(base_scenario, "volume_fraction = 0.5\ntracers = 1", "count = 3\ntracers = 3"),
        "volume_fraction = 0.5", "count = 7");
    const sim::Scenario s = sim::parse_scenario(text, "counts.toml");
    EXPECT_EQ(s.particles.species[0].count, 3);
    EXPECT_EQ(s.particles.species[1].count, 7);
    // One species with a count, the others share the fill: their fractions sum to 1.
    const sim::Scenario mixed = sim::parse_scenario(
        replaced(
            replaced(base_scenario, "volume_fraction = 0.5\ntracers = 1", "count = 3\ntracers = 1"),
            "volume_fraction = 0.5", "volume_fraction = 1.0"),
        "mixed.toml");
    EXPECT_EQ(mixed.particles.species[0].count, 3);
    EXPECT_FALSE(mixed.particles.species[1].count.has_value());
}

TEST(SimScenario, MeshSections) {
    peptkit::testing::TempDir dir;
    std::filesystem::create_directories(dir.file("scenarios/meshes"));
    dir.write("scenarios/meshes/drum.stl", "solid drum\nendsolid drum\n");
    dir.write("scenarios/other.stl", "solid drum\nendsolid drum\n");
    const std::string path = dir.file("scenarios/mesh.toml");
    const std::string text = replaced(mesh_scenario, "\"drum.stl\"", "\"meshes/drum.stl\"");
    // Resolved against the scenario's folder, whatever the working directory.
    const sim::Scenario s = sim::parse_scenario(text, path);
    ASSERT_EQ(s.drum.sections.size(), 1u);
    EXPECT_EQ(
        s.drum.sections[0].file,
        std::filesystem::path(dir.file("scenarios/meshes/drum.stl")).lexically_normal().string());
    EXPECT_EQ(sim::parse_scenario(sim::to_toml(s), path), s);

    const BadCase cases[] = {
        {"file = \"meshes/drum.stl\"", "file = \"meshes/drun.stl\"", "drum.section[0].file",
         "drun.stl does not exist"},
        {"file = \"meshes/drum.stl\"\n", "", "drum.section[0].file", "missing"},
        {"file = \"meshes/drum.stl\"", "file = \"meshes/drum.stl\"\nwidth = -0.01",
         "drum.section[0].width", "-0.01 m is out of range (allowed: width > 0 m)"},
        {"[drum]", "[drum]\naxial = \"periodic\"", "drum.axial", "\"periodic\" with a mesh"},
        {"[drum]", "[drum]\nz_start = -0.01", "drum.z_start",
         "-0.01 m with a mesh (allowed: 0 m: a mesh's sections start at its lowest z"},
        {"[[particles", "[[drum.section]]\ncircumradius = 0.05\nwidth = 0.01\n[[particles",
         "drum.section[0].shape", "\"mesh\" together with sections of other shapes"},
        // Several mesh sections: slabs of one mesh, each with its width.
        {"[[particles",
         "[[drum.section]]\nshape = \"mesh\"\nfile = \"meshes/drum.stl\"\n[[particles",
         "drum.section[0].width", "0 m is out of range (allowed: width > 0 m)"},
        {"file = \"meshes/drum.stl\"",
         "file = \"meshes/drum.stl\"\nwidth = 0.01\n[[drum.section]]\nshape = \"mesh\"\nfile = "
         "\"other.stl\"\nwidth = 0.01",
         "drum.section[1].file", "other.stl\" is not drum.section[0]'s file \""},
        {"shape = \"mesh\"", "shape = \"circle\"", "drum.section[0].file", "not used by a circle"},
        {"[[drum.section]]", "[drum.section]", "drum.section", "expected an array of tables"},
        {"[[particles.species]]", "[particles.species]", "particles.species",
         "expected an array of tables"},
    };
    for (const BadCase& c : cases) expect_refused(replaced(text, c.from, c.to), path, c);
}

TEST(SimScenario, SyntaxErrorsGiveTheLineAndColumn) {
    try {
        sim::parse_scenario("[drum]\nomega = = 3\n", "syntax.toml");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("syntax.toml:2:", 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("syntax.toml:2:9: "), std::string::npos) << e.what();
    }
    EXPECT_THROW(sim::parse_scenario("[drum]\n[drum]\n", "twice.toml"), InputError);
}

TEST(SimScenario, ReadScenarioReadsTheFileAndNamesItInErrors) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.write("paper.toml", formats_example);
    const sim::Scenario s = sim::read_scenario(path);
    EXPECT_EQ(s.source_path, path);
    EXPECT_EQ(s.source_text, formats_example);
    EXPECT_EQ(s, sim::parse_scenario(formats_example, "elsewhere.toml"));
    try {
        sim::read_scenario(dir.file("absent.toml"));
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(dir.file("absent.toml") + ": cannot open", 0), 0u)
            << e.what();
    }
    EXPECT_THROW(sim::read_scenario(dir.file("")), InputError);  // a folder
    const std::string bad =
        dir.write("bad.toml", replaced(base_scenario, "fill = 0.5", "fill = 2"));
    try {
        sim::read_scenario(bad);
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad + ": particles.fill: 2 is out of range", 0), 0u)
            << e.what();
    }
}

TEST(SimScenario, ToTomlReadsBackToTheSameScenario) {
    for (const char* text : {formats_example, base_scenario}) {
        const sim::Scenario s = sim::parse_scenario(text, "a.toml");
        const std::string printed = sim::to_toml(s);
        const sim::Scenario back = sim::parse_scenario(printed, "a.toml");
        EXPECT_EQ(back, s) << printed;
        EXPECT_EQ(sim::to_toml(back), printed);
    }
    // Every key printed, with its unit.
    const std::string printed = sim::to_toml(sim::parse_scenario(base_scenario, "a.toml"));
    for (const char* key :
         {"omega = 0.0", "gravity = 9.81", "rotation = \"gravity\"", "axial = \"walls\"",
          "angle = 0.0", "spread = 0.0", "packing = 0.6", "density = 2500.0", "restitution = 0.8",
          "rolling_friction = 0.0", "wall_friction = 0.5", "settle = 1.0", "duration = 8.0",
          "seed = 1", "snapshot_interval = 0.05", "observable_interval = 0.005", "# rad/s",
          "# m/s^2", "# kg/m^3",
          // The comments are the key tables' "unit, comment".
          "# s, between tracer records"}) {
        EXPECT_NE(printed.find(key), std::string::npos) << key << "\n" << printed;
    }

    // A scenario built in code, with numbers that no short decimal represents, every mode
    // and shape but the mesh, a count and a name that needs escaping.
    sim::Scenario s;
    s.drum.omega = std::numbers::pi / 3.0;
    s.drum.gravity = 0.1 + 0.2;
    s.drum.rotation = sim::RotationMode::walls;
    s.drum.axial = sim::AxialBoundary::periodic;
    s.drum.z_start = -0.1 / 3.0;
    s.drum.sections = {{"round", sim::SectionShape::circle, 0, 0, 1.0 / 30.0, 0.0, 0.0123, ""},
                       {"heptagon \"7\"", sim::SectionShape::polygon, 7, 0, 0.05,
                        -std::numbers::pi / 7.0, 0.01, ""},
                       {"star", sim::SectionShape::star, 7, 3, 0.0595, 1e-300, 2.0 / 300.0, ""}};
    s.particles.fill = 0.42;
    s.particles.packing = 0.74;
    s.particles.density = 2456.5;
    s.particles.species = {{"big \"4 mm\"\\ beads", 0.004, 0.3 / 3.5, 1.0, 2, 100},
                           {"small\tbeads", 0.0025, 0.0, 1.0 / 3.0, 0, std::nullopt},
                           {"medium", 0.003, 0.0, 2.0 / 3.0, 5, std::nullopt}};
    s.contact.contact_time = 7.5e-5;
    s.contact.restitution = 0.91;
    s.contact.friction = 0.25;
    s.contact.rolling_friction = 0.001;
    s.contact.wall_friction = 0.35;
    s.run = {0.25, 3.0, 5e-6, 9007199254740993ULL};  // 2^53 + 1: not through a double
    s.output = {7.5e-6, 0.0, 1e-2 / 3.0};
    sim::validate(s, "code");
    const std::string text = sim::to_toml(s);
    const sim::Scenario back = sim::parse_scenario(text, "code.toml");
    EXPECT_EQ(back, s) << text;
    EXPECT_EQ(back.particles.species[0].name, "big \"4 mm\"\\ beads");
    EXPECT_EQ(back.drum.gravity, 0.1 + 0.2);
    // A change anywhere makes them differ: the comparison is not vacuous.
    sim::Scenario changed = back;
    changed.drum.sections[2].angle = 0.0;
    EXPECT_FALSE(changed == s);
    changed = back;
    changed.particles.species[0].count = 101;
    EXPECT_FALSE(changed == s);
    changed = back;
    changed.run.seed += 1;
    EXPECT_FALSE(changed == s);
}

// Sections are named "section0", "section1", ... by index unless named; names are unique
// (a default one included) and not empty; --print writes them and reads back; drum.z_start is
// read, written and 0 unless given.
TEST(SimScenarioSections, NamesDefaultByIndexAndAreUnique) {
    const sim::Scenario base = sim::parse_scenario(base_scenario, "names.toml");
    ASSERT_EQ(base.drum.sections.size(), 2u);
    EXPECT_EQ(base.drum.sections[0].name, "section0");
    EXPECT_EQ(base.drum.sections[1].name, "section1");
    EXPECT_EQ(base.drum.z_start, 0.0);
    EXPECT_NE(sim::to_toml(base).find("name = \"section1\""), std::string::npos);

    const std::string named =
        replaced(replaced(replaced(base_scenario, "omega = 0", "omega = 0\nz_start = -0.02"),
                          "[[drum.section]]\nshape = \"polygon\"",
                          "[[drum.section]]\nname = \"pentagon\"\nshape = \"polygon\""),
                 "[[drum.section]]\nshape = \"star\"",
                 "[[drum.section]]\nname = \"pentagram\"\nshape = \"star\"");
    const sim::Scenario s = sim::parse_scenario(named, "names.toml");
    EXPECT_EQ(s.drum.sections[0].name, "pentagon");
    EXPECT_EQ(s.drum.sections[1].name, "pentagram");
    EXPECT_EQ(s.drum.z_start, -0.02);
    EXPECT_EQ(sim::parse_scenario(sim::to_toml(s), "names.toml"), s);
    // One named, the other by default.
    const sim::Scenario one =
        sim::parse_scenario(replaced(base_scenario, "[[drum.section]]\nshape = \"star\"",
                                     "[[drum.section]]\nname = \"legs\"\nshape = \"star\""),
                            "names.toml");
    EXPECT_EQ(one.drum.sections[0].name, "section0");
    EXPECT_EQ(one.drum.sections[1].name, "legs");

    // The first section named "pentagon", the second refused with it.
    expect_refused(
        replaced(replaced(base_scenario, "[[drum.section]]\nshape = \"polygon\"",
                          "[[drum.section]]\nname = \"pentagon\"\nshape = \"polygon\""),
                 "[[drum.section]]\nshape = \"star\"",
                 "[[drum.section]]\nname = \"pentagon\"\nshape = \"star\""),
        "names.toml",
        {"", "", "drum.section[1].name",
         "\"pentagon\" is already the name of drum.section[0] (allowed: a name of its own)"});
    const BadCase cases[] = {
        // A name that is another section's default.
        {"[[drum.section]]\nshape = \"star\"",
         "[[drum.section]]\nname = \"section0\"\nshape = \"star\"", "drum.section[1].name",
         "\"section0\" is already the name of drum.section[0]"},
        {"[[drum.section]]\nshape = \"star\"", "[[drum.section]]\nname = \"\"\nshape = \"star\"",
         "drum.section[1].name", "empty (allowed: a non-empty name)"},
        {"[[drum.section]]\nshape = \"star\"", "[[drum.section]]\nname = 3\nshape = \"star\"",
         "drum.section[1].name", "expected a string, got an integer"},
        {"omega = 0", "omega = 0\nz_start = nan", "drum.z_start", "out of range"},
        {"m = 2\ncircumradius = 0.05\nwidth = 0.02\n", "m = 2\ncircumradius = 0.05\n",
         "drum.section[1].width", "missing (m, the axial length of the section)"},
    };
    for (const BadCase& c : cases)
        expect_refused(replaced(base_scenario, c.from, c.to), "names.toml", c);
}

// A drum built in code without names gets the defaults in validate() and --print, and its names
// refused the same way.
TEST(SimScenarioSections, NamesOfADrumBuiltInCode) {
    sim::Scenario s = sim::parse_scenario(base_scenario, "a.toml");
    for (sim::SectionSpec& sec : s.drum.sections) sec.name.clear();
    EXPECT_EQ(sim::section_name(s.drum, 0), "section0");
    EXPECT_EQ(sim::section_name(s.drum, 1), "section1");
    EXPECT_NO_THROW(sim::validate(s, "code"));
    const sim::Scenario back = sim::parse_scenario(sim::to_toml(s), "code.toml");
    EXPECT_EQ(back.drum.sections[0].name, "section0");
    EXPECT_EQ(back.drum.sections[1].name, "section1");
    s.drum.sections[0].name = "section1";
    try {
        sim::validate(s, "code");
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("code: drum.section[1].name: \"section1\" is already "
                                             "the name of drum.section[0]"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SimScenario, ValidateChecksScenariosBuiltInCode) {
    sim::Scenario s = sim::parse_scenario(base_scenario, "a.toml");
    EXPECT_NO_THROW(sim::validate(s, "code"));
    s.drum.sections[0].m = 2;  // a polygon has no m
    EXPECT_THROW(sim::validate(s, "code"), ParameterError);
    s = sim::parse_scenario(base_scenario, "a.toml");
    s.drum.sections.clear();
    try {
        sim::validate(s, "code");
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("code: drum.section: no section", 0), 0u) << e.what();
    }
    s = sim::parse_scenario(base_scenario, "a.toml");
    s.run.seed = ~std::uint64_t{0};  // not a TOML integer
    EXPECT_THROW(sim::validate(s, "code"), ParameterError);
    s = sim::parse_scenario(base_scenario, "a.toml");
    s.particles.species.clear();
    EXPECT_THROW(sim::validate(s, "code"), ParameterError);
}

// The Letter's composite drum holds 610 beads of 4.0 mm and 2,499 of 2.5 mm in equal volumes. A
// drum whose half-solid volume F V p / 2 is exactly that of 610 beads of 4 mm gives those
// numbers: 610 (4 / 2.5)^3 = 2498.56, rounded to 2499.
TEST(SimScenario, CountsOfTheLettersCompositeDrum) {
    sim::Scenario s = sim::parse_scenario(base_scenario, "letter.toml");
    s.particles.fill = 0.5;
    s.particles.packing = 0.6;
    const double bead_m3 = std::numbers::pi / 6.0 * 0.004 * 0.004 * 0.004;  // 3.3510e-8
    const double drum_m3 = 2.0 * 610.0 * bead_m3 / (0.5 * 0.6);
    EXPECT_NEAR(drum_m3, 1.362753e-4, 1e-10);
    EXPECT_EQ(sim::species_counts(s, drum_m3), (std::vector<std::int64_t>{610, 2499}));

    // Unequal shares, fill and packing on chosen numbers: V = 1e-3 m^3, F = 0.4, p = 0.62,
    // solid 2.48e-4 m^3; 30 % of it in 4 mm beads: 7.44e-5 / 3.35103e-8 = 2220.21 -> 2220;
    // 70 % in 2.5 mm beads: 1.736e-4 / 8.18123e-9 = 21219.24 -> 21219.
    s.particles.fill = 0.4;
    s.particles.packing = 0.62;
    s.particles.species[0].volume_fraction = 0.3;
    s.particles.species[1].volume_fraction = 0.7;
    EXPECT_EQ(sim::species_counts(s, 1e-3), (std::vector<std::int64_t>{2220, 21219}));

    // A count overrides the fill.
    s.particles.species[0].count = 17;
    s.particles.species[0].volume_fraction = 1.0;
    s.particles.species[1].volume_fraction = 1.0;
    // 2.48e-4 / 8.18123e-9 = 30313.2 -> 30313
    EXPECT_EQ(sim::species_counts(s, 1e-3), (std::vector<std::int64_t>{17, 30313}));
}

// The mean volume of a uniform spread of diameters, (1 + spread^2) pi/6 d^3, against the mean of
// d^3 over many diameters evenly spaced in d (1 +- spread) (midpoints).
TEST(SimScenario, MeanSphereVolumeOfASpread) {
    const double d = 0.0035, spread = 0.3 / 3.5;
    const int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double di = d * (1.0 - spread + 2.0 * spread * (i + 0.5) / n);
        sum += std::numbers::pi / 6.0 * di * di * di;
    }
    EXPECT_NEAR(sim::mean_sphere_volume(d, spread) / (sum / n), 1.0, 1e-9);
    EXPECT_NEAR(sim::mean_sphere_volume(d, spread) / sim::mean_sphere_volume(d, 0.0),
                1.0073469387755, 1e-12);
    // The paper's mono beads: a 1 litre drum, F = 0.5, p = 0.6: 3e-4 / 2.26142e-8 = 13265.98.
    sim::Scenario s = sim::parse_scenario(base_scenario, "mono.toml");
    s.particles.species.resize(1);
    s.particles.species[0] = {"mono", d, spread, 1.0, 1, std::nullopt};
    EXPECT_EQ(sim::species_counts(s, 1e-3), (std::vector<std::int64_t>{13266}));
}

TEST(SimScenario, CountsThatCannotBeAreRefused) {
    sim::Scenario s = sim::parse_scenario(base_scenario, "c.toml");
    // Too small a drum for one bead of 4 mm at half the solid volume.
    try {
        sim::species_counts(s, 1e-7);
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("c.toml: particles.species[0]: ", 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("gives no particle"), std::string::npos);
    }
    // More tracers than particles: a drum of 4.5e-7 m^3 holds 0.15 of it, 6.75e-8 m^3, in beads
    // of 4 mm: 2.01 -> 2.
    s.particles.species[0].tracers = 3;
    try {
        sim::species_counts(s, 4.5e-7);
        FAIL() << "accepted";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("particles.species[0].tracers: 3 is more than the 2"),
                  std::string::npos)
            << e.what();
    }
    // Counts whose solid volume exceeds 0.74 of the drum.
    s = sim::parse_scenario(base_scenario, "c.toml");
    s.particles.species[0].count = 1000;
    s.particles.species[0].volume_fraction = 1.0;
    s.particles.species[1].volume_fraction = 1.0;
    // 1000 beads of 4 mm: 3.35e-5 m^3, and the small ones 0.5 * 0.6 of the drum.
    EXPECT_THROW(sim::species_counts(s, 4e-5), ParameterError);  // 4.55e-5 > 0.74 * 4e-5
    EXPECT_NO_THROW(sim::species_counts(s, 1e-4));               // 6.35e-5 <= 0.74 * 1e-4
    EXPECT_THROW(sim::species_counts(s, 0.0), ParameterError);
    EXPECT_THROW(sim::species_counts(s, std::nan("")), ParameterError);
}

// ---- [contact]: the models, the new keys and the pairs ----

// base_scenario with the Hertz model: a Young's modulus and a time step of its own.
std::string hertz_base() {
    return replaced(base_scenario, "[contact]\ncontact_time = 1e-4\n[run]\ndt = 0.0",
                    "[contact]\nmodel = \"hertz\"\nyoungs_modulus = 6.3e10\n[run]\ndt = 1e-6");
}

// base_scenario with two [[contact.pair]]: the species in the reverse order, and a species and the
// walls.
const char* const pair_tables = R"([[contact.pair]]
between = ["small", "large"]
restitution = 0.6
friction = 0.3
[[contact.pair]]
between = ["large", "wall"]
contact_time = 2e-4
rolling_friction = 0.05
)";

std::string pairs_base() {
    return replaced(base_scenario, "[run]", std::string(pair_tables) + "[run]");
}

// Today's keys give today's contact, whatever the new keys' defaults: the defaults of the spec
// (2/7, 0.25, clipped, unset wall values) stated here as numbers.
TEST(SimScenarioContact, TodaysKeysGiveTodaysContact) {
    const sim::Scenario s = sim::parse_scenario(
        replaced(base_scenario, "contact_time = 1e-4",
                 "contact_time = 2e-4\nrestitution = 0.7\nfriction = 0.4\nrolling_friction = "
                 "0.01\nwall_friction = 0.3"),
        "old.toml");
    const sim::ContactSpec& c = s.contact;
    EXPECT_EQ(c.model, sim::ContactModelKind::linear);
    EXPECT_EQ(c.contact_time, 2e-4);
    EXPECT_EQ(c.restitution, 0.7);
    EXPECT_EQ(c.friction, 0.4);
    EXPECT_EQ(c.rolling_friction, 0.01);
    EXPECT_EQ(c.wall_friction, 0.3);
    EXPECT_EQ(c.tangential_stiffness_ratio, 2.0 / 7.0);
    EXPECT_EQ(c.youngs_modulus, 0.0);
    EXPECT_EQ(c.poisson_ratio, 0.25);
    EXPECT_FALSE(c.wall_contact_time || c.wall_restitution || c.wall_rolling_friction ||
                 c.wall_youngs_modulus || c.wall_poisson_ratio);
    EXPECT_TRUE(c.clip_normal_force);
    EXPECT_TRUE(c.pairs.empty());
    // No [contact] at all: the old defaults.
    const sim::Scenario none = sim::parse_scenario(
        replaced(base_scenario, "[contact]\ncontact_time = 1e-4\n", ""), "none.toml");
    EXPECT_EQ(none.contact.contact_time, 1e-4);
    EXPECT_EQ(none.contact.restitution, 0.8);
    EXPECT_EQ(none.contact.friction, 0.5);
    EXPECT_EQ(none.contact.rolling_friction, 0.0);
    EXPECT_EQ(none.contact.wall_friction, 0.5);
    EXPECT_EQ(none.effective_dt(), 2e-6);
}

TEST(SimScenarioContact, EveryNewKeyIsRead) {
    const sim::Scenario lin = sim::parse_scenario(
        replaced(base_scenario, "contact_time = 1e-4",
                 "model = \"linear\"\ncontact_time = 1e-4\ntangential_stiffness_ratio = 0.4\n"
                 "wall_contact_time = 2e-4\nwall_restitution = 0.6\nwall_rolling_friction = 0.02\n"
                 "clip_normal_force = false"),
        "linear.toml");
    EXPECT_EQ(lin.contact.model, sim::ContactModelKind::linear);
    EXPECT_EQ(lin.contact.tangential_stiffness_ratio, 0.4);
    EXPECT_EQ(lin.contact.wall_contact_time, 2e-4);
    EXPECT_EQ(lin.contact.wall_restitution, 0.6);
    EXPECT_EQ(lin.contact.wall_rolling_friction, 0.02);
    EXPECT_FALSE(lin.contact.clip_normal_force);

    const sim::Scenario hz = sim::parse_scenario(
        replaced(hertz_base(), "youngs_modulus = 6.3e10",
                 "youngs_modulus = 6.3e10\npoisson_ratio = 0.22\nwall_youngs_modulus = 2e11\n"
                 "wall_poisson_ratio = 0.3\nwall_restitution = 0.5\nwall_rolling_friction = 0.01\n"
                 "restitution = 0.9\nclip_normal_force = false"),
        "hertz.toml");
    EXPECT_EQ(hz.contact.model, sim::ContactModelKind::hertz);
    EXPECT_EQ(hz.contact.youngs_modulus, 6.3e10);
    EXPECT_EQ(hz.contact.poisson_ratio, 0.22);
    EXPECT_EQ(hz.contact.wall_youngs_modulus, 2e11);
    EXPECT_EQ(hz.contact.wall_poisson_ratio, 0.3);
    EXPECT_EQ(hz.contact.wall_restitution, 0.5);
    EXPECT_EQ(hz.contact.wall_rolling_friction, 0.01);
    EXPECT_EQ(hz.contact.restitution, 0.9);
    EXPECT_FALSE(hz.contact.clip_normal_force);
    EXPECT_EQ(hz.effective_dt(), 1e-6);
    // Hertz defaults: nu = 0.25, the walls' material the beads'.
    const sim::Scenario plain = sim::parse_scenario(hertz_base(), "hertz.toml");
    EXPECT_EQ(plain.contact.poisson_ratio, 0.25);
    EXPECT_FALSE(plain.contact.wall_youngs_modulus || plain.contact.wall_poisson_ratio);
    // Poisson's ratio: -1 < nu <= 0.5, both ends of the open side just inside.
    for (const char* nu : {"poisson_ratio = 0.5", "poisson_ratio = -0.99"}) {
        EXPECT_NO_THROW(sim::parse_scenario(replaced(hertz_base(), "youngs_modulus = 6.3e10",
                                                     std::string("youngs_modulus = 6.3e10\n") + nu),
                                            "nu.toml"))
            << nu;
    }
}

TEST(SimScenarioContact, NewKeysAreRefusedOutOfRangeAndWithTheWrongModel) {
    const char* const at = "contact_time = 1e-4";
    const auto with = [&](const char* line) { return std::string(at) + "\n" + line; };
    const std::string lines[][3] = {
        {with("tangential_stiffness_ratio = 0"), "contact.tangential_stiffness_ratio",
         "0 is out of range (allowed: tangential_stiffness_ratio > 0)"},
        {with("tangential_stiffness_ratio = -1"), "contact.tangential_stiffness_ratio",
         "out of range"},
        {with("youngs_modulus = 1e9"), "contact.youngs_modulus",
         "not used by the linear model (used by: hertz)"},
        {with("poisson_ratio = 0.3"), "contact.poisson_ratio", "not used by the linear model"},
        {with("wall_youngs_modulus = 1e9"), "contact.wall_youngs_modulus",
         "not used by the linear model"},
        {with("wall_poisson_ratio = 0.3"), "contact.wall_poisson_ratio",
         "not used by the linear model"},
        {with("wall_contact_time = 0"), "contact.wall_contact_time",
         "(allowed: wall_contact_time > 0 s)"},
        {with("wall_restitution = 1.5"), "contact.wall_restitution",
         "(allowed: 0 < wall_restitution <= 1)"},
        {with("wall_restitution = 0"), "contact.wall_restitution", "out of range"},
        {with("wall_rolling_friction = -0.1"), "contact.wall_rolling_friction",
         "(allowed: wall_rolling_friction >= 0)"},
        {with("clip_normal_force = 1"), "contact.clip_normal_force",
         "expected a boolean (true or false), got an integer"},
        {with("clip_normal_force = \"yes\""), "contact.clip_normal_force", "got a string"},
        {with("model = \"hooke\""), "contact.model",
         "\"hooke\" is not a contact model (allowed: \"linear\", \"hertz\")"},
        {with("model = 1"), "contact.model", "expected a string, got an integer"},
        {with("wall_contact_time = \"short\""), "contact.wall_contact_time",
         "expected a number, got a string"},
    };
    for (const auto& l : lines) {
        expect_refused(replaced(base_scenario, at, l[0]), "bad.toml",
                       {at, l[0].c_str(), l[1].c_str(), l[2].c_str()});
    }

    const std::string hertz = hertz_base();
    const BadCase cases[] = {
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\ncontact_time = 1e-4",
         "contact.contact_time", "not used by the hertz model (used by: linear)"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\ntangential_stiffness_ratio = 0.3",
         "contact.tangential_stiffness_ratio", "not used by the hertz model"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\nwall_contact_time = 1e-4",
         "contact.wall_contact_time", "not used by the hertz model"},
        // The model chooses the keys wherever it stands in the table.
        {"model = \"hertz\"\nyoungs_modulus = 6.3e10",
         "contact_time = 1e-4\nyoungs_modulus = 6.3e10\nmodel = \"hertz\"", "contact.contact_time",
         "not used by the hertz model"},
        {"youngs_modulus = 6.3e10\n", "", "contact.youngs_modulus",
         "missing (Pa, the beads' Young's modulus"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 0", "contact.youngs_modulus",
         "0 Pa is out of range (allowed: youngs_modulus > 0 Pa)"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = -1e9", "contact.youngs_modulus",
         "out of range"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\npoisson_ratio = 0.51",
         "contact.poisson_ratio", "(allowed: -1 < poisson_ratio <= 0.5)"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\npoisson_ratio = -1",
         "contact.poisson_ratio", "out of range"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\nwall_youngs_modulus = 0",
         "contact.wall_youngs_modulus", "(allowed: wall_youngs_modulus > 0 Pa)"},
        {"youngs_modulus = 6.3e10", "youngs_modulus = 6.3e10\nwall_poisson_ratio = 0.6",
         "contact.wall_poisson_ratio", "(allowed: -1 < wall_poisson_ratio <= 0.5)"},
        {"dt = 1e-6", "dt = 0.0", "run.dt",
         "give run.dt: with model = \"hertz\" the contact time depends on the impact speed"},
        {"[run]\ndt = 1e-6\n", "", "run.dt", "give run.dt"},
    };
    for (const BadCase& c : cases) expect_refused(replaced(hertz, c.from, c.to), "bad.toml", c);
    EXPECT_NO_THROW(sim::parse_scenario(hertz, "bad.toml"));
}

TEST(SimScenarioContact, PairsAreRead) {
    const sim::Scenario s = sim::parse_scenario(pairs_base(), "pairs.toml");
    ASSERT_EQ(s.contact.pairs.size(), 2u);
    const sim::PairContactSpec& a = s.contact.pairs[0];
    const sim::PairContactSpec& b = s.contact.pairs[1];
    EXPECT_EQ(a.first, "small");
    EXPECT_EQ(a.second, "large");
    EXPECT_EQ(a.restitution, 0.6);
    EXPECT_EQ(a.friction, 0.3);
    EXPECT_FALSE(a.contact_time || a.rolling_friction);
    EXPECT_EQ(b.first, "large");
    EXPECT_EQ(b.second, "wall");
    EXPECT_EQ(b.contact_time, 2e-4);
    EXPECT_EQ(b.rolling_friction, 0.05);
    EXPECT_FALSE(b.restitution || b.friction);
}

TEST(SimScenarioContact, PairsThatCannotBeAreRefused) {
    const std::string text = pairs_base();
    const BadCase cases[] = {
        {"[\"small\", \"large\"]", "[\"smal\", \"large\"]", "contact.pair[0].between",
         "\"smal\" is not a species (allowed: \"large\", \"small\", or \"wall\")"},
        {"[\"large\", \"wall\"]", "[\"large\", \"walls\"]", "contact.pair[1].between",
         "\"walls\" is not a species"},
        {"[\"large\", \"wall\"]", "[\"wall\", \"wall\"]", "contact.pair[1].between",
         "[\"wall\", \"wall\"] is not a pair"},
        // The same pair twice, in the other order and in the same one.
        {"[\"large\", \"wall\"]", "[\"large\", \"small\"]", "contact.pair[1].between",
         "[\"large\", \"small\"] is already contact.pair[0] (allowed: one [[contact.pair]] per "
         "pair, in either order)"},
        {"[\"large\", \"wall\"]", "[\"small\", \"large\"]", "contact.pair[1].between",
         "is already contact.pair[0]"},
        {"restitution = 0.6\nfriction = 0.3\n", "", "contact.pair[0]",
         "no value (allowed: one or more of contact_time, restitution, friction, "
         "rolling_friction)"},
        {"between = [\"small\", \"large\"]\n", "", "contact.pair[0].between",
         "missing (the two species, or a species and \"wall\""},
        {"[\"small\", \"large\"]", "\"small\"", "contact.pair[0].between",
         "expected two names (between = [\"large\", \"small\"], or a species and \"wall\"), got "
         "a string"},
        {"[\"small\", \"large\"]", "[\"small\", \"large\", \"wall\"]", "contact.pair[0].between",
         "got an array of 3 values"},
        {"[\"small\", \"large\"]", "[\"small\", 1]", "contact.pair[0].between",
         "got an array of other values"},
        {"restitution = 0.6", "restitutio = 0.6", "contact.pair[0].restitutio",
         "unknown key (allowed in contact.pair[0]: between, contact_time, restitution, friction, "
         "rolling_friction)"},
        {"restitution = 0.6", "restitution = 0", "contact.pair[0].restitution",
         "(allowed: 0 < restitution <= 1)"},
        {"friction = 0.3", "friction = -1", "contact.pair[0].friction", "out of range"},
        {"contact_time = 2e-4", "contact_time = 0", "contact.pair[1].contact_time", "out of range"},
        {"contact_time = 2e-4", "contact_time = true", "contact.pair[1].contact_time",
         "expected a number, got a boolean"},
    };
    for (const BadCase& c : cases) expect_refused(replaced(text, c.from, c.to), "bad.toml", c);
    // With the Hertz model, a pair's contact_time is not used.
    const std::string hertz = replaced(hertz_base(), "[run]", std::string(pair_tables) + "[run]");
    expect_refused(
        hertz, "bad.toml",
        {"", "", "contact.pair[1].contact_time", "not used by the hertz model (used by: linear)"});
    expect_refused(replaced(hertz, "contact_time = 2e-4\nrolling_friction = 0.05\n", ""),
                   "bad.toml",
                   {"", "", "contact.pair[1]",
                    "no value (allowed: one or more of restitution, friction, rolling_friction)"});
    // "wall" is the walls' name in a pair, and no species'.
    expect_refused(replaced(base_scenario, "name = \"small\"", "name = \"wall\""), "bad.toml",
                   {"", "", "particles.species[1].name", "\"wall\" names the walls"});
}

// The linear model's dt limits against the shortest contact of every pair: beads, the walls'
// own contact_time, a named pair's.
TEST(SimScenarioContact, TheTimeStepIsCheckedAgainstTheShortestContactOfEveryPair) {
    const std::string base = replaced(base_scenario, "dt = 0.0", "dt = 5e-6");  // t_c / 10 = 1e-5
    EXPECT_NO_THROW(sim::parse_scenario(base, "dt.toml"));
    const BadCase cases[] = {
        {"contact_time = 1e-4", "contact_time = 1e-4\nwall_contact_time = 4e-5", "run.dt",
         "run.dt = 5e-06 s is above contact_time/10 = 4e-06 s of the pair [\"large\", "
         "\"wall\"]"},
        {"[run]", "[[contact.pair]]\nbetween = [\"small\", \"large\"]\ncontact_time = 3e-5\n[run]",
         "run.dt", "above contact_time/10 = 3e-06 s of the pair [\"large\", \"small\"]"},
        {"[run]", "[[contact.pair]]\nbetween = [\"small\", \"wall\"]\ncontact_time = 4.9e-5\n[run]",
         "run.dt", "above contact_time/10 = 4.9e-06 s of the pair [\"small\", \"wall\"]"},
    };
    for (const BadCase& c : cases) expect_refused(replaced(base, c.from, c.to), "dt.toml", c);
    EXPECT_NO_THROW(sim::parse_scenario(
        replaced(base, "contact_time = 1e-4", "contact_time = 1e-4\nwall_contact_time = 6e-5"),
        "dt.toml"));
    // dt = 0 chooses the shortest contact time / 50.
    const sim::Scenario s =
        sim::parse_scenario(replaced(base_scenario, "contact_time = 1e-4",
                                     "contact_time = 1e-4\nwall_contact_time = 5e-5"),
                            "dt.toml");
    EXPECT_DOUBLE_EQ(s.effective_dt(), 1e-6);
    const sim::Scenario p = sim::parse_scenario(
        replaced(base_scenario, "[run]",
                 "[[contact.pair]]\nbetween = [\"small\", \"small\"]\ncontact_time = 4e-5\n[run]"),
        "dt.toml");
    EXPECT_DOUBLE_EQ(p.effective_dt(), 8e-7);
}

TEST(SimScenarioWarnings, ATimeStepAboveAShortestContactOver20IsWarnedOf) {
    const auto warnings = [](const std::string& text) {
        return sim::scenario_warnings(sim::parse_scenario(text, "w.toml"));
    };
    // t_c = 1e-4 s: t_c / 20 = 5e-6 s.
    EXPECT_TRUE(warnings(base_scenario).empty());  // dt = 0: t_c / 50
    EXPECT_TRUE(warnings(replaced(base_scenario, "dt = 0.0", "dt = 5e-6")).empty());
    const std::vector<std::string> w = warnings(replaced(base_scenario, "dt = 0.0", "dt = 6e-6"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0],
              "w.toml: run.dt: run.dt = 6e-06 s is above contact_time/20 = 5e-06 s of the pair "
              "[\"large\", \"large\"]: contacts are integrated in fewer than 20 steps; t_c/50 is "
              "the usual choice");
    // A pair's shorter contact: 3e-5 / 20 = 1.5e-6 s < dt = 2e-6 s < 3e-5 / 10.
    const std::vector<std::string> p = warnings(
        replaced(replaced(base_scenario, "dt = 0.0", "dt = 2e-6"), "[run]",
                 "[[contact.pair]]\nbetween = [\"small\", \"wall\"]\ncontact_time = 3e-5\n[run]"));
    ASSERT_EQ(p.size(), 1u);
    EXPECT_NE(p[0].find("contact_time/20 = 1.5e-06 s of the pair [\"small\", \"wall\"]"),
              std::string::npos)
        << p[0];
    // The rule is the linear model's.
    EXPECT_TRUE(warnings(replaced(hertz_base(), "dt = 1e-6", "dt = 1e-5")).empty());
}

// ---- The largest bead fits the drum (each of these was accepted before) ----

TEST(SimScenarioFits, SectionsNarrowerThanTheLargestBeadAreRefused) {
    // d_max = 4 mm (the large beads, no spread).
    expect_refused(replaced(base_scenario, "width = 0.02", "width = 0.0039"), "fit.toml",
                   {"", "", "drum.section[0].width",
                    "0.0039 m is below d_max = 0.004 m, the largest bead's diameter (species "
                    "\"large\": diameter (1 + spread)) (allowed: width >= d_max)"});
    EXPECT_NO_THROW(
        sim::parse_scenario(replaced(base_scenario, "width = 0.02", "width = 0.004"), "f"));
    // With a spread: d (1 + spread) = 5 mm.
    const std::string spread =
        replaced(base_scenario, "diameter = 0.004", "diameter = 0.004\nspread = 0.25");
    expect_refused(replaced(spread, "width = 0.02", "width = 0.0045"), "fit.toml",
                   {"", "", "drum.section[0].width", "below d_max = 0.005 m"});
    // The second section, and the largest bead from the species of smaller mean diameter:
    // 2.5 mm (1 + 0.8) = 4.5 mm.
    const std::string small =
        replaced(base_scenario, "diameter = 0.0025", "diameter = 0.0025\nspread = 0.8");
    expect_refused(
        replaced(replaced(small, "width = 0.02", "width = 0.03"), "width = 0.02", "width = 0.0042"),
        "fit.toml",
        {"", "", "drum.section[1].width",
         "0.0042 m is below d_max = 0.0045 m, the largest bead's diameter (species "
         "\"small\""});
}

TEST(SimScenarioFits, APeriodicDrumShorterThanTheNeighbourListsMinimumImageIsRefused) {
    // 2.2 d_max = 8.8 mm; two sections of 4.3 mm, each wider than a bead.
    const std::string periodic =
        replaced(base_scenario, "omega = 0", "omega = 0\naxial = \"periodic\"");
    const auto widths = [](const std::string& text, const char* w) {
        return replaced(replaced(text, "width = 0.02", w), "width = 0.02", w);
    };
    expect_refused(widths(periodic, "width = 0.0043"), "fit.toml",
                   {"", "", "drum.axial",
                    "\"periodic\" with a drum 0.0086 m long (its sections' widths), below 2.2 "
                    "d_max = 0.0088 m, d_max = 0.004 m the largest bead's diameter (species "
                    "\"large\""});
    EXPECT_NO_THROW(sim::parse_scenario(widths(periodic, "width = 0.0045"), "fit.toml"));
    EXPECT_NO_THROW(
        sim::parse_scenario(widths(base_scenario, "width = 0.0043"), "fit.toml"));  // walls
}

// A bead of radius r_max fits a cross-section when its inradius is above r_max: R for a circle,
// R cos(pi/n) for a polygon, R cos(pi m/n) / cos(pi (m-1)/n) for a star. Just above and just
// below the circumradius that gives r_max, for several shapes.
TEST(SimScenarioFits, TheLargestBeadFitsEveryCrossSection) {
    struct Shape {
        const char* lines;
        double inradius_over_r;
    };
    const double pi = std::numbers::pi;
    const Shape shapes[] = {
        {"shape = \"circle\"", 1.0},
        {"shape = \"polygon\"\nn = 3", std::cos(pi / 3.0)},
        {"shape = \"polygon\"\nn = 5", std::cos(pi / 5.0)},
        {"shape = \"polygon\"\nn = 6", std::cos(pi / 6.0)},
        {"shape = \"star\"\nn = 5\nm = 2", (3.0 - std::sqrt(5.0)) / 2.0},  // 1 / phi^2
        {"shape = \"star\"\nn = 7\nm = 2", std::cos(2.0 * pi / 7.0) / std::cos(pi / 7.0)},
        {"shape = \"star\"\nn = 7\nm = 3", std::cos(3.0 * pi / 7.0) / std::cos(2.0 * pi / 7.0)},
        {"shape = \"star\"\nn = 8\nm = 3", std::cos(3.0 * pi / 8.0) / std::cos(2.0 * pi / 8.0)},
    };
    const double r_max = 0.002;  // beads of 4 mm
    for (const Shape& sh : shapes) {
        SCOPED_TRACE(sh.lines);
        const auto text = [&](double factor) {
            char r[40];
            std::snprintf(r, sizeof r, "%.17g", factor * r_max / sh.inradius_over_r);
            return std::string("[drum]\n[[drum.section]]\n") + sh.lines + "\ncircumradius = " + r +
                   "\nwidth = 0.01\n[[particles.species]]\nname = \"large\"\ndiameter = 0.004\n";
        };
        EXPECT_NO_THROW(sim::parse_scenario(text(1.001), "fit.toml"));
        expect_refused(text(0.999), "fit.toml",
                       {"", "", "drum.section[0].circumradius",
                        "not above r_max = 0.002 m, the largest bead's radius (species "
                        "\"large\": diameter (1 + spread) / 2)"});
    }
}

// ---- The round trip of the new keys ----

TEST(SimScenarioContact, ToTomlReadsBackHertzPairsAndEveryOptional) {
    sim::Scenario hz = sim::parse_scenario(base_scenario, "a.toml");
    hz.contact.model = sim::ContactModelKind::hertz;
    hz.contact.contact_time = sim::ContactSpec{}.contact_time;  // not used by Hertz
    hz.contact.restitution = 0.1 + 0.2;
    hz.contact.youngs_modulus = 6.3e10 / 3.0;
    hz.contact.poisson_ratio = 1.0 / 3.0;
    hz.contact.wall_youngs_modulus = 2e11 / 7.0;
    hz.contact.wall_poisson_ratio = 0.5;
    hz.contact.wall_restitution = 0.55;
    hz.contact.wall_rolling_friction = 0.013;
    hz.contact.clip_normal_force = false;
    hz.contact.pairs = {{"small", "large", std::nullopt, 0.6, 0.35, std::nullopt},
                        {"large", "wall", std::nullopt, std::nullopt, 0.2, 1.0 / 70.0},
                        {"small", "small", std::nullopt, 0.7, std::nullopt, std::nullopt}};
    hz.run.dt = 1e-6;
    sim::validate(hz, "code");

    sim::Scenario lin = sim::parse_scenario(base_scenario, "a.toml");
    lin.contact.tangential_stiffness_ratio = 0.4;
    lin.contact.wall_contact_time = 7e-5 / 3.0;
    lin.contact.wall_restitution = 0.45;
    lin.contact.wall_rolling_friction = 0.002;
    lin.contact.pairs = {{"large", "small", 8e-5, 0.6, 0.1, 0.001},
                         {"wall", "small", 9e-5, std::nullopt, std::nullopt, std::nullopt}};
    lin.run.dt = 2e-6;
    sim::validate(lin, "code");

    for (const sim::Scenario* s : {&hz, &lin}) {
        const std::string text = sim::to_toml(*s);
        const sim::Scenario back = sim::parse_scenario(text, "a.toml");
        EXPECT_EQ(back, *s) << text;
        EXPECT_EQ(sim::to_toml(back), text);
    }
    const std::string text = sim::to_toml(hz);
    // The model's keys only, and the pairs.
    for (const char* key :
         {"model = \"hertz\"", "youngs_modulus = 2.1e+10", "clip_normal_force = false",
          "[[contact.pair]]", "between = [\"small\", \"large\"]",
          "between = [\"large\", \"wall\"]"}) {
        EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
    }
    EXPECT_EQ(text.find("wall_contact_time"), std::string::npos) << text;
    EXPECT_EQ(text.find("contact_time ="), std::string::npos) << text;
    EXPECT_EQ(text.find("tangential_stiffness_ratio"), std::string::npos) << text;
    // Unset optionals read back unset.
    const sim::Scenario plain = sim::parse_scenario(base_scenario, "a.toml");
    const std::string plain_text = sim::to_toml(plain);
    EXPECT_NE(plain_text.find("# wall_contact_time: unset"), std::string::npos) << plain_text;
    const sim::Scenario plain_back = sim::parse_scenario(plain_text, "a.toml");
    EXPECT_FALSE(plain_back.contact.wall_contact_time || plain_back.contact.wall_restitution ||
                 plain_back.contact.wall_rolling_friction);
    // A change in a pair or an optional makes them differ: the comparison is not vacuous.
    sim::Scenario changed = sim::parse_scenario(text, "back.toml");
    changed.contact.pairs[1].rolling_friction.reset();
    EXPECT_FALSE(changed == hz);
    changed = sim::parse_scenario(text, "back.toml");
    changed.contact.wall_poisson_ratio.reset();
    EXPECT_FALSE(changed == hz);
}

TEST(SimScenarioContact, ValidateChecksContactsBuiltInCode) {
    const sim::Scenario base = sim::parse_scenario(base_scenario, "a.toml");
    const auto message = [](const sim::Scenario& s) {
        try {
            sim::validate(s, "code");
        } catch (const ParameterError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    sim::Scenario s = base;
    s.contact.youngs_modulus = 1e9;
    EXPECT_EQ(message(s).rfind("code: contact.youngs_modulus: not used by the linear model", 0), 0u)
        << message(s);
    s = base;
    s.contact.model = sim::ContactModelKind::hertz;
    s.run.dt = 1e-6;
    EXPECT_EQ(message(s).rfind("code: contact.youngs_modulus: 0 Pa is out of range", 0), 0u)
        << message(s);
    s.contact.youngs_modulus = 1e9;
    EXPECT_EQ(message(s), "accepted");
    s.contact.wall_contact_time = 1e-4;
    EXPECT_EQ(message(s).rfind("code: contact.wall_contact_time: not used by the hertz model", 0),
              0u)
        << message(s);
    s = base;
    s.contact.pairs = {{"large", "", std::nullopt, 0.5, std::nullopt, std::nullopt}};
    EXPECT_EQ(message(s).rfind("code: contact.pair[0].between: \"\" is not a species", 0), 0u)
        << message(s);
}

// docs/scenarios.md holds every key table between <!-- keys:TABLE --> and <!-- /keys -->,
// exactly as the code generates it.
TEST(SimScenarioReference, TheDocsTablesAreTheGeneratedOnes) {
    std::ifstream in(std::string(PEPTKIT_SOURCE_DIR) + "/docs/scenarios.md");
    ASSERT_TRUE(in) << "docs/scenarios.md";
    std::stringstream doc;
    doc << in.rdbuf();
    const std::string text = doc.str();
    const std::vector<std::string> tables = sim::scenario_tables();
    EXPECT_EQ(tables.size(), 8u);
    std::size_t markers = 0;
    for (auto at = text.find("<!-- keys:"); at != std::string::npos;
         at = text.find("<!-- keys:", at + 1)) {
        ++markers;
    }
    EXPECT_EQ(markers, tables.size()) << "one <!-- keys:TABLE --> per table, no other";
    for (const std::string& t : tables) {
        SCOPED_TRACE(t);
        const std::string open = "<!-- keys:" + t + " -->\n";
        const auto begin = text.find(open);
        ASSERT_NE(begin, std::string::npos) << open;
        EXPECT_EQ(text.find(open, begin + 1), std::string::npos) << "twice";
        const auto from = begin + open.size();
        const auto end = text.find("<!-- /keys -->", from);
        ASSERT_NE(end, std::string::npos);
        const std::string generated = sim::scenario_key_table_markdown(t);
        EXPECT_EQ(text.substr(from, end - from), generated)
            << "docs/scenarios.md's table of [" << t << "] differs from the code's:\n"
            << generated;
        // Every key of the table has its row.
        EXPECT_GE(static_cast<long>(std::count(generated.begin(), generated.end(), '\n')), 3);
    }
    EXPECT_THROW(sim::scenario_key_table_markdown("drums"), std::invalid_argument);
    const std::string all = sim::scenario_key_tables_markdown();
    EXPECT_NE(all.find("### [[contact.pair]]\n\n| Key |"), std::string::npos) << all;
    EXPECT_NE(all.find("| `youngs_modulus` | number | Pa | required |"), std::string::npos) << all;
}

// The [contact] examples of docs/scenarios.md, each put into base_scenario's drum, read to what the
// page says of them.
TEST(SimScenarioReference, TheDocsContactExamplesRead) {
    std::ifstream in(std::string(PEPTKIT_SOURCE_DIR) + "/docs/scenarios.md");
    ASSERT_TRUE(in) << "docs/scenarios.md";
    std::stringstream doc;
    doc << in.rdbuf();
    const std::string text = doc.str();
    std::vector<sim::Scenario> read;
    const std::string open = "```toml\n[contact]\n";
    for (auto at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
        const auto begin = at + 8;
        const auto end = text.find("```\n", begin);
        ASSERT_NE(end, std::string::npos);
        read.push_back(sim::parse_scenario(
            replaced(base_scenario, "[contact]\ncontact_time = 1e-4\n[run]\ndt = 0.0\n",
                     text.substr(begin, end - begin)),
            "example.toml"));
    }
    ASSERT_EQ(read.size(), 2u);
    const sim::ContactSpec& hz = read[0].contact;
    EXPECT_EQ(hz.model, sim::ContactModelKind::hertz);
    EXPECT_EQ(hz.youngs_modulus, 1e7);
    EXPECT_EQ(hz.wall_youngs_modulus, 5e7);
    EXPECT_EQ(hz.wall_poisson_ratio, 0.3);
    EXPECT_EQ(read[0].effective_dt(), 1e-6);
    // The pairs, through the precedence of contact_spec.hpp: species 0 is "large", 1 "small".
    const sim::ContactSpec& lin = read[1].contact;
    ASSERT_EQ(lin.pairs.size(), 3u);
    const std::vector<std::string> names{"large", "small"};
    EXPECT_EQ(sim::resolve_pair(lin, names, 0, 0).friction, 0.3);
    EXPECT_EQ(sim::resolve_pair(lin, names, 0, 1).friction, 0.5);
    EXPECT_EQ(sim::resolve_pair(lin, names, 0, -1).friction, 0.2);
    EXPECT_EQ(sim::resolve_pair(lin, names, 0, -1).rolling_friction, 0.01);
    EXPECT_EQ(sim::resolve_pair(lin, names, 1, -1).friction, 0.4);
    EXPECT_EQ(sim::resolve_pair(lin, names, 1, -1).contact_time, 2e-4);
    EXPECT_EQ(sim::resolve_pair(lin, names, 1, -1).restitution, 0.6);
    EXPECT_DOUBLE_EQ(read[1].effective_dt(), 2e-6);  // the shortest, 1e-4 s, / 50
}

}  // namespace

TEST(SimScenarioDrum, FictitiousForcesAreReadAndRefusedWithTurningWalls) {
    const sim::Scenario plain = sim::parse_scenario(base_scenario, "base.toml");
    EXPECT_FALSE(plain.drum.fictitious_forces);
    const std::string with =
        replaced(base_scenario, "omega = 0", "omega = 0\nfictitious_forces = true");
    const sim::Scenario s = sim::parse_scenario(with, "f.toml");
    EXPECT_TRUE(s.drum.fictitious_forces);
    EXPECT_EQ(sim::parse_scenario(sim::to_toml(s), "back.toml"), s);
    expect_refused(replaced(with, "omega = 0", "omega = 0\nrotation = \"walls\""), "f.toml",
                   {"", "", "drum.fictitious_forces", "true with rotation = \"walls\""});
    expect_refused(replaced(base_scenario, "omega = 0", "omega = 0\nfictitious_forces = 1"),
                   "f.toml", {"", "", "drum.fictitious_forces", "expected a boolean"});
}
