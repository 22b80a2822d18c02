// Two names of one file (same_file.hpp), told apart by device and inode: another spelling of
// the path, a symbolic and a hard link are the same file, a copy is not, a missing path is no
// file; an input given twice is refused naming both spellings.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/same_file.hpp"
#include "temp_dir.hpp"

using namespace peptkit::core;

TEST(SameFile, SpellingsAndLinksAreTheSameFileACopyIsNot) {
    const peptkit::testing::TempDir dir;
    const std::string a = dir.write("a.csv", "t,x1,y1,z1,x2,y2,z2\n");
    std::filesystem::create_symlink(a, dir.file("sym.csv"));
    std::filesystem::create_hard_link(a, dir.file("hard.csv"));
    std::filesystem::copy_file(a, dir.file("copy.csv"));
    EXPECT_TRUE(same_file(a, a));
    EXPECT_TRUE(same_file(a, dir.file("./a.csv")));
    EXPECT_TRUE(same_file(a, dir.file("sym.csv")));
    EXPECT_TRUE(same_file(dir.file("hard.csv"), a));
    EXPECT_FALSE(same_file(a, dir.file("copy.csv")));
    EXPECT_FALSE(same_file(a, dir.file("missing.csv")));
    EXPECT_FALSE(same_file(dir.file("missing.csv"), dir.file("missing.csv")));
}

TEST(SameFile, AnInputGivenTwiceIsRefusedNamingBoth) {
    const peptkit::testing::TempDir dir;
    const std::string a = dir.write("a.csv", "x"), b = dir.write("b.csv", "x");
    std::filesystem::create_symlink(a, dir.file("sym.csv"));
    EXPECT_NO_THROW(refuse_repeated_inputs({a, b}));
    try {
        refuse_repeated_inputs({a, b, dir.file("sym.csv")});
        ADD_FAILURE() << "the link to a.csv accepted";
    } catch (const ParameterError& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("sym.csv") +
                                             " is given twice (it is the same file as " + a +
                                             "): joined, its LORs would be counted twice");
    }
}

TEST(SameFile, AnOutputOverAnInputIsRefused) {
    const peptkit::testing::TempDir dir;
    const std::string a = dir.write("a.csv", "x");
    std::filesystem::create_symlink(a, dir.file("sym.csv"));
    EXPECT_NO_THROW(refuse_outputs_over_inputs({a}, {dir.file("out.csv")}));
    EXPECT_THROW(refuse_outputs_over_inputs({a}, {dir.file("sym.csv")}), ParameterError);
}
