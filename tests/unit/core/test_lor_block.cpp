// LORs in columns (lor_block.hpp): rows go in and come out in the column order t, x1, y1, z1,
// x2, y2, z2; views and spans are windows onto the same columns (a write through a span is seen
// in the block); append copies a range of another block; erase_front drops the first rows of
// every column.
#include <gtest/gtest.h>

#include "peptkit/core/lor_block.hpp"

using namespace peptkit::core;

namespace {

// LOR i: t = i, the endpoints 10 i + 1 .. 10 i + 6 (every value says where it came from).
LorBlock numbered(std::size_t n) {
    LorBlock b;
    for (std::size_t i = 0; i < n; ++i) {
        const double k = 10.0 * static_cast<double>(i);
        b.push_back(static_cast<double>(i), k + 1, k + 2, k + 3, k + 4, k + 5, k + 6);
    }
    return b;
}

LorRow row_of(std::size_t i) {
    const double k = 10.0 * static_cast<double>(i);
    return {static_cast<double>(i), k + 1, k + 2, k + 3, k + 4, k + 5, k + 6};
}

}  // namespace

TEST(LorBlock, RowsComeBackInTheColumnOrder) {
    const LorBlock b = numbered(4);
    ASSERT_EQ(b.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(b.row(i), row_of(i));
    EXPECT_EQ(b.z2[3], 36.0);
    LorBlock c;
    c.push_back(row_of(7));
    EXPECT_EQ(c.row(0), row_of(7));
}

TEST(LorBlock, ViewsAndSpansAreWindowsOntoTheSameColumns) {
    LorBlock b = numbered(5);
    const LorView v = b.view().sub(2, 2);
    ASSERT_EQ(v.size, 2u);
    EXPECT_EQ(v.row(0), row_of(2));
    EXPECT_EQ(v.row(1), row_of(3));
    LorSpan s = b.span(1, 3);
    s.sub(1, 1).x1[0] = -1.0;  // LOR 2's x1
    EXPECT_EQ(b.x1[2], -1.0);
    EXPECT_EQ(s.view().row(0), row_of(1));
    ASSERT_EQ(s.columns().size(), 7u);
    EXPECT_EQ(s.columns()[6][2], row_of(3)[6]);  // z2 of LOR 3
}

TEST(LorBlock, AppendCopiesARangeAndEraseFrontDropsRows) {
    const LorBlock source = numbered(6);
    LorBlock b = numbered(1);
    b.append(source, 3, 2);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(b.row(1), row_of(3));
    EXPECT_EQ(b.row(2), row_of(4));
    b.erase_front(2);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(b.row(0), row_of(4));
    for (const auto* column : b.columns()) EXPECT_EQ(column->size(), 1u);
    b.clear();
    EXPECT_TRUE(b.empty());
}
