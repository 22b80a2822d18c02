// A whole run of a small scenario: the H5MD file it writes holds the simulated state (read back
// against an independent Simulation advanced to the same step, turned into the lab frame and
// the drum's by the test itself, energies and centres of mass summed by the test), opens in the
// core's track reader, and a run interrupted with a checkpoint and resumed writes the same file,
// value for value, as an uninterrupted one.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/interrupt.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/sim/checkpoint.hpp"
#include "peptkit/sim/drum_mesh.hpp"
#include "peptkit/sim/run.hpp"
#include "peptkit/sim/scenario.hpp"
#include "peptkit/sim/simulation.hpp"
#include "peptkit/sim/stl_file.hpp"

using namespace peptkit;
using namespace peptkit::core;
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
    "/observables/centre_of_mass/value", "/observables/section_count/value",
    "/observables/kinetic_energy_translational/value",
    "/observables/kinetic_energy_rotational/value",
    "/observables/kinetic_energy_translational_by_species/value",
    "/observables/kinetic_energy_rotational_by_species/value",
    // Measured at the end of settling, before the checkpoint: carried by it.
    "/parameters/section_fill_measured"};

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
        // The file against quantities computed here from the particles (drum_motion.hpp, "the
        // frames"): the drum turns about +z at omega = 3 rad/s from t = 0, so at t its angle is
        // theta = omega t. With rotation = "gravity" the simulation runs in the drum's frame: a
        // particle at x moving at v is seen in the lab at R(theta) x, moving at
        // R(theta) (v + omega z x x), and its motion relative to the drum is v, w. With "walls"
        // it runs in the lab, and relative to the drum it moves at v - omega z x x, spinning at
        // w - omega z. The kinetic energy is that of the motion relative to the drum, summed
        // over the beads: 1/2 m |v_rel|^2 + 1/2 I |w_rel|^2, I = 2/5 m r^2 (J; observables.hpp),
        // and the centre of mass is the drum frame's (m, written in mm). Measured: equal to the
        // last bit; asserted to 1e-12 (mm, m/s, relative for the energies), far under what a
        // wrong frame would change (theta = 0.18 rad; the drum's speed omega r ~ 0.02 m/s).
        const bool gravity_mode = rotation == "gravity";
        const double omega = 3.0, theta = omega * t;
        const double c = std::cos(theta), sn = std::sin(theta);
        auto turn = [](double cos_a, double sin_a, const Vec3& x) {
            return Vec3(cos_a * x.x() - sin_a * x.y(), sin_a * x.x() + cos_a * x.y(), x.z());
        };
        auto spun = [omega](const Vec3& x) { return Vec3(-omega * x.y(), omega * x.x(), 0.0); };
        const Particles& p = sim.particles();
        const std::vector<double> pos = values(out, "/particles/tracers/position/value");
        const std::vector<double> vel = values(out, "/particles/tracers/velocity/value");
        ASSERT_EQ(pos.size(), 31u * 3 * 3);
        ASSERT_EQ(vel.size(), 31u * 3 * 3);
        for (std::size_t k = 0; k < 3; ++k) {
            const auto i = static_cast<Eigen::Index>(sim.tracers()[k]);
            const Vec3 x = p.position.col(i), v = p.velocity.col(i);
            const Vec3 lab_x = gravity_mode ? turn(c, sn, x) : x;
            const Vec3 lab_v = gravity_mode ? turn(c, sn, v + spun(x)) : v;
            for (int a = 0; a < 3; ++a) {
                const std::size_t at = 30 * 9 + 3 * k + static_cast<std::size_t>(a);
                EXPECT_NEAR(pos[at], lab_x[a] * 1e3, 1e-12) << rotation << ", tracer " << k;
                EXPECT_NEAR(vel[at], lab_v[a], 1e-12) << rotation << ", tracer " << k;
            }
        }
        const std::size_t species = s.particles.species.size();
        std::vector<double> energy(species, 0.0), centre(3 * species, 0.0), mass(species, 0.0);
        for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(p.size()); ++i) {
            const Vec3 x = p.position.col(i), v = p.velocity.col(i), w = p.angular_velocity.col(i);
            const Vec3 v_rel = gravity_mode ? v : Vec3(v - spun(x));
            const Vec3 w_rel = gravity_mode ? w : Vec3(w - Vec3(0, 0, omega));
            const double m = p.mass[i], inertia = 0.4 * m * p.radius[i] * p.radius[i];
            const auto sp = static_cast<std::size_t>(p.species[static_cast<std::size_t>(i)]);
            energy[sp] += 0.5 * m * v_rel.squaredNorm() + 0.5 * inertia * w_rel.squaredNorm();
            const Vec3 drum_x = gravity_mode ? x : turn(c, -sn, x);
            for (int a = 0; a < 3; ++a)
                centre[3 * sp + static_cast<std::size_t>(a)] += m * drum_x[a];
            mass[sp] += m;
        }
        const std::vector<double> by_species =
            values(out, "/observables/kinetic_energy_by_species/value");
        const std::vector<double> centres = values(out, "/observables/centre_of_mass/value");
        ASSERT_EQ(by_species.size(), 13 * species);
        ASSERT_EQ(centres.size(), 13 * species * 3);
        double total = 0.0;
        for (const double e : energy) total += e;
        EXPECT_GT(total, 0.0) << rotation;
        EXPECT_NEAR(values(out, "/observables/kinetic_energy/value").back(), total, 1e-12 * total)
            << rotation;
        for (std::size_t sp = 0; sp < species; ++sp) {
            EXPECT_NEAR(by_species[12 * species + sp], energy[sp], 1e-12 * total) << rotation;
            for (std::size_t a = 0; a < 3; ++a) {
                EXPECT_NEAR(centres[12 * species * 3 + 3 * sp + a],
                            centre[3 * sp + a] / mass[sp] * 1e3, 1e-12)
                    << rotation << ", species " << sp;
            }
        }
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

