// Progress lines (progress.hpp): shown only when wanted and stderr is a terminal, so that a log
// file or a pipe gets none of them; on a terminal (a pseudo-terminal here) a line starts with
// a carriage return and the label, gives the share done and the text, and clears the rest of
// the line; finish() clears it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "peptkit/core/progress.hpp"

using peptkit::core::Progress;

TEST(Progress, NothingIsShownWhenNotWantedOrNotOnATerminal) {
    EXPECT_FALSE(Progress("x", false).enabled());
    EXPECT_EQ(Progress("x", true).enabled(), ::isatty(STDERR_FILENO) == 1);
}

TEST(Progress, OnATerminalALineGivesTheShareDoneAndIsClearedAtTheEnd) {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(::grantpt(master), 0);
    ASSERT_EQ(::unlockpt(master), 0);
    const int slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
    ASSERT_GE(slave, 0);
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    ASSERT_EQ(::dup2(slave, STDERR_FILENO), STDERR_FILENO);
    {
        Progress p("pept-locate", true);
        EXPECT_TRUE(p.enabled());
        p.update(1, 4, "1.00 M LORs");
        p.finish();
    }
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    ::close(slave);
    // The terminal may hand the bytes over in more than one read: read until they are all there
    // (or nothing more comes within a second).
    const std::string expected = "\rpept-locate:  25.0%  1.00 M LORs\x1b[K\r\x1b[K";
    std::string got;
    while (got.size() < expected.size()) {
        pollfd ready{master, POLLIN, 0};
        if (::poll(&ready, 1, 1000) <= 0) break;
        char buf[256];
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
    }
    ::close(master);
    EXPECT_EQ(got, expected);
}
