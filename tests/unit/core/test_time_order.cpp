// The time check every reader makes row by row (time_order.hpp): finite times that never go
// back are accepted, equal times too; NaN, infinities and a step back are refused with the two
// times named, and a refused time does not become the last one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "peptkit/core/time_order.hpp"

using peptkit::core::TimeOrder;

TEST(TimeOrder, NonDecreasingFiniteTimesAreAccepted) {
    TimeOrder order;
    for (double t : {-5.0, -5.0, 0.0, 0.5, 0.5, 1e12}) EXPECT_EQ(order.check(t), "") << t;
}

TEST(TimeOrder, NonFiniteTimesAreRefused) {
    TimeOrder order;
    EXPECT_EQ(order.check(std::nan("")), "time is not a finite number");
    EXPECT_EQ(order.check(std::numeric_limits<double>::infinity()), "time is not a finite number");
    EXPECT_EQ(order.check(-std::numeric_limits<double>::infinity()), "time is not a finite number");
    // Nothing was taken as the last time: any finite time may come first.
    EXPECT_EQ(order.check(-1e9), "");
}

TEST(TimeOrder, AStepBackNamesBothTimesAndLeavesTheLastTimeAsItWas) {
    TimeOrder order;
    ASSERT_EQ(order.check(10.25), "");
    EXPECT_EQ(order.check(10.125), "time goes backwards: t = 10.125 ms after t = 10.25 ms");
    // The refused 10.125 did not replace 10.25.
    EXPECT_EQ(order.check(10.2), "time goes backwards: t = 10.2 ms after t = 10.25 ms");
    EXPECT_EQ(order.check(10.25), "");
}
