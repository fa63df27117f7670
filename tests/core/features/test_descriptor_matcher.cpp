// The thesis matcher (sec 5.1.3) against a brute-force reference and hand cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "srs/error.hpp"
#include "srs/features/descriptor_matcher.hpp"

namespace srs {
namespace {

cv::Mat randomUnitRows(int rows, int dims, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> normal(0.0F, 1.0F);
    cv::Mat m(rows, dims, CV_32F);
    for (int i = 0; i < rows; ++i) {
        for (int k = 0; k < dims; ++k)
            m.at<float>(i, k) = normal(rng);
        m.row(i) /= cv::norm(m.row(i));
    }
    return m;
}

void expectEqualResults(const MatchResult& a, const MatchResult& b) {
    ASSERT_EQ(a.mutualBest, b.mutualBest);
    ASSERT_EQ(a.matches.size(), b.matches.size());
    for (std::size_t k = 0; k < a.matches.size(); ++k) {
        EXPECT_EQ(a.matches[k].index1, b.matches[k].index1);
        EXPECT_EQ(a.matches[k].index2, b.matches[k].index2);
        EXPECT_EQ(a.matches[k].theta1, b.matches[k].theta1);  // bitwise
        EXPECT_EQ(a.matches[k].theta2, b.matches[k].theta2);
    }
}

TEST(DescriptorMatcher, HandComputedAngles) {
    // Unit vectors in 2-D at known angles: row 0 at 0 rad; columns at 0.1 and 0.5 rad.
    cv::Mat d1 = (cv::Mat_<float>(2, 2) << 1, 0, std::cos(1.2F), std::sin(1.2F));
    cv::Mat d2 =
        (cv::Mat_<float>(2, 2) << std::cos(0.1F), std::sin(0.1F), std::cos(0.5F), std::sin(0.5F));
    // Row 0: best column 0 (θ 0.1), second 0.5, ratio 0.2. Row 1 (1.2 rad): best
    // column 1 (θ 0.7), but column 1's best row is 0 (θ 0.5): not mutual.
    const MatchResult r = matchDescriptors(d1, d2, 0.83);
    ASSERT_EQ(r.matches.size(), 1U);
    EXPECT_EQ(r.matches[0].index1, 0);
    EXPECT_EQ(r.matches[0].index2, 0);
    EXPECT_NEAR(r.matches[0].theta1, 0.1, 1e-6);
    EXPECT_NEAR(r.matches[0].theta2, 0.5, 1e-6);
    EXPECT_EQ(r.mutualBest, 1);
    // A ratio threshold below 0.2 rejects it.
    EXPECT_TRUE(matchDescriptors(d1, d2, 0.19).matches.empty());
    EXPECT_EQ(matchDescriptors(d1, d2, 0.21).matches.size(), 1U);
}

TEST(DescriptorMatcher, EqualsBruteForceOnRandomDescriptors) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        // 300 to 303 rows: row blocks of 128 end with 44 to 47 rows, so every
        // remainder of the dot-product kernel's groups of four rows is met;
        // 250 columns end with a partial panel of 16.
        const cv::Mat d1 = randomUnitRows(299 + static_cast<int>(seed), 64, seed);
        cv::Mat d2 = randomUnitRows(250, 64, seed + 100);
        // Plant 100 noisy copies of rows of d1 so that there are real matches.
        std::mt19937_64 rng(seed);
        std::normal_distribution<float> noise(0.0F, 0.05F);
        for (int j = 0; j < 100; ++j) {
            for (int k = 0; k < 64; ++k)
                d2.at<float>(j, k) = d1.at<float>(j * 3, k) + noise(rng);
            d2.row(j) /= cv::norm(d2.row(j));
        }
        for (const double ratio : {0.6, 0.83, 0.95}) {
            const MatchResult fast = matchDescriptors(d1, d2, ratio);
            const MatchResult slow = matchDescriptorsBruteForce(d1, d2, ratio);
            expectEqualResults(fast, slow);
            if (ratio == 0.83) {
                EXPECT_GE(fast.matches.size(), 90U);  // the planted pairs
            }
        }
    }
}

