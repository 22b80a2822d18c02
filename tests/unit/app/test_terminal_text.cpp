// Text bound for the terminal (terminal_text.hpp): control bytes shown as \xNN, newline, tab,
// printable ASCII and UTF-8 as they are.
#include <gtest/gtest.h>

#include <string>

#include "peptkit/app/terminal_text.hpp"

using peptkit::app::terminal_text;

TEST(AppTerminalText, ControlBytesAreShownAndTheRestPasses) {
    EXPECT_EQ(terminal_text("species \"gl\x1b[31mass\""), "species \"gl\\x1B[31mass\"");
    EXPECT_EQ(terminal_text(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(terminal_text("bell\a, cr\r, del\x7f"), "bell\\x07, cr\\x0D, del\\x7F");
    EXPECT_EQ(terminal_text("two lines\n\tand a tab"), "two lines\n\tand a tab");
    EXPECT_EQ(terminal_text("caf\xc3\xa9, \xce\xbcm"), "caf\xc3\xa9, \xce\xbcm");  // UTF-8
    EXPECT_EQ(terminal_text(""), "");
}
