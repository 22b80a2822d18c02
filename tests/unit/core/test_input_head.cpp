// The first bytes of an input, looked at without losing them (input_head.hpp): for a regular
// file the head is its first bytes and open_input() opens it afresh; for a FIFO (what a shell's
// <(...) gives) the head is read through the one stream, and open_input() hands that stream
// back, so that the reader gets every byte, the head's first. A missing file gives an empty
// head and nullptr with errno set.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <string>
#include <thread>

#include "peptkit/core/input_head.hpp"
#include "temp_dir.hpp"

using namespace peptkit::core;

namespace {

std::string read_all(std::FILE* f) {
    std::string s;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
    std::fclose(f);
    return s;
}

std::string numbered_lines(int n) {
    std::string s = "t,x1,y1,z1,x2,y2,z2\n";
    for (int i = 0; i < n; ++i) s += std::to_string(i) + ",1,2,3,4,5,6\n";
    return s;
}

}  // namespace

TEST(InputHead, ARegularFileIsReadFromItsStartAgain) {
    const peptkit::testing::TempDir dir;
    const std::string text = numbered_lines(100);
    const std::string path = dir.write("lors.csv", text);
    EXPECT_EQ(input_head(path, 16), text.substr(0, 16));
    EXPECT_EQ(input_head(path, 16), text.substr(0, 16));  // asked again: the same
    EXPECT_EQ(input_head(path, 1 << 20), text);           // shorter than asked: all of it
    std::FILE* f = open_input(path);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(read_all(f), text);
}

TEST(InputHead, AFifoLosesNoByteToItsHead) {
    const peptkit::testing::TempDir dir;
    const std::string path = dir.file("pipe");
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    const std::string text = numbered_lines(20000);  // far more than the head and a pipe's buffer
    std::thread writer([&] {
        std::FILE* w = std::fopen(path.c_str(), "wb");
        ASSERT_NE(w, nullptr);
        std::fwrite(text.data(), 1, text.size(), w);
        std::fclose(w);
    });
    const std::string head = input_head(path, 1000);
    EXPECT_EQ(head, text.substr(0, 1000));
    EXPECT_EQ(input_head(path, 1000), head);  // the kept bytes, not a second read
    std::FILE* f = open_input(path);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(read_all(f), text);
    writer.join();
}

TEST(InputHead, AMissingFileHasNoHeadAndDoesNotOpen) {
    const peptkit::testing::TempDir dir;
    EXPECT_EQ(input_head(dir.file("missing.csv")), "");
    errno = 0;
    EXPECT_EQ(open_input(dir.file("missing.csv")), nullptr);
    EXPECT_EQ(errno, ENOENT);
}
