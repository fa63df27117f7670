// The time-left estimate of the progress lines, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "srs/session/time_left.hpp"

TEST(TimeLeft, ExtrapolatesTheRateSoFar) {
    // 30 of 120 in 60 s: 2 s each, 90 to go -> 180 s
    ASSERT_TRUE(srs::secondsLeft(30, 120, 60.0).has_value());
    EXPECT_DOUBLE_EQ(*srs::secondsLeft(30, 120, 60.0), 180.0);
    EXPECT_DOUBLE_EQ(*srs::secondsLeft(1, 10000, 4.0), 39996.0);
    EXPECT_DOUBLE_EQ(*srs::secondsLeft(120, 120, 60.0), 0.0);
}

TEST(TimeLeft, SaysNothingTooEarly) {
    EXPECT_FALSE(srs::secondsLeft(0, 120, 600.0));  // nothing done yet: no rate
    EXPECT_FALSE(srs::secondsLeft(5, 120, 1.5));    // under the 2 s minimum
    EXPECT_FALSE(srs::secondsLeft(5, 120, std::nan("")));
    EXPECT_TRUE(srs::secondsLeft(5, 120, 1.5, 1.0));
}

TEST(TimeLeft, DurationsReadAsAPersonWritesThem) {
    EXPECT_EQ(srs::durationText(0.0), "0 s");
    EXPECT_EQ(srs::durationText(7.4), "7 s");
    EXPECT_EQ(srs::durationText(59.6), "1 min 00 s");
    EXPECT_EQ(srs::durationText(185.0), "3 min 05 s");
    EXPECT_EQ(srs::durationText(3599.0), "59 min 59 s");
    EXPECT_EQ(srs::durationText(2 * 3600 + 7 * 60 + 10), "2 h 07 min");
    EXPECT_EQ(srs::durationText(3600 + 59 * 60 + 40), "2 h 00 min");
    EXPECT_EQ(srs::durationText(-3.0), "0 s");
    EXPECT_EQ(srs::durationText(INFINITY), "0 s");
}

TEST(TimeLeft, TheProgressTextAddsTheEstimateOnceItMeansSomething) {
    EXPECT_EQ(srs::progressText(3, 120, 1.0), "3/120");
    EXPECT_EQ(srs::progressText(30, 120, 60.0), "30/120, 1 min 00 s, about 3 min 00 s left");
    EXPECT_EQ(srs::progressText(120, 120, 240.0), "120/120");
}
