// The fields file: an exact round trip of everything it holds, the layout and orientation of
// every dataset as another program reads it (the core's HDF5 API, and h5py when installed),
// atomic writing, and clear errors for inconsistent content and malformed files.
#include "peptkit/fields/fields_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hand_field_sets.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "temp_dir.hpp"

using namespace peptkit::fields;
using peptkit::core::InputError;
using peptkit::core::ParameterError;
using peptkit::testing::collapsed;
using peptkit::testing::expect_same_set;
using peptkit::testing::grid_of;
using peptkit::testing::random_set;
using peptkit::testing::TempDir;
namespace h5 = peptkit::core::h5;

namespace {

// Everything a fields file can hold, every axis of a different length.
FieldsFile full_content() {
    FieldsFile c;
    const Grid g = grid_of({-40.5, -30.25, 2.0}, {2.0, 2.5, 1.5}, {4, 3, 5});
    c.fields = random_set(g, 2, 1, 0.125);
    c.projections["xy"] = random_set(collapsed(g, {true, true, false}), 2, 2);
    c.projections["zy"] = random_set(collapsed(g, {false, true, true}), 2, 3);
    c.projections["xz"] = random_set(collapsed(g, {true, false, true}), 2, 4);
    c.profiles["x"] = random_set(collapsed(g, {true, false, false}), 2, 5);
    c.profiles["y"] = random_set(collapsed(g, {false, true, false}), 2, 6);
    c.profiles["z"] = random_set(collapsed(g, {false, false, true}), 2, 7);
    c.indices.lacey = 0.8125;
    c.indices.lacey_particles_per_sample = 12.5;
    c.indices.intensity_of_segregation = 0.0625;
    c.indices.axial_centre_of_mass = {3.25, -1.5};
    c.kind = peptkit::fields::WeightKind::solid_volume;
    c.provenance = "program: pept-fields (test)\ninput: a.csv\ncell: 2";
    return c;
}

void expect_same_file(const FieldsFile& a, const FieldsFile& b) {
    expect_same_set(a.fields, b.fields, "fields");
    ASSERT_EQ(a.projections.size(), b.projections.size());
    for (const auto& [k, v] : a.projections) expect_same_set(v, b.projections.at(k), "proj " + k);
    ASSERT_EQ(a.profiles.size(), b.profiles.size());
    for (const auto& [k, v] : a.profiles) expect_same_set(v, b.profiles.at(k), "profile " + k);
    EXPECT_EQ(a.indices.lacey, b.indices.lacey);
    EXPECT_EQ(a.indices.lacey_particles_per_sample, b.indices.lacey_particles_per_sample);
    EXPECT_EQ(a.indices.intensity_of_segregation, b.indices.intensity_of_segregation);
    EXPECT_EQ(a.indices.axial_centre_of_mass, b.indices.axial_centre_of_mass);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.provenance, b.provenance);
}

