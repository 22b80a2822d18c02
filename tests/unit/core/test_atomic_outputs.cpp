// The text and HDF5 outputs that appear only when complete (text_output.hpp, hdf5_output.hpp):
// before commit() nothing is at the final name, after it the whole content is; an output
// abandoned (destroyed without commit, as on an error path) leaves no file and no part file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/hdf5_output.hpp"
#include "peptkit/core/text_output.hpp"
#include "temp_dir.hpp"

using namespace peptkit::core;

namespace {

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST(AtomicOutputs, ATextOutputAppearsWholeOnCommit) {
    const peptkit::testing::TempDir dir;
    const std::string out = dir.file("out.csv");
    std::string expected = "t,x\n";
    {
        TextOutput text(out);
        text.buffer() += "t,x\n";
        // More than the 1 MiB buffer: flushed on the way, still invisible.
        for (int i = 0; i < 200000; ++i) {
            text.number(i * 0.5);
            text.buffer() += ",7\n";
            text.maybe_flush();
        }
        EXPECT_FALSE(std::filesystem::exists(out));
        text.commit();
    }
    for (int i = 0; i < 200000; ++i) {
        std::ostringstream line;
        line << i * 0.5 << ",7\n";
        expected += line.str();
    }
    EXPECT_EQ(contents(out), expected);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicOutputs, AnAbandonedTextOutputLeavesNothing) {
    const peptkit::testing::TempDir dir;
    {
        TextOutput text(dir.file("out.csv"));
        text.buffer() += "t,x\n1,2\n";
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicOutputs, AnHdf5OutputAppearsOnCommitAndAnAbandonedOneLeavesNothing) {
    const peptkit::testing::TempDir dir;
    const std::string out = dir.file("out.h5");
    {
        Hdf5Output h5(out);
        h5::Dataset::write(h5.file(), "/values", {3}, std::vector<double>{1.0, 2.5, -4.0}).close();
        EXPECT_FALSE(std::filesystem::exists(out));
        h5.commit();
    }
    EXPECT_EQ(h5::Dataset::open(h5::File::open(out), "/values").read_all<double>(),
              (std::vector<double>{1.0, 2.5, -4.0}));
    {
        Hdf5Output h5(dir.file("abandoned.h5"));
        h5::Dataset::write(h5.file(), "/values", {1}, std::vector<double>{1.0}).close();
    }
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.h5"});
}
