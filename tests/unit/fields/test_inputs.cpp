// The inputs of pept-fields: locations files (CSV, HDF5), sim-tracer H5MD tracers with their
// species and velocities, a LIGGGHTS particle (the dump LIGGGHTS wrote, tests/data/liggghts),
// snapshot sources over H5MD /particles/all and LIGGGHTS dumps, and bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/fields/field_inputs.hpp"
#include "peptkit/fields/snapshot_source.hpp"
#include "peptkit/fields/tracer_input_formats.hpp"
#include "peptkit/sim/h5md_file.hpp"
#include "peptkit/sim/units.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::fields;
namespace sim = peptkit::sim;

const std::string dump = std::string(PEPTKIT_SOURCE_DIR) + "/tests/data/liggghts/fall.dump";

using peptkit::testing::error_of;

// Locations of a tracer moving at (0.5, -0.25, 0) mm/ms, every 1 ms, with a gap of 20 ms after
// t = 49 and large errors at t = 10 and 11.
LocationBlock moving_locations() {
    LocationBlock b;
    for (int i = 0; i < 100; ++i) {
        const double t = i < 50 ? i : i + 20;
        b.push_back(t, 3 + 0.5 * t, 4 - 0.25 * t, 7, (i == 10 || i == 11) ? 6.0 : 1.0);
    }
    return b;
}

void write_locations(const std::string& path, const LocationBlock& b) {
    auto w = open_location_writer(path);
    w->write(b);
    w->commit();
}

TEST(FieldsInputs, LocationsFilesCsvAndHdf5) {
    peptkit::testing::TempDir dir;
    for (const char* name : {"loc.csv", "loc.h5"}) {
        const std::string path = dir.file(name);
        write_locations(path, moving_locations());
        EXPECT_EQ(tracer_input_format_for(path).name, "locations");
        TracerInputOptions o;
        o.filter.max_error = 5.0;
        o.filter.max_gap = 10.0;
        o.transform = make_frame_transform("3,4,7", "z:90");
        std::vector<std::string> species{"small"};
        std::vector<TracerPath> paths;
        // The species given; then without one: "tracer" appended.
        TracerInputReport r = read_tracer_paths(path, 0, species, o, paths);
        EXPECT_EQ(r.format->name, "locations");
        EXPECT_EQ(r.paths.locations, 100u);
        EXPECT_EQ(r.paths.dropped_error, 2u);
        EXPECT_EQ(r.paths.splits, 1u);
        EXPECT_FALSE(r.velocities_from_file);
        EXPECT_EQ(r.fit.points, 98u);
        ASSERT_EQ(paths.size(), 2u);
        EXPECT_EQ(paths[0].size(), 48u);
        EXPECT_EQ(paths[1].size(), 50u);
        for (const TracerPath& p : paths) {
            EXPECT_EQ(p.species, 0u);
            ASSERT_TRUE(p.has_velocity());
            for (std::size_t i = 0; i < p.size(); ++i) {
                // z:90 takes (vx, vy) = (0.5, -0.25) to (0.25, 0.5); the origin moves to 0.
                EXPECT_NEAR(p.vx[i], 0.25, 1e-9);
                EXPECT_NEAR(p.vy[i], 0.5, 1e-9);
                EXPECT_NEAR(p.vz[i], 0.0, 1e-9);
                EXPECT_NEAR(p.x[i], 0.25 * p.t[i], 1e-9);
                EXPECT_NEAR(p.y[i], 0.5 * p.t[i], 1e-9);
                EXPECT_NEAR(p.z[i], 0.0, 1e-12);
            }
        }
        r = read_tracer_paths(path, std::nullopt, species, o, paths);
        EXPECT_EQ(species, (std::vector<std::string>{"small", "tracer"}));
        EXPECT_EQ(paths.size(), 4u);
        EXPECT_EQ(paths[3].species, 1u);
    }
}