namespace {

// Runs `s` towards OUTPUT, stopped (as by SIGINT) at the first block end at or after STEP: it
// leaves its checkpoint in CHECK.
void interrupt_at(const Scenario& s, std::int64_t step, const std::string& output,
                  const std::string& check) {
    std::atomic<bool> stop{false};
    RunOptions o;
    o.output = output;
    o.checkpoint = check;
    o.stop = &stop;
    o.after_block = [&stop, step](std::int64_t k, std::int64_t) {
        if (k >= step) stop = true;
    };
    EXPECT_THROW(run_scenario(s, o), Interrupted);
}

}  // namespace

TEST(SimRun, ResumedRunEqualsUninterruptedOne) {
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        const Scenario s = scenario("walls");
        const std::string whole = temp("whole.h5"), resumed = temp("resumed.h5"),
                          check = temp("check.h5");
        RunOptions o;
        o.output = whole;
        run_scenario(s, o);

        // Stopped in the middle of the recording, off any record's step.
        interrupt_at(s, 5000 + 3123, resumed, check);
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

namespace {

// Two sections (a hexagon, then a pentagon of the same circumradius) between end walls, their
// drum frame starting at Z_START.
const char* two_sections = R"(
[drum]
omega = 3.0
rotation = "gravity"
axial = "walls"
z_start = Z_START
[[drum.section]]
name = "hexagon"
shape = "polygon"
n = 6
circumradius = 0.012
width = 0.005
[[drum.section]]
shape = "polygon"
n = 5
circumradius = 0.012
width = 0.004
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
duration = 0.03
dt = 1.0e-5
seed = 4
[output]
tracer_interval = 0.002
snapshot_interval = 0.01
observable_interval = 0.005
)";

Scenario two_section_scenario(const std::string& z_start) {
    std::string text = two_sections;
    text.replace(text.find("Z_START"), 7, z_start);
    return parse_scenario(text, "two.toml");
}

std::vector<std::string> strings(const std::string& file, const std::string& path) {
    const h5::File f = h5::File::open(file);
    return h5::Dataset::open(f, path).read_strings();
}

}  // namespace

