// The rule that judges a run and eq 7.1, 7.2, by hand: shared by srs evaluate and
// the studio's stepper.
#include <gtest/gtest.h>

#include <cmath>

#include "srs/evaluation/recognition_rates.hpp"

TEST(RecognitionRates, ARunIsJudgedByTheThesissRule) {
    const std::vector<std::string> refs{"Art"}, places{"gallery"};
    // a positive: accepted with an expected place, or an expected reference
    EXPECT_TRUE(srs::runIsCorrect(true, true, "Art-2", "gallery", refs, places));
    EXPECT_TRUE(srs::runIsCorrect(true, true, "Art", "renamed", refs, places));
    EXPECT_FALSE(srs::runIsCorrect(true, true, "Books", "library", refs, places));
    EXPECT_FALSE(srs::runIsCorrect(true, false, "", "", refs, places));  // rejected
    // a negative: rejected, whatever the candidate
    EXPECT_TRUE(srs::runIsCorrect(false, false, "", "", {}, {}));
    EXPECT_FALSE(srs::runIsCorrect(false, true, "Art", "gallery", {}, {}));
}

TEST(RecognitionRates, Equations71And72ByHand) {
    // 3 positives and 2 negatives, 4 runs each: 9 of 12 positive runs and 6 of 8
    // negative runs correct. P_acc = 75 %, P_rej = 75 %, P_overall = 15 / 20 = 75 %.
    auto r = srs::recognitionRates(9, 3, 6, 2, 4);
    EXPECT_DOUBLE_EQ(r.pAcc, 75.0);
    EXPECT_DOUBLE_EQ(r.pRej, 75.0);
    EXPECT_DOUBLE_EQ(r.pOverall, 75.0);
    // 2 of 4 positive runs, 8 of 8 negative runs (2 runs): 50, 100, 10 / 12
    r = srs::recognitionRates(2, 2, 8, 4, 2);
    EXPECT_DOUBLE_EQ(r.pAcc, 50.0);
    EXPECT_DOUBLE_EQ(r.pRej, 100.0);
    EXPECT_NEAR(r.pOverall, 100.0 * 10 / 12, 1e-12);
    // no negatives: P_rej is undefined, P_overall is P_acc
    r = srs::recognitionRates(3, 1, 0, 0, 5);
    EXPECT_DOUBLE_EQ(r.pAcc, 60.0);
    EXPECT_TRUE(std::isnan(r.pRej));
    EXPECT_DOUBLE_EQ(r.pOverall, 60.0);
    EXPECT_TRUE(std::isnan(srs::recognitionRates(0, 0, 0, 0, 1).pOverall));
}