// A sim-tracer H5MD file: 3 tracers (species large, small, small) on circles of radius 30, 40,
// 50 mm about z at 1 revolution per 200 ms, every 1 ms; `snapshots` frames of 4 particles.
std::string write_sim(const peptkit::testing::TempDir& dir, bool with_species = true,
                      std::size_t snapshots = 3) {
    const std::string path = dir.file(with_species ? "sim.h5" : "bare.h5");
    sim::H5mdFile out(path, "test");
    sim::H5mdParticles p;
    if (with_species) p.species = {0, 1, 1};
    if (!with_species) p.species = {0, 0, 0};
    p.diameter_m = {0.004, 0.0025, 0.0025};
    p.id = {5, 6, 7};
    out.add_particles("tracers", p);
    if (with_species) out.set_parameters({"large", "small"}, {0.004, 0.0025}, "");
    auto& pos = out.add_series("/particles/tracers/position", {3, 3}, "mm", sim::mm_per_m, 16);
    auto& vel = out.add_series("/particles/tracers/velocity", {3, 3}, "mm ms-1",
                               sim::mm_per_ms_per_m_per_s, 16);
    const double w = 2 * std::numbers::pi / 0.2;  // rad/s
    for (int i = 0; i <= 400; ++i) {
        const double t = 1e-3 * i;
        std::vector<double> x, v;
        for (double r : {0.03, 0.04, 0.05}) {
            x.insert(x.end(), {r * std::cos(w * t), r * std::sin(w * t), 0.01});
            v.insert(v.end(), {-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0});
        }
        pos.append(i, t, x);
        vel.append(i, t, v);
    }
    if (snapshots > 0) {
        sim::H5mdParticles all;
        all.species = {0, 1, 1, 0};
        all.diameter_m = {0.004, 0.0025, 0.0025, 0.004};
        out.add_particles("all", all);
        auto& s = out.add_series("/particles/all/position", {4, 3}, "mm", sim::mm_per_m, 4);
        for (std::size_t f = 0; f < snapshots; ++f) {
            std::vector<double> x;
            for (int k = 0; k < 4; ++k) x.insert(x.end(), {0.001 * k, 0.002 * f, 0.003});
            s.append(static_cast<std::int64_t>(f) * 50, 0.05 * static_cast<double>(f), x);
        }
    }
    out.commit();
    return path;
}

TEST(FieldsInputs, LabelledLocationsAreOneTracerPerLabel) {
    peptkit::testing::TempDir dir;
    // Two tracks interleaved in time (label 0 along x, label 1 along y) and stray locations
    // in no track (-1).
    LocationBlock b;
    for (int i = 0; i < 60; ++i) {
        b.push_back(i, i, 0, 0, 0.5, 0, 30);
        b.push_back(i + 0.5, 0, i, 0, 0.5, 1, 30);
        if (i % 10 == 3) b.push_back(i + 0.7, 500, 500, 500, 0.5, -1, 30);
    }
    for (const char* name : {"lab.csv", "lab.h5"}) {
        const std::string path = dir.file(name);
        auto w = open_location_writer(path, {}, LocationColumns{true, true});
        w->write(b);
        w->commit();
        TracerInputOptions o;
        parse_label_species("0=large,1=small", o);
        std::vector<std::string> species{"small"};
        std::vector<TracerPath> paths;
        const auto r = read_tracer_paths(path, std::nullopt, species, o, paths);
        EXPECT_EQ(r.tracers, 2u) << name;
        EXPECT_EQ(r.unlabelled, 6u);
        ASSERT_EQ(paths.size(), 2u);
        EXPECT_EQ(species, (std::vector<std::string>{"small", "large"}));
        for (const auto& p : paths) {
            ASSERT_EQ(p.size(), 60u);
            const bool along_x = p.x.back() > 0;
            EXPECT_EQ(p.species, along_x ? 1u : 0u);  // label 0 -> large (index 1)
            // Each path is one track only: the other coordinate stays 0.
            for (std::size_t i = 0; i < p.size(); ++i) {
                EXPECT_EQ(along_x ? p.y[i] : p.x[i], 0.0);
            }
        }
        // Only label 1, each label its own species.
        TracerInputOptions one;
        one.labels = {1};
        parse_label_species("each", one);
        std::vector<std::string> names;
        std::vector<TracerPath> just;
        read_tracer_paths(path, std::nullopt, names, one, just);
        ASSERT_EQ(just.size(), 1u);
        EXPECT_EQ(names, (std::vector<std::string>{"label 1"}));
        // A label the file lacks is an error.
        TracerInputOptions missing;
        missing.labels = {4};
        std::vector<TracerPath> none;
        EXPECT_NE(error_of([&] {
                      read_tracer_paths(path, std::nullopt, names, missing, none);
                  }).find("no location has the label 4"),
                  std::string::npos);
    }
    TracerInputOptions bad;
    for (const char* text : {"0", "x=a", "0=", "-1=a", "0=a,,1=b"}) {
        EXPECT_EQ(error_of([&] { parse_label_species(text, bad); }).rfind("label species: ", 0), 0u)
            << text;
        EXPECT_EQ(error_of([&] {
                      parse_label_species(text, bad, "--label-species");
                  }).rfind("--label-species: expected 'each' or LABEL=NAME items", 0),
                  0u)
            << text;
    }
}