// The message of the InputError that reading `path` throws ("" if none).
std::string read_error(const std::string& path) {
    try {
        read_fields_file(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A hand-made file: /grid of `g`, /fields/occupancy of `occupancy_shape`, and (unless empty)
// /fields/velocity of `velocity_shape`.
void write_by_hand(const std::string& path, const Grid& g, std::vector<hsize_t> occupancy_shape,
                   std::vector<hsize_t> velocity_shape = {}, bool with_grid = true) {
    h5::File f = h5::File::create(path);
    if (with_grid) {
        h5::Group grid = f.create_group("/grid");
        grid.set_attribute("origin", std::vector<double>(g.origin.begin(), g.origin.end()));
        grid.set_attribute("spacing", std::vector<double>(g.spacing.begin(), g.spacing.end()));
        grid.set_attribute("shape", std::vector<std::uint64_t>(g.shape.begin(), g.shape.end()));
        grid.close();
    }
    f.create_group("/fields").close();
    auto filled = [](const std::vector<hsize_t>& shape) {
        std::size_t n = 1;
        for (hsize_t d : shape) n *= d;
        return std::vector<double>(n, 0.5);
    };
    if (!occupancy_shape.empty())
        h5::Dataset::write(f, "/fields/occupancy", occupancy_shape, filled(occupancy_shape))
            .close();
    if (!velocity_shape.empty())
        h5::Dataset::write(f, "/fields/velocity", velocity_shape, filled(velocity_shape)).close();
    f.close();
}

}  // namespace

TEST(FieldsFile, RoundTripIsExact) {
    TempDir dir;
    const FieldsFile c = full_content();
    write_fields_file(dir.file("out.h5"), c);
    expect_same_file(c, read_fields_file(dir.file("out.h5")));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.h5"});  // no temporary file left
}

TEST(FieldsFile, OnlyOccupancyRoundTripsWithTheOtherFieldsAbsent) {
    TempDir dir;
    FieldsFile c;
    c.fields.grid = grid_of({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
    c.fields.occupancy = {0.1, 0.2, 0.0, 0.05, 0.15, 0.25, 0.125, 0.125};
    write_fields_file(dir.file("one.h5"), c);
    const FieldsFile r = read_fields_file(dir.file("one.h5"));
    expect_same_file(c, r);
    EXPECT_TRUE(r.fields.velocity.empty() && r.fields.speed.empty() && r.fields.phi_small.empty());
    EXPECT_TRUE(r.projections.empty() && r.profiles.empty());
    EXPECT_FALSE(r.indices.lacey.has_value());
    EXPECT_FALSE(peptkit::core::h5::File::open(dir.file("one.h5")).has("/indices"));
}

TEST(FieldsFile, DatasetsAreLaidOutAsTheFormatSays) {
    TempDir dir;
    const FieldsFile c = full_content();
    write_fields_file(dir.file("out.h5"), c);
    const h5::File f = h5::File::open(dir.file("out.h5"));
    const Grid& g = c.fields.grid;

    const h5::Group grid = f.open_group("/grid");
    EXPECT_EQ(grid.numeric_attribute<double>("origin"), (std::vector<double>{-40.5, -30.25, 2.0}));
    EXPECT_EQ(grid.numeric_attribute<double>("spacing"), (std::vector<double>{2.0, 2.5, 1.5}));
    EXPECT_EQ(grid.numeric_attribute<std::uint64_t>("shape"),
              (std::vector<std::uint64_t>{4, 3, 5}));
    EXPECT_EQ(grid.string_attribute("unit"), "mm");
    const h5::Group fields = f.open_group("/fields");
    EXPECT_EQ(fields.string_attribute("species"), "small,large1");
    EXPECT_EQ(fields.string_attribute("weight"), "solid_volume");
    EXPECT_EQ(fields.numeric_attribute<double>("outside_fraction"), std::vector<double>{0.125});

    // 3D: (nx, ny, nz), element [i][j][k] is cell (i, j, k).
    const h5::Dataset occ = h5::Dataset::open(f, "/fields/occupancy");
    EXPECT_EQ(occ.shape(), (std::vector<hsize_t>{4, 3, 5}));
    EXPECT_EQ(occ.string_attribute("unit"), "1");
    EXPECT_EQ(occ.string_attribute("provenance"), c.provenance);
    const auto occ_values = occ.read_all<double>();
    EXPECT_EQ(occ_values[(3 * 3 + 1) * 5 + 4], c.fields.occupancy[g.index(3, 1, 4)]);
    const h5::Dataset vel = h5::Dataset::open(f, "/fields/velocity");
    EXPECT_EQ(vel.shape(), (std::vector<hsize_t>{4, 3, 5, 3}));
    EXPECT_EQ(vel.string_attribute("unit"), "mm ms-1");
    EXPECT_EQ(vel.string_attribute("components"), "x,y,z");
    EXPECT_EQ(h5::Dataset::open(f, "/fields/speed").string_attribute("unit"), "mm ms-1");
    EXPECT_EQ(h5::Dataset::open(f, "/fields/phi_small").shape(), (std::vector<hsize_t>{4, 3, 5}));
    EXPECT_EQ(h5::Dataset::open(f, "/fields/species/large1/occupancy").read_all<double>()[7],
              c.fields.species_occupancy[1][7]);

    // Projections: the array axes in the order the plane names them.
    struct Case {
        std::string group, axes;
        std::vector<hsize_t> shape;
    };
    for (const Case& k :
         {Case{"/projections/xy", "x,y", {4, 3}}, Case{"/projections/zy", "z,y", {5, 3}},
          Case{"/projections/xz", "x,z", {4, 5}}, Case{"/profiles/x", "x", {4}},
          Case{"/profiles/y", "y", {3}}, Case{"/profiles/z", "z", {5}}}) {
        EXPECT_EQ(f.open_group(k.group).string_attribute("axes"), k.axes) << k.group;
        EXPECT_EQ(h5::Dataset::open(f, k.group + "/occupancy").shape(), k.shape) << k.group;
        auto with_3 = k.shape;
        with_3.push_back(3);
        EXPECT_EQ(h5::Dataset::open(f, k.group + "/velocity").shape(), with_3) << k.group;
    }
    // zy: element [k][j] is cell (0, j, k) of the projection's grid; the velocity keeps x, y, z.
    const FieldSet& zy = c.projections.at("zy");
    const auto zy_occ = h5::Dataset::open(f, "/projections/zy/occupancy").read_all<double>();
    const auto zy_vel = h5::Dataset::open(f, "/projections/zy/velocity").read_all<double>();
    for (std::size_t k = 0; k < 5; ++k) {
        for (std::size_t j = 0; j < 3; ++j) {
            ASSERT_EQ(zy_occ[k * 3 + j], zy.occupancy[zy.grid.index(0, j, k)]);
            for (int comp = 0; comp < 3; ++comp) {
                ASSERT_TRUE(
                    peptkit::testing::same_bits(zy_vel[(k * 3 + j) * 3 + comp],
                                                zy.velocity[3 * zy.grid.index(0, j, k) + comp]));
            }
        }
    }
    const h5::Group zy_group = f.open_group("/projections/zy");
    EXPECT_EQ(zy_group.numeric_attribute<std::uint64_t>("shape"),
              (std::vector<std::uint64_t>{1, 3, 5}));
    EXPECT_EQ(zy_group.numeric_attribute<double>("spacing"), (std::vector<double>{8.0, 2.5, 1.5}));
    const FieldSet& xz = c.projections.at("xz");
    const auto xz_occ = h5::Dataset::open(f, "/projections/xz/occupancy").read_all<double>();
    EXPECT_EQ(xz_occ[2 * 5 + 3], xz.occupancy[xz.grid.index(2, 0, 3)]);

    const h5::Group ix = f.open_group("/indices");
    EXPECT_EQ(ix.numeric_attribute<double>("lacey"), std::vector<double>{0.8125});
    EXPECT_EQ(ix.numeric_attribute<double>("lacey_particles_per_sample"),
              std::vector<double>{12.5});
    const h5::Dataset com = h5::Dataset::open(f, "/indices/axial_centre_of_mass");
    EXPECT_EQ(com.read_all<double>(), (std::vector<double>{3.25, -1.5}));
    EXPECT_EQ(com.string_attribute("unit"), "mm");
    EXPECT_EQ(com.string_attribute("species"), "small,large1");

    // The XDMF copies: (nz, ny, nx), element [k][j][i] is cell (i, j, k).
    const h5::Dataset x = h5::Dataset::open(f, "/xdmf/occupancy");
    EXPECT_EQ(x.shape(), (std::vector<hsize_t>{5, 3, 4}));
    EXPECT_EQ(x.read_all<double>()[(4 * 3 + 1) * 4 + 3], c.fields.occupancy[g.index(3, 1, 4)]);
    EXPECT_EQ(h5::Dataset::open(f, "/xdmf/velocity").shape(), (std::vector<hsize_t>{5, 3, 4, 3}));
    EXPECT_TRUE(f.has("/xdmf/occupancy_small") && f.has("/xdmf/phi_small"));
}

TEST(FieldsFile, H5pyReadsTheShapesAndStringAttributes) {
    if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "h5py is not installed for /usr/bin/python3 (Debian: python3-h5py)";
    TempDir dir;
    write_fields_file(dir.file("out.h5"), full_content());
    const std::string cmd = "/usr/bin/python3 " PEPTKIT_SOURCE_DIR
                            "/tests/support/check_fields_h5.py " +
                            dir.file("out.h5") + " > " + dir.file("log") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream log(dir.file("log"));
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    EXPECT_EQ(rc, 0) << text;
}

TEST(FieldsFile, InconsistentContentIsRefusedAndNothingIsLeft) {
    TempDir dir;
    auto refused = [&](FieldsFile c, const std::string& text) {
        try {
            write_fields_file(dir.file("bad.h5"), c);
            ADD_FAILURE() << "accepted, expected: " << text;
        } catch (const ParameterError& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
        EXPECT_TRUE(dir.entries().empty()) << "left behind: " << dir.entries().front();
    };
    FieldsFile c = full_content();
    c.fields.occupancy.pop_back();
    refused(c, "fields: occupancy: 59 values for 60 expected");
    c = full_content();
    c.fields.velocity.resize(60);
    refused(c, "fields: velocity: 60 values for 180 expected");
    c = full_content();
    c.fields.species_names[1] = "a/b";
    refused(c, "species name 'a/b'");
    c = full_content();
    c.fields.species_names[1] = "small";
    refused(c, "species 'small' named twice");
    c = full_content();
    c.projections["yx"] = c.projections["xy"];
    refused(c, "projection plane 'yx': expected xy, zy or xz");
    c = full_content();
    c.projections["zy"] = c.projections["xy"];
    refused(c, "projection zy: 4 cells along x, 1 expected");
    c = full_content();
    c.indices.axial_centre_of_mass = {1.0};
    refused(c, "1 axial centres of mass for 2 species");
    c = full_content();
    c.fields.grid.spacing[1] = 0.0;
    refused(c, "spacing > 0");
}

TEST(FieldsFile, MalformedFilesNameTheFileAndTheDataset) {
    TempDir dir;
    const Grid g = grid_of({0, 0, 0}, {1, 1, 1}, {2, 3, 4});
    const std::string p = dir.file("f.h5");
    auto expect_message = [&](const std::string& a, const std::string& b) {
        const std::string m = read_error(p);
        EXPECT_NE(m.find(p), std::string::npos) << m;
        EXPECT_NE(m.find(a), std::string::npos) << m;
        EXPECT_NE(m.find(b), std::string::npos) << m;
    };
    write_by_hand(p, g, {2, 3, 4});
    EXPECT_EQ(read_error(p), "");  // the minimal file is fine
    write_by_hand(p, g, {});
    expect_message("/fields/occupancy", "missing");
    write_by_hand(p, g, {2, 4, 3});
    expect_message("/fields/occupancy", "expected shape (2 x 3 x 4), found (2 x 4 x 3)");
    write_by_hand(p, g, {2, 3, 4}, {2, 3, 4});
    expect_message("/fields/velocity", "expected shape (2 x 3 x 4 x 3), found (2 x 3 x 4)");
    write_by_hand(p, g, {2, 3, 4}, {}, false);
    expect_message("/grid", "no group");
    Grid zero = g;
    zero.shape[1] = 0;
    write_by_hand(p, zero, {2, 3, 4});
    expect_message("/grid", "at least 1 cell");
    Grid flat = g;
    flat.spacing[2] = -1.0;
    write_by_hand(p, flat, {2, 3, 4});
    expect_message("/grid", "spacing > 0");
    dir.write("f.h5", "not an HDF5 file\n");
    expect_message("f.h5", "HDF5");
}

TEST(FieldsFile, AProjectionWithTheWrongAxesIsRefused) {
    TempDir dir;
    const std::string p = dir.file("f.h5");
    {
        h5::File f = h5::File::create(p);
        h5::Group grid = f.create_group("/grid");
        grid.set_attribute("origin", std::vector<double>{0, 0, 0});
        grid.set_attribute("spacing", std::vector<double>{1, 1, 1});
        grid.set_attribute("shape", std::vector<std::uint64_t>{2, 3, 4});
        grid.close();
        f.create_group("/fields").close();
        h5::Dataset::write(f, "/fields/occupancy", {2, 3, 4}, std::vector<double>(24, 0.0)).close();
        h5::Group zy = f.create_group("/projections/zy");
        zy.set_attribute("axes", "y,z");
        zy.close();
        f.close();
    }
    const std::string m = read_error(p);
    EXPECT_NE(m.find("/projections/zy: expected the attribute axes \"z,y\", found \"y,z\""),
              std::string::npos)
        << m;
}
