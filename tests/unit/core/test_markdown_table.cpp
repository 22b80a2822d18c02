// MarkdownTable: the exact text of a pipe table, cells escaped so that a row stays one line,
// and rows of the wrong width refused.
#include <gtest/gtest.h>

#include "peptkit/core/error.hpp"
#include "peptkit/core/markdown_table.hpp"

namespace {

using peptkit::core::MarkdownTable;

TEST(MarkdownTable, HeaderSeparatorAndRows) {
    MarkdownTable t({"a", "speed (m/s)", "c"});
    EXPECT_EQ(t.columns(), 3u);
    EXPECT_EQ(t.rows(), 0u);
    EXPECT_EQ(t.str(), "| a | speed (m/s) | c |\n|---|---|---|\n");
    t.add_row({"1", "0.5", ""});
    t.add_row({"10", "1", "x y"});
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.str(),
              "| a | speed (m/s) | c |\n"
              "|---|---|---|\n"
              "| 1 | 0.5 |  |\n"
              "| 10 | 1 | x y |\n");
}

TEST(MarkdownTable, OneColumn) {
    MarkdownTable t({"only"});
    t.add_row({"v"});
    EXPECT_EQ(t.str(), "| only |\n|---|\n| v |\n");
}

TEST(MarkdownTable, PipesAreEscapedAndLineBreaksBecomeSpaces) {
    MarkdownTable t({"a|b"});
    t.add_row({"x|y\nz\r\n"});
    EXPECT_EQ(t.str(), "| a\\|b |\n|---|\n| x\\|y z   |\n");
}

TEST(MarkdownTable, RefusesRowsOfTheWrongWidthAndNoColumns) {
    MarkdownTable t({"a", "b"});
    EXPECT_THROW(t.add_row({"1"}), peptkit::core::ParameterError);
    EXPECT_THROW(t.add_row({"1", "2", "3"}), peptkit::core::ParameterError);
    EXPECT_EQ(t.rows(), 0u);
    try {
        t.add_row({"1"});
    } catch (const peptkit::core::ParameterError& e) {
        EXPECT_STREQ(e.what(), "Markdown table: a row of 1 cells in a table of 2 columns");
    }
    EXPECT_THROW(MarkdownTable({}), peptkit::core::ParameterError);
}

}  // namespace