TEST(FieldsInputs, SimTracerH5mdTracersWithSpeciesAndVelocities) {
    peptkit::testing::TempDir dir;
    const std::string path = write_sim(dir);
    EXPECT_EQ(tracer_input_format_for(path).name, "h5md");
    std::vector<std::string> species{"small"};  // the run names small first
    std::vector<TracerPath> paths;
    TracerInputOptions o;
    TracerInputReport r = read_tracer_paths(path, std::nullopt, species, o, paths);
    EXPECT_EQ(species, (std::vector<std::string>{"small", "large"}));
    ASSERT_EQ(paths.size(), 3u);
    EXPECT_EQ(r.tracers, 3u);
    EXPECT_TRUE(r.velocities_from_file);
    EXPECT_EQ(r.fit.points, 0u);
    EXPECT_EQ(paths[0].species, 1u);  // large
    EXPECT_EQ(paths[1].species, 0u);
    EXPECT_EQ(paths[2].species, 0u);
    const double w = 2 * std::numbers::pi / 200.0;  // rad/ms
    for (std::size_t k = 0; k < 3; ++k) {
        const double radius = 30.0 + 10.0 * static_cast<double>(k);
        const TracerPath& p = paths[k];
        ASSERT_EQ(p.size(), 401u);
        EXPECT_DOUBLE_EQ(p.t[200], 200.0);
        EXPECT_NEAR(p.x[50], radius * std::cos(w * 50), 1e-9);
        EXPECT_NEAR(p.z[50], 10.0, 1e-12);
        EXPECT_NEAR(std::hypot(p.vx[77], p.vy[77]), radius * w, 1e-12);
    }
    // Refitted: close to the file's velocities (the circle: 1 ms steps, 1/200 of a turn).
    o.refit_velocity = true;
    o.tracers = {2};
    std::vector<TracerPath> refit;
    r = read_tracer_paths(path, std::nullopt, species, o, refit);
    ASSERT_EQ(refit.size(), 1u);
    EXPECT_FALSE(r.velocities_from_file);
    EXPECT_EQ(r.fit.points, 401u);
    // Equal steps of 1 ms: in the middle the 7-point degree-2 fit is the Savitzky-Golay
    // derivative sum_k k x_{i+k} / (28 dt), which on a circle turning by a = w dt per step gives
    // the true velocity times sum_k k sin(k a) / (28 a) exactly; at the ends, where the window
    // is shifted, the error is of the order of (3 a)^2.
    const double a = w * 1.0;
    double g = 0.0;
    for (int k = -3; k <= 3; ++k) g += k * std::sin(k * a);
    g /= 28.0 * a;
    EXPECT_NEAR(g, 1.0 - 7.0 / 6.0 * a * a, 1e-6);  // 1.15e-3 short
    for (std::size_t i = 0; i < 401; ++i) {
        const bool end = i < 3 || i > 397;
        const double tol = end ? 1e-2 * 50 * w : 1e-12;
        EXPECT_NEAR(refit[0].vx[i], (end ? 1.0 : g) * paths[2].vx[i], tol) << i;
        EXPECT_NEAR(refit[0].vy[i], (end ? 1.0 : g) * paths[2].vy[i], tol) << i;
    }
    // One species for every tracer when given; a tracer out of range; gaps split H5MD tracks.
    o = TracerInputOptions{};
    std::vector<TracerPath> given;
    read_tracer_paths(path, 0, species, o, given);
    for (const auto& p : given) EXPECT_EQ(p.species, 0u);
    o.tracers = {3};
    EXPECT_NE(error_of([&] {
                  read_tracer_paths(path, 0, species, o, given);
              }).find("tracer 3: the file holds tracers 0..2"),
              std::string::npos);
    // Without species in the file (nor names): "tracer".
    const std::string bare = write_sim(dir, false, 0);
    std::vector<std::string> names;
    std::vector<TracerPath> b;
    read_tracer_paths(bare, std::nullopt, names, TracerInputOptions{}, b);
    EXPECT_EQ(names, (std::vector<std::string>{"species 0"}));
}

