// Numbers read from files are checked before anything is allocated for them
// (resource_limits.hpp): the helper itself, and the readers that use it, each given a small
// file that declares far more than it holds (H5MD frames and particles, a LIGGGHTS frame's
// atoms, a scenario or a mesh that is a device). Every refusal names the file, the place and
// the count, and comes before the allocation (each case would take gigabytes otherwise).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <tuple>
#include <vector>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/h5md_input.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/liggghts_dump.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/core/track_reader.hpp"
#include "peptkit/sim/run_size.hpp"
#include "peptkit/sim/scenario.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::core;
namespace sim = peptkit::sim;
using peptkit::testing::error_of;
using peptkit::testing::TempDir;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(ResourceLimits, CountsBeyondTheFileOrTheBudgetAreRefused) {
    const MemoryBudget budget{1'000'000, "a test's budget"};
    const CountSource source{"x.h5", "/value", "frames"};
    EXPECT_EQ(checked_count(source, 1000, 24, 24'000, 100, budget), 1000u);
    const std::string file = error_of([&] { checked_count(source, 1001, 24, 24'000, 0, budget); });
    EXPECT_TRUE(has(file,
                    "x.h5: /value: 1001 frames of at least 24 B each need 24 kB, but the "
                    "file has 24 kB for them"))
        << file;
    const std::string memory =
        error_of([&] { checked_count(source, 20'000, 0, unknown_size, 100, budget); });
    EXPECT_TRUE(has(memory,
                    "20000 frames of 100 B each would take 2 MB, more than the 1 MB of "
                    "a test's budget"))
        << memory;
    // Products that overflow 64 bits are still refused.
    EXPECT_TRUE(has(error_of([&] {
                        checked_count(source, ~std::uint64_t{0}, 1 << 20, unknown_size, 1 << 20,
                                      budget);
                    }),
                    "would take"));
    EXPECT_EQ(format_bytes(std::uint64_t{512}), "512 B");
    EXPECT_EQ(format_bytes(2.2e9), "2.2 GB");
}

TEST(ResourceLimits, TheMachinesBudgetIsKnown) {
    const MemoryBudget b = memory_budget();
    EXPECT_GT(b.bytes, 0u);
    EXPECT_FALSE(b.source.empty());
}

TEST(ResourceLimits, AWholeFileReadIsBounded) {
    TempDir dir;
    const std::string small = dir.write("s.toml", "a = 1\n");
    EXPECT_EQ(read_file_within(small, 100, "a scenario file"), "a = 1\n");
    const std::string big = error_of([&] { read_file_within(small, 3, "a scenario file"); });
    EXPECT_TRUE(has(big, "s.toml: more than 3 B: too large for a scenario file")) << big;
    // A device is read only up to the bound.
    const std::string zero = error_of([] { read_file_within("/dev/zero", 1000, "a mesh"); });
    EXPECT_TRUE(has(zero, "/dev/zero: more than 1 kB: too large for a mesh")) << zero;
}

TEST(ResourceLimits, AScenarioOfDevZeroIsRefusedAndAMeshOfItNamed) {
    const std::string scenario = error_of([] { sim::read_scenario("/dev/zero"); });
    EXPECT_TRUE(has(scenario, "/dev/zero: more than 16 MB: too large for a scenario file"))
        << scenario;
    TempDir dir;
    const std::string path = dir.write("mesh.toml", R"([drum]
[[drum.section]]
shape = "mesh"
file = "/dev/zero"
[particles]
[[particles.species]]
name = "glass"
diameter = 0.003
)");
    const std::string mesh = error_of([&] { sim::read_scenario(path); });
    EXPECT_TRUE(has(mesh, "drum.section[0].file: /dev/zero is not a regular file")) << mesh;
    EXPECT_FALSE(has(mesh, "does not exist")) << mesh;
}

// An H5MD series whose datasets declare `frames` rows of `particles` but hold nothing
// (contiguous datasets, never written: HDF5 allocates their storage late).
void write_declared_series(const std::string& path, hsize_t frames, hsize_t particles) {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    const hsize_t dv[3] = {frames, particles, 3}, dt[1] = {frames};
    for (const auto& [name, rank, dims] : {std::tuple{"/particles/tracers/position/value", 3, dv},
                                           std::tuple{"/particles/tracers/position/time", 1, dt}}) {
        const hid_t space = H5Screate_simple(rank, dims, nullptr);
        const hid_t d = H5Dcreate2(f, name, H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(d, 0) << name;
        H5Dclose(d);
        H5Sclose(space);
    }
    H5Pclose(lcpl);
    H5Fclose(f);
}

TEST(ResourceLimits, H5mdFramesTheFileCannotHoldAreRefused) {
    TempDir dir;
    const std::string path = dir.file("declared.h5");
    write_declared_series(path, 30'000'000, 1);
    const std::string e = error_of([&] { open_track_reader(path, {}); });
    EXPECT_TRUE(has(e,
                    "declared.h5: /particles/tracers/position/value (30000000 x 1 x 3): "
                    "90000000 values of at least 8 B each need 720 MB, but the file has"))
        << e;
    // Particles declared by the dimensions of an empty series are refused by the budget.
    const std::string wide = dir.file("wide.h5");
    write_declared_series(wide, 0, hsize_t{1} << 60);
    const std::string w = error_of([&] { open_track_reader(wide, {}); });
    EXPECT_TRUE(has(w,
                    "wide.h5: /particles/tracers/position/value (0 x 1152921504606846976 x "
                    "3): 1152921504606846976 particles of 24 B each would take"))
        << w;
}

TEST(ResourceLimits, AWholeDatasetIsReadOnlyIfTheFileHoldsIt) {
    TempDir dir;
    const std::string path = dir.file("d.h5");
    write_declared_series(path, hsize_t{1} << 40, 1);
    const h5::File f = h5::File::open(path);
    const std::string e = error_of(
        [&] { h5::Dataset::open(f, "/particles/tracers/position/time").read_all<double>(); });
    EXPECT_TRUE(has(e,
                    "d.h5: /particles/tracers/position/time (1099511627776): 1099511627776 "
                    "values of at least 8 B each"))
        << e;
}

TEST(ResourceLimits, LiggghtsAtomsBeyondTheFileAreRefusedAtTheirLine) {
    const std::string text =
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n9000000000000000000\n"
        "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z\n1 1 0 0 0\n";
    LiggghtsDumpOptions o;
    o.timestep_s = 1e-5;
    o.need_diameter = false;
    LiggghtsDumpReader r("huge.dump", text, o);
    DumpFrame frame;
    const std::string e = error_of([&] { r.next(frame); });
    EXPECT_TRUE(has(e,
                    "huge.dump: line 4: 9000000000000000000 rows of atoms of at least 10 B "
                    "each need"))
        << e;
}

// LAMMPS's `dump_modify units yes` and `time yes` write their items before the TIMESTEP.
TEST(ResourceLimits, LammpsUnitsAndTimeBeforeTheTimestepAreRead) {
    const std::string text =
        "ITEM: UNITS\nsi\nITEM: TIME\n0.5\nITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n1\n"
        "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z\n1 1 0.1 0.2 0.3\n"
        "ITEM: TIME\n0.75\nITEM: TIMESTEP\n150\nITEM: NUMBER OF ATOMS\n1\n"
        "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y z\n1 1 0.1 0.2 0.4\n";
    LiggghtsDumpOptions o;
    o.need_diameter = false;
    LiggghtsDumpReader r("lammps.dump", text, o);
    DumpFrame f;
    ASSERT_TRUE(r.next(f));
    EXPECT_EQ(f.step, 100);
    EXPECT_DOUBLE_EQ(f.t, 500.0);
    ASSERT_TRUE(r.next(f));
    EXPECT_DOUBLE_EQ(f.t, 750.0);
    EXPECT_DOUBLE_EQ(f.z[0], 400.0);
    EXPECT_FALSE(r.next(f));
    LiggghtsDumpReader lj("lj.dump", "ITEM: UNITS\nlj\nITEM: TIMESTEP\n0\n", o);
    const std::string e = error_of([&] { lj.next(f); });
    EXPECT_TRUE(has(e, "lj.dump:2: units 'lj': only SI dumps")) << e;
}

// circumradius = 12: metres typed where millimetres were meant (or the other way round).
TEST(ResourceLimits, AScenarioOfTooManyBeadsIsRefusedBeforeItsFilling) {
    TempDir dir;
    const std::string path = dir.write("slip.toml", R"([drum]
[[drum.section]]
circumradius = 12
width = 0.01
[particles]
[[particles.species]]
name = "glass"
diameter = 0.003
[contact]
contact_time = 5e-4
)");
    const sim::Scenario s = sim::read_scenario(path);
    const sim::RunSize size = sim::run_size(s);
    EXPECT_GT(size.beads, 90'000'000);
    EXPECT_GT(size.memory_bytes, 9e10);
    const MemoryBudget plenty{~std::uint64_t{0}, "plenty"};
    const std::string e = error_of([&] { sim::check_run_size(s, size, false, plenty); });
    EXPECT_TRUE(has(e,
                    "slip.toml: drum.section[0]: circumradius = 12 m, width = 0.01 m; "
                    "particles.fill = 0.5 give 96000000 beads"))
        << e;
    EXPECT_TRUE(has(e, "more than the limit of 10000000 beads")) << e;
    EXPECT_TRUE(has(e, "--force")) << e;
    EXPECT_EQ(error_of([&] { sim::check_run_size(s, size, true, plenty); }), "(no error)");
    // A run within the bead limit but above the memory is refused by the budget.
    sim::RunSize small = size;
    small.beads = 1000;
    small.memory_bytes = 2e6;
    const std::string m = error_of([&] {
        sim::check_run_size(s, small, false, {1'000'000, "a test's budget"});
    });
    EXPECT_TRUE(has(m, "the memory is 2 MB, more than the 1 MB of a test's budget")) << m;
}

}  // namespace
