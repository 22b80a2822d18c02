// Locations in columns (location_block.hpp): a location goes in and comes back whole (but for
// `used`, which files do not carry), the label and cluster size default to 0, append keeps the
// order, and the floating-point columns are t, x, y, z, error in the files' order.
#include <gtest/gtest.h>

#include "peptkit/core/location_block.hpp"

using namespace peptkit::core;

TEST(LocationBlock, ALocationComesBackWholeButForUsed) {
    LocationBlock b;
    b.push_back(Location{1.5, -2.0, 3.0, 4.25, 0.75, 180, 2, 41});
    b.push_back(9.0, 8.0, 7.0, 6.0, 5.0);
    ASSERT_EQ(b.size(), 2u);
    const Location a = b.at(0);
    EXPECT_EQ(a.t, 1.5);
    EXPECT_EQ(a.x, -2.0);
    EXPECT_EQ(a.y, 3.0);
    EXPECT_EQ(a.z, 4.25);
    EXPECT_EQ(a.error, 0.75);
    EXPECT_EQ(a.used, 0u);
    EXPECT_EQ(a.label, 2);
    EXPECT_EQ(a.cluster_size, 41);
    EXPECT_EQ(b.at(1).label, 0);
    EXPECT_EQ(b.at(1).cluster_size, 0);
}

TEST(LocationBlock, ColumnsAreInFileOrderAndAppendKeepsOrder) {
    LocationBlock a, b;
    a.push_back(1, 2, 3, 4, 5, -1, 7);
    b.push_back(10, 20, 30, 40, 50, 3, 9);
    a.append(b);
    ASSERT_EQ(a.size(), 2u);
    const auto c = a.columns();
    for (std::size_t k = 0; k < LocationBlock::columns_count; ++k) {
        EXPECT_EQ((*c[k])[0], static_cast<double>(k + 1));
        EXPECT_EQ((*c[k])[1], 10.0 * static_cast<double>(k + 1));
    }
    EXPECT_EQ(a.label[0], -1);
    EXPECT_EQ(a.label[1], 3);
    EXPECT_EQ(a.cluster_size[1], 9);
    a.clear();
    EXPECT_TRUE(a.empty() && a.label.empty() && a.cluster_size.empty());
}