TEST(FieldsInputs, LiggghtsParticleAsATracerPath) {
    std::vector<std::string> species;
    std::vector<TracerPath> paths;
    TracerInputOptions o;
    o.particle_id = 2;
    o.dump_timestep_s = 1e-5;
    EXPECT_EQ(tracer_input_format_for(dump).name, "liggghts");
    TracerInputReport r = read_tracer_paths(dump, std::nullopt, species, o, paths);
    EXPECT_EQ(species, (std::vector<std::string>{"tracer"}));
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_TRUE(r.velocities_from_file);
    const TracerPath& p = paths[0];
    ASSERT_EQ(p.size(), 11u);
    // Bead 2 of fall.in: from (50, 50, 80) mm at (0.2, 0, 0.5) mm/ms under 9.81e-3 mm/ms^2.
    for (std::size_t i = 0; i < 11; ++i) {
        const double t = 5.0 * static_cast<double>(i);  // ms
        EXPECT_NEAR(p.t[i], t, 1e-12);
        EXPECT_NEAR(p.x[i], 50 + 0.2 * t, 1e-4);
        EXPECT_NEAR(p.z[i], 80 + 0.5 * t - 0.5 * 9.81e-3 * t * t, 1e-4);
        EXPECT_NEAR(p.vz[i], 0.5 - 9.81e-3 * t, 1e-6);
    }
    // Refitted with degree 2: free fall is a parabola, the fit exact up to the dump's digits.
    o.refit_velocity = true;
    std::vector<TracerPath> fitted;
    read_tracer_paths(dump, std::nullopt, species, o, fitted);
    for (std::size_t i = 0; i < 11; ++i) EXPECT_NEAR(fitted[0].vz[i], p.vz[i], 1e-4);
    o.particle_id.reset();
    EXPECT_NE(
        error_of([&] { read_tracer_paths(dump, 0, species, o, fitted); }).find("needs the id"),
        std::string::npos);
}

TEST(FieldsInputs, BadInputsAreClearErrors) {
    peptkit::testing::TempDir dir;
    std::vector<std::string> species{"a"};
    std::vector<TracerPath> paths;
    const TracerInputOptions o;
    auto error = [&](const std::string& path) {
        return error_of([&] { read_tracer_paths(path, std::nullopt, species, o, paths); });
    };
    EXPECT_NE(error(dir.write("x.dat", "1 2 3\n")).find("unknown input"), std::string::npos);
    EXPECT_NE(error(dir.file("absent.csv")).find("cannot open"), std::string::npos);
    EXPECT_NE(error(dir.write("empty.csv", "t,x,y,z,error\n")).find("no tracer path"),
              std::string::npos);
    EXPECT_NE(error(dir.write("one.csv", "t,x,y,z,error\n0,1,2,3,0\n"))
                  .find("one.csv: no tracer path of at least 2 locations (1 locations read, 1 in "
                        "1 paths too short)"),
              std::string::npos);
    {
        auto f = h5::File::create(dir.file("other.h5"));
        h5::Dataset::write<double>(f, "/something", {2}, std::vector<double>{1, 2}).close();
        f.close();
    }
    EXPECT_NE(error(dir.file("other.h5")).find("neither a sim-tracer H5MD file"),
              std::string::npos);
    {
        auto f = h5::File::create(dir.file("notime.h5"));
        h5::Dataset::write<double>(f, "/particles/tracers/position/value", {2, 1, 3},
                                   std::vector<double>(6, 0.0))
            .close();
        f.close();
    }
    EXPECT_NE(error(dir.file("notime.h5")).find("no dataset /particles/tracers/position/time"),
              std::string::npos);
    EXPECT_THROW(read_tracer_paths(dump, 4, species, o, paths), ParameterError);
    // --species NAME=FILE[:SHARE].
    SpeciesOption s = parse_species_option("small=run/a.csv:0.25");
    EXPECT_EQ(s.name, "small");
    EXPECT_EQ(s.file, "run/a.csv");
    EXPECT_EQ(s.volume_share, 0.25);
    s = parse_species_option("large=C:/data/b.h5");
    EXPECT_EQ(s.file, "C:/data/b.h5");
    EXPECT_FALSE(s.volume_share);
    for (const char* bad :
         {"small", "=a.csv", "small=", "small=a.csv:0", "small=a.csv:-1", "small=:0.5"}) {
        EXPECT_THROW(parse_species_option(bad), ParameterError) << bad;
    }
    // The locations files above, given without a species, added "tracer".
    EXPECT_EQ(species, (std::vector<std::string>{"a", "tracer"}));
    EXPECT_EQ(species_index(species, "a"), 0u);
    EXPECT_EQ(species_index(species, "b"), 2u);
    EXPECT_EQ(species_index(species, "b"), 2u);
}

