// The "mode" of an AHC layer of continuous d_prox values: the half-sample mode.
// Expected values are worked by hand from the definition in half_sample_mode.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "srs/depth/half_sample_mode.hpp"
#include "srs/error.hpp"

namespace srs {
namespace {

double hsm(std::vector<double> v) {
    return halfSampleMode(v);
}

TEST(HalfSampleMode, SmallSamples) {
    EXPECT_EQ(hsm({5}), 5);
    EXPECT_EQ(hsm({3, 1}), 2);       // mean of two
    EXPECT_EQ(hsm({4, 1, 2}), 1.5);  // 1 and 2 are the closer pair
    EXPECT_EQ(hsm({1, 4, 3}), 3.5);  // 3 and 4 are the closer pair
    EXPECT_EQ(hsm({3, 2, 1}), 2);    // equal gaps: the middle value
}

TEST(HalfSampleMode, DensestHalfWins) {
    // n = 5, windows of 3: [10,20,21] range 11, [20,21,23] range 3, [21,23,90]
    // range 69 -> {20, 21, 23} -> the closer pair 20, 21 -> 20.5.
    EXPECT_EQ(hsm({90, 21, 10, 23, 20}), 20.5);
    // A value held by at least half the sample is returned exactly.
    EXPECT_EQ(hsm({8, 3, 7, 3, 3}), 3);
    EXPECT_EQ(hsm({0.25, 0.25, 0.25, 0.9, 0.1, 0.25}), 0.25);
}

TEST(HalfSampleMode, IsNotTheMostFrequentValue) {
    // {0,0,0,5,6,7,8}: windows of 4 have ranges 5, 6, 7, 3 -> {5,6,7,8}; windows
    // of 2 all have range 1, the one centred nearest the median 6.5 is {6,7}.
    EXPECT_EQ(hsm({0, 0, 0, 5, 6, 7, 8}), 6.5);
    // Symmetric tie: {1,2,3,4} -> {2,3} (centre 2.5 = median) -> 2.5.
    EXPECT_EQ(hsm({4, 3, 2, 1}), 2.5);
}

TEST(HalfSampleMode, OrderInvariantAndInsideTheRange) {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        std::vector<double> v(1 + rng() % 50);
        for (double& x : v)
            x = noise(rng);
        const double mode = hsm(v);
        std::shuffle(v.begin(), v.end(), rng);
        EXPECT_EQ(hsm(v), mode);
        EXPECT_GE(mode, *std::min_element(v.begin(), v.end()));
        EXPECT_LE(mode, *std::max_element(v.begin(), v.end()));
    }
}

TEST(HalfSampleMode, FindsTheDenseClusterDespiteOutliers) {
    // 60 values near 0.5 (sd 0.01), 40 spread over [0, 1]: the mode is near 0.5
    // while the mean is pulled away.
    std::mt19937 rng(11);
    std::normal_distribution<double> dense(0.5, 0.01);
    std::uniform_real_distribution<double> spread(0.0, 1.0);
    std::vector<double> v;
    for (int i = 0; i < 60; ++i)
        v.push_back(dense(rng));
    for (int i = 0; i < 40; ++i)
        v.push_back(spread(rng) < 0.5 ? 0.05 : 0.95);
    EXPECT_NEAR(hsm(v), 0.5, 0.02);
}

TEST(HalfSampleMode, RejectsBadInput) {
    EXPECT_THROW(hsm({}), Error);
    EXPECT_THROW(hsm({1, std::nan(""), 2}), Error);
    EXPECT_THROW(hsm({1, INFINITY}), Error);
}

}  // namespace
}  // namespace srs