// /parameters of a run of two sections: their names (one given, one by default), their bounds
// in mm in the drum frame (z_start = -5 mm: the junction at z = 0), the nominal F, the beads of
// each species (counted here from the particles), and the F measured at the end of settling:
// the simulation's at t = 0 (its state then, advanced here), not at the end of the run. Every
// record's kinetic energy is its translational plus rotational parts, to rounding.
TEST(SimRun, TheFileNamesAndBoundsTheSectionsAndHoldsTheFilling) {
    const Scenario s = two_section_scenario("-0.005");
    const std::string out = temp("two.h5");
    RunOptions o;
    o.output = out;
    const RunSummary sum = run_scenario(s, o);
    EXPECT_EQ(strings(out, "/parameters/section_name"),
              (std::vector<std::string>{"hexagon", "section1"}));
    const std::vector<double> bounds = values(out, "/parameters/section_bounds");
    const std::vector<double> expected_bounds{-5.0, 0.0, 0.0, 4.0};
    ASSERT_EQ(bounds.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(bounds[i], expected_bounds[i], 1e-12) << i;
    {
        const h5::File f = h5::File::open(out);
        EXPECT_EQ(h5::Dataset::open(f, "/parameters/section_bounds").shape(),
                  (std::vector<hsize_t>{2, 2}));
        EXPECT_EQ(h5::Dataset::open(f, "/parameters/section_bounds").string_attribute("unit"),
                  "mm");
        const h5::Dataset count = h5::Dataset::open(f, "/parameters/species_count");
        EXPECT_EQ(count.type_class(), H5T_INTEGER);
    }
    EXPECT_EQ(values(out, "/parameters/section_fill_nominal"), (std::vector<double>{0.4, 0.4}));

    Simulation sim(s);
    std::vector<double> species(2, 0.0);
    for (const std::int32_t sp : sim.particles().species)
        species[static_cast<std::size_t>(sp)] += 1;
    EXPECT_EQ(values(out, "/parameters/species_count"), species);
    sim.advance(sim.settle_steps());
    sim.measure_fill();
    const std::vector<double> measured = values(out, "/parameters/section_fill_measured");
    ASSERT_EQ(measured.size(), 2u);
    EXPECT_EQ(measured, sim.measured_fill()->section_fill);
    EXPECT_EQ(sum.fill_measured, measured);
    EXPECT_EQ(sum.section_names, (std::vector<std::string>{"hexagon", "section1"}));

    const std::vector<double> e = values(out, "/observables/kinetic_energy/value");
    const std::vector<double> et = values(out, "/observables/kinetic_energy_translational/value");
    const std::vector<double> er = values(out, "/observables/kinetic_energy_rotational/value");
    const std::vector<double> ets =
        values(out, "/observables/kinetic_energy_translational_by_species/value");
    const std::vector<double> ers =
        values(out, "/observables/kinetic_energy_rotational_by_species/value");
    ASSERT_EQ(e.size(), 7u);  // t = 0, 5, ..., 30 ms
    ASSERT_EQ(ets.size(), 14u);
    for (std::size_t k = 0; k < e.size(); ++k) {
        EXPECT_GT(er[k], 0.0);
        EXPECT_NEAR(et[k] + er[k], e[k], 1e-14 * e[k]) << k;
        EXPECT_NEAR(ets[2 * k] + ets[2 * k + 1], et[k], 1e-14 * et[k]) << k;
        EXPECT_NEAR(ers[2 * k] + ers[2 * k + 1], er[k], 1e-14 * er[k]) << k;
    }
    std::filesystem::remove(out);
}

// z_start moves the drum frame and nothing else: the same run from z = 0 and from z = -5 mm
// writes the same values, bit for bit, but the positions' and centres' z, which move by -5 mm
// (to rounding), and the sections' bounds.
TEST(SimRun, TheDrumsStartMovesTheFrameNotTheDynamics) {
    const std::string at0 = temp("at0.h5"), moved = temp("moved.h5");
    RunOptions o;
    o.output = at0;
    run_scenario(two_section_scenario("0.0"), o);
    o.output = moved;
    run_scenario(two_section_scenario("-0.005"), o);
    for (const std::string path :
         {"/observables/kinetic_energy/value", "/observables/kinetic_energy_by_species/value",
          "/observables/section_count/value", "/particles/tracers/velocity/value",
          "/parameters/section_fill_measured", "/observables/kinetic_energy_rotational/value"}) {
        EXPECT_EQ(values(at0, path), values(moved, path)) << path;
    }
    for (const std::string path :
         {"/particles/tracers/position/value", "/particles/all/position/value"}) {
        const std::vector<double> a = values(at0, path), b = values(moved, path);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_NEAR(b[i], i % 3 == 2 ? a[i] - 5.0 : a[i], 1e-12) << path << " " << i;
            if (i % 3 != 2) {
                EXPECT_EQ(b[i], a[i]);
            }
        }
    }
    const std::vector<double> a = values(at0, "/observables/centre_of_mass/value");
    const std::vector<double> b = values(moved, "/observables/centre_of_mass/value");
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(b[i], i % 3 == 2 ? a[i] - 5.0 : a[i], 1e-12) << i;
    }
    const std::vector<double> bounds = values(at0, "/parameters/section_bounds");
    const std::vector<double> expected{0.0, 5.0, 5.0, 9.0};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(bounds[i], expected[i], 1e-12) << i;
    std::filesystem::remove(at0);
    std::filesystem::remove(moved);
}

