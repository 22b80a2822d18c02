// write_text_file: the bytes written are the bytes given, an existing file is replaced whole,
// and a failure throws OutputError and leaves nothing behind.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/write_text_file.hpp"
#include "temp_dir.hpp"

namespace {

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(WriteTextFile, WritesTheBytesGiven) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("t.md");
    std::string text = "| a |\n|---|\n";
    text += std::string(3u << 20, 'x');  // larger than TextOutput's buffer
    text += std::string("\0end", 4);
    peptkit::core::write_text_file(path, text);
    EXPECT_EQ(read(path), text);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.md"});  // no temporary file left
}

TEST(WriteTextFile, ReplacesAnExistingFileWhole) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.write("t.md", "a much longer old content\n");
    peptkit::core::write_text_file(path, "new\n");
    EXPECT_EQ(read(path), "new\n");
    peptkit::core::write_text_file(path, "");
    EXPECT_EQ(read(path), "");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"t.md"});
}

TEST(WriteTextFile, AFailureThrowsAndLeavesNothing) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("no/such/folder/t.md");
    try {
        peptkit::core::write_text_file(path, "x");
        FAIL() << "no error";
    } catch (const peptkit::core::OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