TEST(DescriptorMatcher, EqualsBruteForceForAnyDescriptorWidth) {
    // The float dot products run over any width, one element at a time.
    for (const int dims : {1, 3, 37, 128}) {
        const cv::Mat d1 = randomUnitRows(45, dims, 31);
        const cv::Mat d2 = randomUnitRows(33, dims, 32);
        for (const double ratio : {0.83, 1.0}) {
            expectEqualResults(matchDescriptors(d1, d2, ratio),
                               matchDescriptorsBruteForce(d1, d2, ratio));
        }
    }
}

TEST(DescriptorMatcher, EqualsBruteForceWithTiesAndNearTies) {
    // Duplicated rows and quantised values make exact ties and ties within
    // float rounding, the cases where a GEMM alone would decide differently.
    cv::Mat d1 = randomUnitRows(120, 64, 9);
    cv::Mat d2 = randomUnitRows(130, 64, 10);
    for (cv::Mat* m : {&d1, &d2}) {
        for (int i = 0; i < m->rows; ++i)
            for (int k = 0; k < 64; ++k)
                m->at<float>(i, k) = std::round(m->at<float>(i, k) * 8.0F) / 8.0F;
    }
    d1.row(5).copyTo(d2.row(7));
    d1.row(5).copyTo(d2.row(8));  // row 5: two equal bests -> θ1 = θ2, rejected
    d1.row(6).copyTo(d2.row(9));
    d1.row(6).copyTo(d1.row(11));  // column 9: two equal rows -> smaller index wins
    for (int j = 20; j < 60; ++j) {
        d1.row(j).copyTo(d2.row(j));
        d2.at<float>(j, j % 64) += 1e-7F;  // within float rounding of the copy
    }
    for (const double ratio : {0.5, 0.83, 1.0}) {
        expectEqualResults(matchDescriptors(d1, d2, ratio),
                           matchDescriptorsBruteForce(d1, d2, ratio));
    }
    const MatchResult r = matchDescriptorsBruteForce(d1, d2, 0.83);
    for (const auto& m : r.matches) {
        EXPECT_NE(m.index1, 5);
        if (m.index2 == 9) {
            EXPECT_EQ(m.index1, 6);
        }
    }
}

TEST(DescriptorMatcher, OneToOne) {
    const cv::Mat d1 = randomUnitRows(200, 64, 3);
    const cv::Mat d2 = randomUnitRows(180, 64, 4);
    const MatchResult r = matchDescriptors(d1, d2, 1.0);
    std::vector<int> used(180, 0);
    for (const auto& m : r.matches) {
        EXPECT_EQ(used[m.index2]++, 0);
        EXPECT_LT(m.theta1, m.theta2);
    }
}

TEST(DescriptorMatcher, DegenerateInputs) {
    const cv::Mat d = randomUnitRows(5, 64, 1);
    EXPECT_TRUE(matchDescriptors(cv::Mat(), d, 0.83).matches.empty());
    EXPECT_TRUE(matchDescriptors(d, cv::Mat(0, 64, CV_32F), 0.83).matches.empty());
    EXPECT_TRUE(matchDescriptors(d, d.row(0).clone(), 0.83).matches.empty());  // no second best
    EXPECT_THROW((void)matchDescriptors(d, randomUnitRows(5, 32, 2), 0.83), Error);
    cv::Mat bad = d.clone();
    bad.at<float>(0, 0) = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW((void)matchDescriptors(bad, d, 0.83), Error);
    cv::Mat wrongType;
    d.convertTo(wrongType, CV_64F);
    EXPECT_THROW((void)matchDescriptors(wrongType, d, 0.83), Error);
}

}  // namespace
}  // namespace srs
