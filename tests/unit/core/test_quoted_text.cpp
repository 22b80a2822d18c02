// Input text shown in messages (quoted_text.hpp): printable ASCII unchanged, a tab as \t, every
// other byte (controls, DEL, bytes of UTF-8 or binary) as \xNN in upper-case hex, and the text
// cut to its first max_bytes with "..." when longer.
#include <gtest/gtest.h>

#include <string>

#include "peptkit/core/quoted_text.hpp"

using peptkit::core::quoted_text;

TEST(QuotedText, PrintableAsciiIsShownAsItIs) {
    const std::string all = [] {
        std::string s;
        for (int c = 0x20; c < 0x7f; ++c) s.push_back(static_cast<char>(c));
        return s;
    }();
    EXPECT_EQ(quoted_text(all, all.size()), all);
}

TEST(QuotedText, OtherBytesAreEscaped) {
    EXPECT_EQ(quoted_text("a\tb"), "a\\tb");
    EXPECT_EQ(quoted_text(std::string("\x1b[31mred", 8)), "\\x1B[31mred");
    EXPECT_EQ(quoted_text(std::string("\0\n\r\x7f", 4)), "\\x00\\x0A\\x0D\\x7F");
    EXPECT_EQ(quoted_text("\xc3\xa9"), "\\xC3\\xA9");  // UTF-8 e acute: two bytes
}

TEST(QuotedText, LongTextIsCutAtMaxBytesOfInput) {
    EXPECT_EQ(quoted_text("abcdef", 6), "abcdef");
    EXPECT_EQ(quoted_text("abcdefg", 6), "abcdef...");
    // The bound counts input bytes, not the escapes they become.
    EXPECT_EQ(quoted_text("\x01\x02\x03", 2), "\\x01\\x02...");
    EXPECT_EQ(quoted_text(std::string(100, 'x')).size(), 40u + 3u);  // the default, 40
}