// A mesh drum of two mesh sections (the mesh of the two-section drum, written as an STL file):
// /observables/section_count holds, at every snapshot's time, the beads whose z lies below and
// above the junction in that snapshot, counted here.
TEST(SimRun, AMeshDrumCountsItsSections) {
    const Scenario analytic = two_section_scenario("-0.005");
    const std::string stl = temp("two.stl");
    write_stl(stl, drum_mesh(analytic.drum));
    std::string text = two_sections;
    text.replace(text.find("z_start = Z_START\n"), 18, "");
    const auto from = text.find("[[drum.section]]");
    const auto to = text.find("[particles]");
    text.replace(from, to - from,
                 "[[drum.section]]\nname = \"hexagon\"\nshape = \"mesh\"\nfile = \"" + stl +
                     "\"\nwidth = 0.005\n[[drum.section]]\nname = \"pentagon\"\nshape = "
                     "\"mesh\"\nfile = \"" +
                     stl + "\"\nwidth = 0.004\n");
    const Scenario s = parse_scenario(text, "mesh.toml");
    const std::string out = temp("mesh.h5");
    RunOptions o;
    o.output = out;
    run_scenario(s, o);
    EXPECT_EQ(strings(out, "/parameters/section_name"),
              (std::vector<std::string>{"hexagon", "pentagon"}));
    const std::vector<double> bounds = values(out, "/parameters/section_bounds");
    ASSERT_EQ(bounds.size(), 4u);
    EXPECT_NEAR(bounds[1], 0.0, 1e-5);  // mm; the STL's single precision
    EXPECT_NEAR(bounds[3], 4.0, 1e-5);
    const std::vector<double> count = values(out, "/observables/section_count/value");
    const std::vector<double> snapshot = values(out, "/particles/all/position/value");
    const std::vector<double> species = [&] {
        const h5::File f = h5::File::open(out);
        return h5::Dataset::open(f, "/particles/all/species").read_all<double>();
    }();
    const std::size_t n = species.size();
    ASSERT_EQ(snapshot.size() % (3 * n), 0u);
    const std::size_t frames = snapshot.size() / (3 * n);
    ASSERT_EQ(frames, 4u);  // t = 0, 10, 20, 30 ms; observables every 5 ms
    for (std::size_t f = 0; f < frames; ++f) {
        std::vector<double> hand(4, 0.0);  // (C, S)
        for (std::size_t i = 0; i < n; ++i) {
            const double z = snapshot[(f * n + i) * 3 + 2];
            const auto c = static_cast<std::size_t>(z < bounds[1] ? 0 : 1);
            hand[2 * c + static_cast<std::size_t>(species[i])] += 1.0;
        }
        const std::vector<double> recorded(count.begin() + static_cast<std::ptrdiff_t>(8 * f),
                                           count.begin() + static_cast<std::ptrdiff_t>(8 * f + 4));
        EXPECT_EQ(recorded, hand) << "snapshot " << f;
        EXPECT_GT(hand[0] + hand[1], 10.0);
        EXPECT_GT(hand[2] + hand[3], 10.0);
    }
    std::filesystem::remove(out);
    std::filesystem::remove(stl);
}

