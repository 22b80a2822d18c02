// The one rule of output safety: every path a run writes is checked, before any work, against
// every input (after resolving links; the files an HDF5 input would reach through external links
// or external storage are refused), against special files, and against the other paths written.
#include "peptkit/core/output_plan.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <filesystem>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::core::OutputPlan;
using peptkit::testing::TempDir;
namespace fs = std::filesystem;

// The message check() throws, or "" when it passes.
std::string refusal(const OutputPlan& plan) {
    try {
        plan.check();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

TEST(OutputPlan, AnOutputOverAnInputIsRefusedWhateverItsSpelling) {
    TempDir dir;
    const std::string in = dir.write("x.provenance.txt", "t,x1\n");
    fs::create_symlink(in, dir.file("link.txt"));
    fs::create_hard_link(in, dir.file("hard.txt"));
    for (const std::string& out :
         {in, dir.file("./x.provenance.txt"), dir.file("link.txt"), dir.file("hard.txt")}) {
        OutputPlan plan;
        plan.input(in, "the scenario");
        plan.output(dir.file("x.csv"), "-o");
        plan.output(out, "the provenance file of -o");
        EXPECT_EQ(refusal(plan), out + " is the input " + in +
                                     " (the scenario): writing it as the provenance file of -o "
                                     "would destroy the input (choose another output name)");
    }
    OutputPlan fine;
    fine.input(in);
    fine.output(dir.file("x.csv"));
    fine.outputs_in(dir.file("figs"), {"a.png", "a.provenance.txt"});  // a folder not yet made
    EXPECT_EQ(refusal(fine), "");
}

TEST(OutputPlan, AFigureNamedLikeAnInputInItsFolderIsRefused) {
    TempDir dir;
    fs::create_directory(dir.file("figs"));
    const std::string in = dir.write("figs/occupancy_xy.provenance.txt", "t,x,y,z,error\n");
    OutputPlan plan;
    plan.input(in);
    plan.outputs_in(dir.file("figs"), {"occupancy_xy.png", "occupancy_xy.provenance.txt"},
                    "a file of --png");
    EXPECT_NE(refusal(plan).find("is the input"), std::string::npos);
}

TEST(OutputPlan, APathWrittenTwiceIsRefusedBeforeAnyWork) {
    TempDir dir;
    OutputPlan plan;
    plan.output(dir.file("x.h5"), "-o");
    plan.output(dir.file("sub/../x.h5"), "--lors");  // neither exists yet
    EXPECT_EQ(refusal(plan), dir.file("sub/../x.h5") +
                                 " would be written twice, as -o and as --lors (choose "
                                 "different names)");
}

TEST(OutputPlan, SpecialFilesAtAnOutputPathAreRefused) {
    TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("pipe.h5").c_str(), 0600), 0);
    fs::create_symlink("/dev/full", dir.file("full.h5"));
    fs::create_directory(dir.file("folder.h5"));
    const std::pair<const char*, const char*> cases[] = {
        {"pipe.h5", ": is a FIFO (a named pipe), not a regular file"},
        {"full.h5", ": a symbolic link to a character device, not a regular file"},
        {"folder.h5", ": a folder of that name is in the way of the output"}};
    for (const auto& [name, text] : cases) {
        OutputPlan plan;
        plan.output(dir.file(name));
        EXPECT_EQ(refusal(plan).find(dir.file(name) + text), 0u) << refusal(plan);
    }
    OutputPlan device;
    device.output("/dev/null");
    EXPECT_NE(refusal(device).find("/dev/null: is a character device"), std::string::npos);
}

// An HDF5 file with a dataset /lors that is an external link to `target`.
void write_external_link(const std::string& path, const std::string& target) {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Lcreate_external(target.c_str(), "/lors", f, "lors", H5P_DEFAULT, H5P_DEFAULT), 0);
    H5Fclose(f);
}

// An HDF5 file whose dataset /lors keeps its bytes in the file `raw` (external storage).
void write_external_storage(const std::string& path, const std::string& raw) {
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hsize_t dims[2] = {2, 7};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    ASSERT_GE(H5Pset_external(dcpl, raw.c_str(), 0, 2 * 7 * 8), 0);
    const hid_t d = H5Dcreate2(f, "lors", H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ASSERT_GE(d, 0);
    H5Dclose(d);
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Fclose(f);
}

TEST(OutputPlan, HdfInputsReachingOtherFilesAreRefused) {
    TempDir dir;
    // The recording, reached through a link in the file given as input: pept-locate overwrote it.
    const std::string recording = dir.write("recording.h5", "");
    write_external_link(dir.file("link.h5"), recording);
    OutputPlan plan;
    plan.input(dir.file("link.h5"));
    plan.output(recording);
    EXPECT_EQ(refusal(plan).find(dir.file("link.h5") +
                                 ": '/lors' is an external link (to an object in another file): "
                                 "data in other files is not read"),
              0u)
        << refusal(plan);
    // External storage naming a file of secrets: refused, and none of its bytes in the message.
    const std::string secret = dir.write("secret.txt", "root:x:0:0:secret-bytes:/root:/bin/sh\n");
    write_external_storage(dir.file("stored.h5"), secret);
    OutputPlan stored;
    stored.input(dir.file("stored.h5"));
    const std::string m = refusal(stored);
    EXPECT_NE(m.find("the dataset '/lors' keeps its data in external files"), std::string::npos)
        << m;
    EXPECT_EQ(m.find("secret-bytes"), std::string::npos);
    // Every reader opens HDF5 inputs through h5::File::open, which refuses them the same way.
    EXPECT_THROW((void)peptkit::core::h5::File::open(dir.file("stored.h5")),
                 peptkit::core::InputError);
    EXPECT_NE(peptkit::testing::error_of([&] {
                  (void)peptkit::core::h5::File::open(dir.file("stored.h5"));
              }).find("external files"),
              std::string::npos);
}

}  // namespace
