// printf_text: the text printf writes, whatever its length.
#include <gtest/gtest.h>

#include <cstdarg>

#include <string>

#include "peptkit/core/printf_text.hpp"

namespace {

TEST(PrintfText, FormatsAsPrintfDoes) {
    EXPECT_EQ(peptkit::core::printf_text("%.3f", 2.71828), "2.718");
    EXPECT_EQ(peptkit::core::printf_text("%g m/s, %s", 0.1, "x"), "0.1 m/s, x");
    EXPECT_EQ(peptkit::core::printf_text("%zu LORs, %d %%", std::size_t{250}, 5), "250 LORs, 5 %");
    EXPECT_EQ(peptkit::core::printf_text("%s", ""), "");
}

TEST(PrintfText, LongTextIsNotCut) {
    // Longer than any fixed buffer the callers used to have (200-256 characters).
    const std::string word(1000, 'a');
    const std::string t = peptkit::core::printf_text("[%s] %d", word.c_str(), 42);
    EXPECT_EQ(t.size(), 1005u);
    EXPECT_EQ(t.substr(0, 2), "[a");
    EXPECT_EQ(t.substr(t.size() - 4), "] 42");
}

}  // namespace

namespace {

std::string through_varargs(const char* format, ...) {
    std::va_list args;
    va_start(args, format);
    std::string text = peptkit::core::vprintf_text(format, args);
    va_end(args);
    return text;
}

}  // namespace

TEST(PrintfText, TheVaListFormIsTheSameWhateverItsLength) {
    EXPECT_EQ(through_varargs("%d LORs in %.2f s", 4000, 0.5), "4000 LORs in 0.50 s");
    const std::string long_word(10000, 'q');
    EXPECT_EQ(through_varargs("<%s>", long_word.c_str()), "<" + long_word + ">");
    EXPECT_EQ(through_varargs("%s", ""), "");
}