namespace {

// Replaces value K of a double dataset of a checkpoint in place.
void overwrite_value(const std::string& file, const std::string& path, double value,
                     std::size_t k = 0) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0);
    const hid_t space = H5Dget_space(d);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    v.at(k) = value;
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
}

}  // namespace

TEST(SimRun, ACheckpointWithANonFiniteOrNonPositiveBeadValueIsRefusedByName) {
    const Scenario s = scenario("walls");
    const std::string out = temp("nan_out.h5"), check = temp("nan_check.h5"),
                      bad = temp("nan_bad.h5");
    interrupt_at(s, 5000 + 1000, out, check);
    ASSERT_TRUE(std::filesystem::exists(check));
    const std::vector<std::string> energy{"/observables/kinetic_energy"};
    // The untouched checkpoint loads (so that each refusal below is the value's).
    {
        Simulation sim(checkpoint_scenario(check));
        EXPECT_EQ(read_checkpoint(check, sim, energy).at(0).second.steps.size(),
                  3u);  // steps 0, 500, 1000
    }
    const struct {
        const char* path;
        double value;
        const char* message;
    } cases[] = {
        {"/state/position", std::nan(""), "/state/position: particle 0 has nan (expected finite"},
        {"/state/velocity", INFINITY, "/state/velocity: particle 0 has inf (expected finite"},
        {"/state/radius", -0.001, "/state/radius: particle 0 has -0.001 (expected > 0"},
        {"/state/inv_mass", 0.0, "/state/inv_mass: particle 0 has 0 (expected > 0"},
        {"/state/list/period_builds", 0.0, nullptr},  // the period may be 0: accepted
        {"/records/.observables.kinetic_energy/step", 4000.0,
         "kinetic_energy/step: record 0 at step 4000, time 0 ms (expected increasing steps from 0 "
         "to the checkpoint's"},
        {"/records/.observables.kinetic_energy/time", NAN, "record 0 at step 0, time nan ms"},
    };
    for (const auto& c : cases) {
        std::filesystem::copy_file(check, bad, std::filesystem::copy_options::overwrite_existing);
        overwrite_value(bad, c.path, c.value);
        Simulation sim(checkpoint_scenario(bad));
        if (c.message == nullptr) {
            EXPECT_NO_THROW(read_checkpoint(bad, sim, energy)) << c.path;
            continue;
        }
        try {
            read_checkpoint(bad, sim, energy);
            ADD_FAILURE() << c.path << " = " << c.value << " accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
        }
    }
    // The number of neighbour-list builds is a whole number >= 0 (it was cast unchecked).
    {
        std::filesystem::copy_file(check, bad, std::filesystem::copy_options::overwrite_existing);
        overwrite_value(bad, "/state/list/period_builds", 4.26e257, 1);
        Simulation sim(checkpoint_scenario(bad));
        try {
            read_checkpoint(bad, sim, {});
            ADD_FAILURE() << "4.26e257 builds accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("/state/list/period_builds: 4.26e+257 builds "
                                                 "(expected a whole number >= 0)"),
                      std::string::npos)
                << e.what();
        }
    }
    for (const auto& f : {out, check, bad}) std::filesystem::remove(f);
}
