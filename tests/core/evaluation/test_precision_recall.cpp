// Precision-recall and average precision on a hand-computed example.
#include <gtest/gtest.h>

#include "srs/evaluation/precision_recall.hpp"

TEST(PrecisionRecall, HandComputedAveragePrecision) {
    // scores 0.9 TP, 0.8 negative (FP), 0.7 TP, 0.6 positive with the wrong candidate (FP);
    // 3 positives. P/R after each: 1/(1/3), 1/2 (1/3), 2/3 (2/3), 1/2 (2/3).
    // AP = 1/3·1 + 1/3·2/3 = 5/9; recall at 100 % precision = 1/3.
    const auto c = srs::precisionRecall(
        {{0.6, true, false}, {0.9, true, true}, {0.7, true, true}, {0.8, false, false}});
    ASSERT_EQ(c.points.size(), 4u);
    EXPECT_NEAR(c.averagePrecision, 5.0 / 9.0, 1e-12);
    EXPECT_NEAR(c.recallAt100Precision, 1.0 / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.points[2].precision, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(c.points[2].recall, 2.0 / 3.0);
}

TEST(PrecisionRecall, TiedScoresAreAcceptedTogether) {
    // a TP and an FP with the same score enter together: P = 1/2 at R = 1
    const auto c = srs::precisionRecall({{0.5, true, true}, {0.5, false, false}});
    ASSERT_EQ(c.points.size(), 1u);
    EXPECT_DOUBLE_EQ(c.averagePrecision, 0.5);
    EXPECT_DOUBLE_EQ(c.recallAt100Precision, 0.0);
}

TEST(PrecisionRecall, PerfectRankingAndNoPositives) {
    const auto perfect =
        srs::precisionRecall({{0.9, true, true}, {0.8, true, true}, {0.1, false, false}});
    EXPECT_DOUBLE_EQ(perfect.averagePrecision, 1.0);
    EXPECT_DOUBLE_EQ(perfect.recallAt100Precision, 1.0);
    EXPECT_DOUBLE_EQ(srs::precisionRecall({{0.3, false, false}}).averagePrecision, 0.0);
}
