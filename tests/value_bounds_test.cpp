// The range vocabulary the JSON and Tachyon readers share (src/common/scene/value_bounds.h).
#include "common/scene/value_bounds.h"

#include <gtest/gtest.h>

namespace fastrt {
namespace {

TEST(ValueBounds, ContainsHonoursOpenAndClosedEnds) {
    EXPECT_TRUE(Bounds::any().contains(-1e300));
    EXPECT_FALSE(Bounds::greater_than(0).contains(0));
    EXPECT_TRUE(Bounds::at_least(0).contains(0));
    EXPECT_TRUE(Bounds::closed(0, 1).contains(1));
    EXPECT_FALSE(Bounds::open(0, 180).contains(180));
}

TEST(ValueBounds, MessagesHaveOneShape) {
    EXPECT_EQ(bounds_violation(Bounds::closed(0, 64), format_number(100)),
              "must be in [0, 64], got 100");
    EXPECT_EQ(bounds_violation(Bounds::at_least(0), format_number(-1)), "must be >= 0, got -1");
    EXPECT_EQ(bounds_violation(Bounds::greater_than(0), format_float(-0.1f)),
              "must be > 0, got -0.1");
    EXPECT_EQ(Bounds::open(0, 180).describe(), "in (0, 180)");
}

TEST(ValueBounds, NumbersAreShortestRoundTrip) {
    EXPECT_EQ(format_number(5000), "5000");
    EXPECT_EQ(format_number(0.1), "0.1");
    EXPECT_EQ(format_number(1.5e30), "1.5e+30");
    EXPECT_EQ(format_float(0.1f), "0.1");  // not 0.10000000149011612
    EXPECT_EQ(format_float(1.0f / 3.0f), "0.33333334");
    EXPECT_EQ(format_float(2e6f), "2000000");
}

}  // namespace
}  // namespace fastrt
