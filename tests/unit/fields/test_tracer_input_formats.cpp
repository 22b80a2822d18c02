// The table of pept-fields' tracer inputs is what tells inputs apart: a file of each entry's
// format under each of its extensions is found to be that entry and read by its reader; a
// LIGGGHTS dump under any name; an unknown name gets the message listing every entry; an HDF5
// file that no entry of its extension takes gets what it lacks for each.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "error_of.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/location_formats.hpp"
#include "peptkit/fields/field_inputs.hpp"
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

// 20 locations 1 ms apart along x.
void write_locations(const std::string& path) {
    LocationBlock b;
    for (int i = 0; i < 20; ++i) b.push_back(i, 0.5 * i, 1, 2, 0.5);
    auto w = open_location_writer(path);
    w->write(b);
    w->commit();
}

// Two sim-tracer tracers, 20 frames 1 ms apart, moving along y.
void write_h5md(const std::string& path) {
    sim::H5mdFile out(path, "test");
    sim::H5mdParticles p;
    p.species = {0, 0};
    p.diameter_m = {0.004, 0.004};
    p.id = {1, 2};
    out.add_particles("tracers", p);
    auto& pos = out.add_series("/particles/tracers/position", {2, 3}, "mm", sim::mm_per_m, 8);
    for (int i = 0; i < 20; ++i) {
        const double t = 1e-3 * i, y = 1e-4 * i;
        const std::vector<double> x{0.01, y, 0.0, 0.02, y, 0.0};
        pos.append(i, t, x);
    }
    out.commit();
}

void copy_dump(const std::string& path) {
    std::filesystem::copy_file(dump, path, std::filesystem::copy_options::overwrite_existing);
}

// A file of each entry's format, by the entry's name: a new entry needs one here.
const std::map<std::string, std::function<void(const std::string&)>> writers{
    {"h5md", write_h5md},
    {"locations", write_locations},
    {"liggghts", copy_dump},
};

TracerInputOptions dump_options() {
    TracerInputOptions o;
    o.particle_id = 2;
    o.dump_timestep_s = 1e-5;
    return o;
}

TEST(TracerInputFormats, EveryExtensionOfEveryEntryIsFoundAndRead) {
    peptkit::testing::TempDir dir;
    std::set<std::string> names;
    for (const TracerInputFormat& f : tracer_input_formats()) {
        SCOPED_TRACE(std::string(f.name));
        EXPECT_TRUE(names.insert(std::string(f.name)).second) << "names are unique";
        EXPECT_EQ(tracer_input_format_named(f.name), &f);
        EXPECT_FALSE(f.description.empty());
        EXPECT_NE(f.read, nullptr);
        ASSERT_EQ(writers.count(std::string(f.name)), 1u) << "no sample file for this entry";
        const std::vector<std::string> extensions = split_words(f.extensions);
        ASSERT_FALSE(extensions.empty());
        for (std::string ext : extensions) {
            // The extension in capitals too: names are matched in lower case.
            for (int upper = 0; upper < 2; ++upper) {
                if (upper == 1) {
                    for (char& c : ext) c = static_cast<char>(std::toupper(c));
                }
                const std::string path =
                    dir.file(std::string(f.name) + "-" + std::to_string(upper) + ext);
                writers.at(std::string(f.name))(path);
                EXPECT_EQ(&tracer_input_format_for(path), &f) << path;
                // The entry's reader reads it, and the report names the entry.
                std::vector<std::string> species;
                std::vector<TracerPath> paths;
                const TracerInputReport r =
                    read_tracer_paths(path, std::nullopt, species, dump_options(), paths);
                EXPECT_EQ(r.format, &f) << path;
                EXPECT_FALSE(paths.empty()) << path;
            }
        }
    }
}

TEST(TracerInputFormats, LocationsTakeEveryLocationsExtension) {
    const TracerInputFormat* loc = tracer_input_format_named("locations");
    ASSERT_NE(loc, nullptr);
    for (const LocationFormat& f : location_formats()) {
        for (const std::string& ext : split_words(f.extensions))
            EXPECT_TRUE(extension_matches(loc->extensions, ext)) << ext;
    }
}

TEST(TracerInputFormats, ADumpIsRecognisedUnderAnyName) {
    peptkit::testing::TempDir dir;
    copy_dump(dir.file("run.out"));
    EXPECT_EQ(tracer_input_format_for(dir.file("run.out")).name, "liggghts");
    // A text file of another name is nothing the table knows.
    EXPECT_NE(error_of([&] {
                  tracer_input_format_for(dir.write("run2.out", "1 2 3\n"));
              }).find("unknown input"),
              std::string::npos);
}

TEST(TracerInputFormats, AnUnknownNameListsEveryEntry) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.write("x.dat", "t,x,y,z,error\n0,1,2,3,0\n");
    const std::string e = error_of([&] { tracer_input_format_for(path); });
    EXPECT_EQ(e.find(path + ": unknown input: expected "), 0u) << e;
    for (const TracerInputFormat& f : tracer_input_formats())
        EXPECT_NE(e.find(std::string(f.expected)), std::string::npos) << f.name << ": " << e;
    EXPECT_NE(e.find(tracer_input_choices()), std::string::npos);
    // read_tracer_paths says the same.
    std::vector<std::string> species;
    std::vector<TracerPath> paths;
    EXPECT_EQ(error_of([&] { read_tracer_paths(path, std::nullopt, species, {}, paths); }), e);
}

TEST(TracerInputFormats, AnHdf5FileNoEntryTakesSaysWhatItLacks) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("other.h5");
    {
        auto f = h5::File::create(path);
        h5::Dataset::write<double>(f, "/something", {2}, std::vector<double>{1, 2}).close();
        f.close();
    }
    const std::string e = error_of([&] { tracer_input_format_for(path); });
    std::size_t lacking = 0;
    for (const TracerInputFormat& f : tracer_input_formats()) {
        if (!extension_matches(f.extensions, ".h5")) continue;
        ++lacking;
        EXPECT_NE(e.find(std::string(f.lacking)), std::string::npos) << f.name << ": " << e;
    }
    EXPECT_EQ(lacking, 2u);
    EXPECT_EQ(e,
              path +
                  ": neither a sim-tracer H5MD file (no /particles/tracers/position/value) nor a "
                  "pept-locate locations file (no /locations)");
    // An .h5 that is not HDF5 at all: the HDF5 library's reason, naming the file.
    const std::string junk = dir.write("junk.h5", "not hdf5\n");
    EXPECT_NE(error_of([&] { tracer_input_format_for(junk); }).find(junk), std::string::npos);
}

TEST(TracerInputFormats, TracersComeBeforeLocationsInOneFile) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("both.h5");
    {
        auto f = h5::File::create(path);
        h5::Dataset::write<double>(f, "/particles/tracers/position/value", {1, 1, 3},
                                   std::vector<double>(3, 0.0))
            .close();
        h5::Dataset::write<double>(f, "/locations", {1, 5}, std::vector<double>(5, 0.0)).close();
        f.close();
    }
    EXPECT_EQ(tracer_input_format_for(path).name, "h5md");
}

}  // namespace
