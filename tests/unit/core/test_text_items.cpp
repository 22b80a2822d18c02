// Items of a short text value and whole numbers read from them (core/text_items.hpp): the
// items as written, separators counted exactly; a number is the whole item or nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "peptkit/core/text_items.hpp"

namespace {

using peptkit::core::parse_number;
using peptkit::core::split_items;
using Items = std::vector<std::string_view>;

TEST(TextItems, SplitKeepsTheItemsAsWritten) {
    EXPECT_EQ(split_items("x:90, z:30"), (Items{"x:90", " z:30"}));
    EXPECT_EQ(split_items("a"), (Items{"a"}));
    // n separators, n + 1 items: empty ones kept, so that a caller can refuse them.
    EXPECT_EQ(split_items(""), (Items{""}));
    EXPECT_EQ(split_items(","), (Items{"", ""}));
    EXPECT_EQ(split_items("a,,b,"), (Items{"a", "", "b", ""}));
    EXPECT_EQ(split_items(" large , small"), (Items{" large ", " small"}));
    EXPECT_EQ(split_items("1:2;3:4", ';'), (Items{"1:2", "3:4"}));
    EXPECT_EQ(split_items("1:2;3:4"), (Items{"1:2;3:4"}));
    // Views into the text itself.
    const std::string_view text = "ab,cd";
    EXPECT_EQ(split_items(text)[1].data(), text.data() + 3);
}

TEST(TextItems, NumbersAreTheWholeItem) {
    EXPECT_EQ(peptkit::core::parse_number("12.5"), 12.5);
    EXPECT_EQ(peptkit::core::parse_number(" +12.5\t"), 12.5);
    EXPECT_EQ(peptkit::core::parse_number("-3e2"), -300.0);
    EXPECT_EQ(peptkit::core::parse_number("0.1"), 0.1);  // correctly rounded
    for (const char* bad : {"", " ", "+", "12 mm", "1,5", "x", "1e999", "0x10", "--1", "1e5e"}) {
        EXPECT_FALSE(peptkit::core::parse_number(bad).has_value()) << bad;
    }
    // Infinities and NaN are numbers: the caller says that it needs a finite one.
    EXPECT_TRUE(std::isinf(*peptkit::core::parse_number("inf")));
    EXPECT_TRUE(std::isnan(*peptkit::core::parse_number("nan")));
}

}  // namespace
