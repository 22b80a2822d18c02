// A text table's header (csv_header.hpp): names split at commas and white space, kept in lower
// case, found without regard to case (the first of repeated names), -1 for a missing one; the
// line shown in messages is escaped and shortened.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "peptkit/core/csv_header.hpp"

using peptkit::core::CsvHeader;

TEST(CsvHeader, CommasAndWhiteSpaceSeparateTheSameNames) {
    const std::vector<std::string> expected{"t", "x", "y", "z"};
    for (const char* line : {"t,x,y,z", "T X Y Z", "t, x, y, z", "\tt\tx  y,z "}) {
        EXPECT_EQ(CsvHeader(line).names(), expected) << line;
    }
}

TEST(CsvHeader, ColumnsAreFoundByNameInAnyCase) {
    const CsvHeader h("t,X1,y1,z1,x2,Y2,z2,x1");
    EXPECT_EQ(h.size(), 8u);
    EXPECT_EQ(h.find("t"), 0);
    EXPECT_EQ(h.find("x1"), 1);  // the first of the two
    EXPECT_EQ(h.find("Y2"), 5);
    EXPECT_EQ(h.find("error"), -1);
}

TEST(CsvHeader, TheShownLineIsEscapedAndShort) {
    const CsvHeader h("t,x\x1b[2J," + std::string(200, 'y'));
    EXPECT_EQ(h.shown().find('\x1b'), std::string::npos);
    EXPECT_NE(h.shown().find("\\x1B"), std::string::npos);
    EXPECT_LT(h.shown().size(), 80u);
}
