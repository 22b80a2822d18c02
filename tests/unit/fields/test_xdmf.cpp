// The .xdmf beside a fields file: its text (axes listed z, y, x; the HDF5 file named relative
// to the .xdmf), and a real XDMF reader (VTK's, as ParaView uses) finding every cell at its
// place in mm with its value; skipped with a message when no reader is installed.
#include "peptkit/fields/xdmf.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hand_field_sets.hpp"
#include "peptkit/fields/fields_file.hpp"
#include "temp_dir.hpp"

using namespace peptkit::fields;
using peptkit::testing::grid_of;
using peptkit::testing::TempDir;

namespace {

// The known fields of tests/support/check_xdmf.py over `g`.
FieldSet known_fields(const Grid& g) {
    FieldSet s;
    s.grid = g;
    s.species_names = {"small", "large1"};
    const std::size_t n = g.cells();
    s.occupancy.resize(n);
    s.velocity.resize(3 * n);
    s.speed.resize(n);
    s.phi_small.resize(n);
    s.species_occupancy.assign(2, std::vector<double>(n, 0.25));
    for (std::size_t i = 0; i < g.shape[0]; ++i) {
        for (std::size_t j = 0; j < g.shape[1]; ++j) {
            for (std::size_t k = 0; k < g.shape[2]; ++k) {
                const std::size_t c = g.index(i, j, k);
                const double key = static_cast<double>(i + 10 * j + 100 * k);
                s.occupancy[c] = key;
                s.velocity[3 * c] = static_cast<double>(i) + 0.25;
                s.velocity[3 * c + 1] = static_cast<double>(j) + 0.5;
                s.velocity[3 * c + 2] = static_cast<double>(k) + 0.75;
                s.speed[c] = (i == 1 && j == 2 && k == 3) ? peptkit::testing::nan
                                                          : 1.0 + static_cast<double>(i * j * k);
                s.phi_small[c] = 0.001 * key;
            }
        }
    }
    return s;
}

std::string text_of(const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Runs the reader script under `python`: its exit status (77: no reader there).
int run_reader(const std::string& python, const std::string& xdmf, const Grid& g,
               const std::string& log) {
    std::string cmd = python + " " PEPTKIT_SOURCE_DIR "/tests/support/check_xdmf.py " + xdmf;
    auto arg = [&cmd](const std::string& value) {
        cmd += ' ';
        cmd += value;
    };
    for (std::size_t n : g.shape) arg(std::to_string(n));
    for (double v : g.origin) arg(std::to_string(v));
    for (double v : g.spacing) arg(std::to_string(v));
    cmd += " > " + log + " 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(Xdmf, PathBesideTheHdf5File) {
    EXPECT_EQ(xdmf_path_for("out/run.h5"), "out/run.xdmf");
    EXPECT_EQ(xdmf_path_for("run"), "run.xdmf");
}

TEST(Xdmf, TextListsTheAxesZYXAndNamesTheFileRelatively) {
    TempDir dir;
    const Grid g = grid_of({-40.5, -30.25, 2.0}, {2.0, 2.5, 1.5}, {4, 3, 5});
    const FieldSet s = known_fields(g);
    std::filesystem::create_directories(dir.file("sub"));
    write_xdmf(dir.file("sub/f.xdmf"), dir.file("f.h5"), s);
    const std::string x = text_of(dir.file("sub/f.xdmf"));
    EXPECT_NE(x.find("TopologyType=\"3DCoRectMesh\" Dimensions=\"6 4 5\""), std::string::npos) << x;
    EXPECT_NE(x.find(">2 -30.25 -40.5</DataItem>"), std::string::npos) << x;  // origin z, y, x
    EXPECT_NE(x.find(">1.5 2.5 2</DataItem>"), std::string::npos) << x;       // spacing z, y, x
    EXPECT_NE(x.find("Dimensions=\"5 3 4 3\" NumberType=\"Float\" Precision=\"8\" "
                     "Format=\"HDF\">../f.h5:/xdmf/velocity<"),
              std::string::npos)
        << x;
    EXPECT_NE(x.find("AttributeType=\"Vector\" Center=\"Cell\""), std::string::npos);
    EXPECT_NE(x.find("Name=\"occupancy_large1\""), std::string::npos);
    EXPECT_EQ(xdmf_text(s, "a&b.h5").find("a&b.h5"), std::string::npos);  // escaped
    EXPECT_NE(xdmf_text(s, "a&b.h5").find("a&amp;b.h5:/xdmf/speed"), std::string::npos);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});  // nothing else, no temporary
}

TEST(Xdmf, VtkReadersFindEveryCellAtItsPlaceWithItsValue) {
    TempDir dir;
    const Grid g = grid_of({-40.5, -30.25, 2.0}, {2.0, 2.5, 1.5}, {4, 3, 5});
    FieldsFile c;
    c.fields = known_fields(g);
    write_fields_file(dir.file("f.h5"), c);
    write_xdmf(dir.file("f.xdmf"), dir.file("f.h5"), c.fields);
    int rc = run_reader("/usr/bin/python3", dir.file("f.xdmf"), g, dir.file("log"));
    if (rc == 77 || rc == 127) rc = run_reader("pvpython", dir.file("f.xdmf"), g, dir.file("log"));
    if (rc == 77 || rc == 127) {
        GTEST_SKIP() << "no XDMF reader: neither /usr/bin/python3 nor pvpython has VTK's "
                        "vtkIOXdmf2/vtkIOXdmf3 (Debian: python3-paraview; python3-vtk9 lacks "
                        "them): "
                     << text_of(dir.file("log"));
    }
    EXPECT_EQ(rc, 0) << text_of(dir.file("log"));
    EXPECT_NE(text_of(dir.file("log")).find("vtkXdmf3Reader: 60 cells"), std::string::npos)
        << text_of(dir.file("log"));
}

TEST(Xdmf, TheFieldsInTheirOwnOrderWouldBeMisplaced) {
    // The control: an .xdmf pointing at /fields/occupancy (z fastest) instead of the x-fastest
    // copy puts the values in the wrong cells, so the reader test above can fail.
    TempDir dir;
    const Grid g = grid_of({0, 0, 0}, {1, 1, 1}, {4, 3, 5});
    FieldsFile c;
    c.fields = known_fields(g);
    write_fields_file(dir.file("f.h5"), c);
    std::string x = xdmf_text(c.fields, dir.file("f.h5"));
    for (const std::string name : {"occupancy", "velocity", "speed", "phi_small"}) {
        const std::string from = ":/xdmf/" + name + "<", to = ":/fields/" + name + "<";
        const std::size_t at = x.find(from);
        ASSERT_NE(at, std::string::npos) << name;
        x = x.substr(0, at) + to + x.substr(at + from.size());
    }
    std::ofstream(dir.file("f.xdmf")) << x;
    int rc = run_reader("/usr/bin/python3", dir.file("f.xdmf"), g, dir.file("log"));
    if (rc == 77 || rc == 127) rc = run_reader("pvpython", dir.file("f.xdmf"), g, dir.file("log"));
    if (rc == 77 || rc == 127) GTEST_SKIP() << "no XDMF reader";
    EXPECT_EQ(rc, 1) << text_of(dir.file("log"));
    EXPECT_NE(text_of(dir.file("log"))
                  .find("FAIL vtkXdmfReader: cell at (1.5, 0.5, 0.5) mm: "
                        "occupancy"),
              std::string::npos)
        << text_of(dir.file("log"));
}