TEST(FieldsSnapshots, H5mdAllParticlesFrameByFrame) {
    peptkit::testing::TempDir dir;
    const std::string path = write_sim(dir);
    SnapshotSourceOptions o;
    o.transform = make_frame_transform("0,0,3", "");
    auto src = open_snapshot_source({path}, o);
    EXPECT_EQ(src->species_names(), (std::vector<std::string>{"large", "small"}));
    EXPECT_EQ(src->frames_total(), 3u);
    ParticleFrame f;
    std::size_t n = 0;
    while (src->next(f)) {
        ASSERT_EQ(f.size(), 4u);
        EXPECT_DOUBLE_EQ(f.t, 50.0 * static_cast<double>(n));
        EXPECT_EQ(f.species, (std::vector<std::size_t>{0, 1, 1, 0}));
        EXPECT_DOUBLE_EQ(f.diameter[1], 2.5);
        EXPECT_DOUBLE_EQ(f.x[3], 3.0);
        EXPECT_DOUBLE_EQ(f.y[0], 2.0 * static_cast<double>(n));
        EXPECT_DOUBLE_EQ(f.z[2], 0.0);  // 3 mm, shifted by the origin
        EXPECT_FALSE(f.has_velocity());
        ++n;
    }
    EXPECT_EQ(n, 3u);
    EXPECT_EQ(src->frames_read(), 3u);
    const std::string bare = write_sim(dir, false, 0);
    EXPECT_NE(error_of([&] { open_snapshot_source({bare}); }).find("no snapshots"),
              std::string::npos);
}

TEST(FieldsSnapshots, LiggghtsDumpsTypesAsSpeciesAcrossFilesInStepOrder) {
    SnapshotSourceOptions o;
    o.dump_timestep_s = 1e-5;
    auto src = open_snapshot_source({dump}, o);
    EXPECT_EQ(src->species_names(), (std::vector<std::string>{"type 1", "type 2"}));
    ParticleFrame f;
    std::size_t n = 0;
    while (src->next(f)) {
        ASSERT_EQ(f.size(), 4u);
        EXPECT_NEAR(f.t, 5.0 * static_cast<double>(n), 1e-12);
        EXPECT_EQ(f.species, (std::vector<std::size_t>{0, 0, 1, 1}));
        EXPECT_EQ(f.diameter, (std::vector<double>{3, 3, 2, 2}));
        ASSERT_TRUE(f.has_velocity());
        EXPECT_NEAR(f.vx[1], 0.2, 1e-12);
        ++n;
    }
    EXPECT_EQ(n, 11u);
    // The fixture cut into one file per frame, given in text order (dump.0, dump.1000, ...,
    // dump.500): read in step order; the types named.
    peptkit::testing::TempDir dir;
    std::ifstream in(dump);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    std::vector<std::string> files;
    for (std::size_t at = 0; at != std::string::npos;) {
        const std::size_t next = text.find("ITEM: TIMESTEP", at + 1);
        const std::string piece = text.substr(at, next == std::string::npos ? next : next - at);
        const std::string step = piece.substr(15, piece.find('\n', 15) - 15);
        files.push_back(dir.write("dump." + step, piece));
        at = next;
    }
    std::sort(files.begin(), files.end());
    ASSERT_EQ(files.size(), 11u);
    o.type_names = {"large", "small"};
    src = open_snapshot_source(files, o);
    EXPECT_EQ(src->species_names(), o.type_names);
    std::vector<double> times;
    while (src->next(f)) times.push_back(f.t);
    ASSERT_EQ(times.size(), 11u);
    for (std::size_t i = 0; i < 11; ++i) EXPECT_NEAR(times[i], 5.0 * static_cast<double>(i), 1e-12);
    // A type beyond the names; a mix of kinds; no timestep.
    o.type_names = {"large"};
    EXPECT_NE(error_of([&] {
                  auto s = open_snapshot_source({dump}, o);
                  while (s->next(f)) {
                  }
              }).find("holds type 2 but only 1 species are known"),
              std::string::npos);
    EXPECT_THROW(open_snapshot_source({dump, dir.write("x.h5", "")}, o), InputError);
    o.dump_timestep_s.reset();
    o.type_names.clear();
    EXPECT_NE(error_of([&] { open_snapshot_source({dump}, o); }).find("the frames give steps"),
              std::string::npos);
}

}  // namespace
