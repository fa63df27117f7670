// RANSAC fundamental-matrix verification on a synthetic two-view scene with
// known geometry and planted outliers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "srs/error.hpp"
#include "srs/features/epipolar_verification.hpp"

namespace srs {
namespace {

struct TwoViews {
    std::vector<cv::Point2f> p1, p2;
    std::vector<int> isInlier;
    cv::Matx33d trueF;
};

// Points in front of two cameras K[I|0] and K[R|t], projected with 0.3 px
// noise; a fraction of pairs get a random point in frame 2 instead.
TwoViews makeTwoViews(int count, double outlierFraction, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(-3, 3), uy(-2, 2), uz(4, 12), u01(0, 1);
    std::uniform_real_distribution<double> imgX(0, 640), imgY(0, 480);
    std::normal_distribution<double> noise(0, 0.3);
    const cv::Matx33d k(500, 0, 320, 0, 500, 240, 0, 0, 1);
    const double a = 3.0 * CV_PI / 180;
    const cv::Matx33d r(std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a));
    const cv::Vec3d t(0.6, 0.05, 0.1);
    const cv::Matx33d tx(0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0);
    TwoViews v;
    v.trueF = k.inv().t() * tx * r * k.inv();
    for (int i = 0; i < count; ++i) {
        // one draw per statement, in GCC's (right-to-left) argument order: the same
        // points from every compiler
        const double z = uz(rng), y = uy(rng);
        const cv::Vec3d x(ux(rng), y, z);
        const cv::Vec3d a1 = k * x;
        const cv::Vec3d a2 = k * (r * x + t);
        const double n1y = noise(rng);
        v.p1.emplace_back(a1[0] / a1[2] + noise(rng), a1[1] / a1[2] + n1y);
        if (u01(rng) < outlierFraction) {
            const double outlierY = imgY(rng);
            v.p2.emplace_back(imgX(rng), outlierY);
            v.isInlier.push_back(0);
        } else {
            const double n2y = noise(rng);
            v.p2.emplace_back(a2[0] / a2[2] + noise(rng), a2[1] / a2[2] + n2y);
            v.isInlier.push_back(1);
        }
    }
    return v;
}

TEST(EpipolarVerification, SampsonDistanceOfAKnownPair) {
    // F of a pure horizontal translation: epipolar lines are the rows, y2 = y1.
    const cv::Matx33d f(0, 0, 0, 0, 0, -1, 0, 1, 0);
    // x2ᵀ F x1 = y1 - y2 = 2; Fx1 = (0, -1, y1), Fᵀx2 = (0, 1, -y2): denominator 2.
    EXPECT_DOUBLE_EQ(sampsonDistanceSquared(f, {10, 5}, {30, 3}), 4.0 / 2.0);
    EXPECT_DOUBLE_EQ(sampsonDistanceSquared(f, {10, 5}, {30, 5}), 0.0);
}

TEST(EpipolarVerification, RecoversInliersAndTheGeometry) {
    const TwoViews v = makeTwoViews(200, 0.3, 5);
    FeatureParameters p;
    p.ransacTolerance = 0.0005;  // about 3 px here: tight enough to judge precision
    const EpipolarResult r = verifyEpipolar(v.p1, v.p2, p, 11);
    ASSERT_TRUE(r.ransacRan);
    int truePositive = 0, falsePositive = 0, inliers = 0;
    for (std::size_t i = 0; i < v.p1.size(); ++i) {
        inliers += v.isInlier[i];
        truePositive += r.inliers[i] && v.isInlier[i];
        falsePositive += r.inliers[i] && !v.isInlier[i];
    }
    EXPECT_GE(truePositive, 0.95 * inliers);
    // A random point lies within 3 px of its epipolar line with probability ~1%.
    EXPECT_LE(falsePositive, 0.05 * (200 - inliers) + 2);
    EXPECT_EQ(r.inlierCount, truePositive + falsePositive);
    // The estimated F puts the true inliers within a pixel or two of their lines.
    double worst = 0;
    for (std::size_t i = 0; i < v.p1.size(); ++i) {
        if (v.isInlier[i]) {
            worst =
                std::max(worst, std::sqrt(sampsonDistanceSquared(r.fundamental, v.p1[i], v.p2[i])));
        }
    }
    EXPECT_LT(worst, 2.5);
    EXPECT_NEAR(cv::norm(r.fundamental), 1.0, 1e-9);
}

TEST(EpipolarVerification, DefaultToleranceKeepsTheInliers) {
    const TwoViews v = makeTwoViews(150, 0.2, 8);
    const EpipolarResult r = verifyEpipolar(v.p1, v.p2, FeatureParameters{}, 1);
    ASSERT_TRUE(r.ransacRan);
    int truePositive = 0, inliers = 0;
    for (std::size_t i = 0; i < v.p1.size(); ++i) {
        inliers += v.isInlier[i];
        truePositive += r.inliers[i] && v.isInlier[i];
    }
    EXPECT_GE(truePositive, 0.97 * inliers);
    EXPECT_EQ(r.inliersPerRun.size(), 5U);  // ransac_runs
}

TEST(EpipolarVerification, DeterministicPerSeedAndThreadSafe) {
    const TwoViews v = makeTwoViews(120, 0.4, 3);
    const FeatureParameters p;
    const EpipolarResult a = verifyEpipolar(v.p1, v.p2, p, 42);
    std::vector<EpipolarResult> parallel(4);
    {
        std::vector<std::jthread> threads;
        for (auto& slot : parallel) {
            threads.emplace_back([&] { slot = verifyEpipolar(v.p1, v.p2, p, 42); });
        }
    }
    for (const auto& b : parallel) {
        EXPECT_EQ(a.inliers, b.inliers);
        EXPECT_EQ(cv::norm(a.fundamental, b.fundamental, cv::NORM_INF), 0.0);
        EXPECT_EQ(a.trialsPerRun, b.trialsPerRun);
    }
    // Different seeds draw different samples (the trial counts or runs differ).
    bool anyDifferent = false;
    for (std::uint64_t seed = 1; seed < 6 && !anyDifferent; ++seed) {
        const EpipolarResult c = verifyEpipolar(v.p1, v.p2, p, seed);
        anyDifferent = c.inliersPerRun != a.inliersPerRun || c.trialsPerRun != a.trialsPerRun;
    }
    EXPECT_TRUE(anyDifferent);
}

TEST(EpipolarVerification, BelowTheMinimumSkips) {
    const TwoViews v = makeTwoViews(19, 0.0, 2);
    FeatureParameters p;  // ransac_min_points = 20
    EpipolarResult r = verifyEpipolar(v.p1, v.p2, p, 1);
    EXPECT_FALSE(r.ransacRan);
    EXPECT_FALSE(r.skippedReason.empty());
    EXPECT_EQ(r.inlierCount, 0);
    EXPECT_EQ(r.inliers, std::vector<unsigned char>(19, 0));
    p.ransacBelowMinimum = FeatureParameters::BelowMinimum::Keep;
    r = verifyEpipolar(v.p1, v.p2, p, 1);
    EXPECT_FALSE(r.ransacRan);
    EXPECT_EQ(r.inliers, std::vector<unsigned char>(19, 1));
    EXPECT_TRUE(verifyEpipolar({}, {}, p, 1).inliers.empty());
}

// The kept-mask form (a similarity vote's matches): the same verification as the plain
// call on the kept pairs alone, in their order, with 0 for every pair left out.
TEST(EpipolarVerification, OnlyTheKeptPairsAreVerified) {
    const TwoViews v = makeTwoViews(200, 0.3, 11);
    const FeatureParameters p;
    std::vector<unsigned char> kept(v.p1.size());
    std::vector<cv::Point2f> k1, k2;
    for (std::size_t i = 0; i < kept.size(); ++i) {
        kept[i] = i % 3 != 0 ? 1 : 0;
        if (kept[i]) {
            k1.push_back(v.p1[i]);
            k2.push_back(v.p2[i]);
        }
    }
    const EpipolarResult masked = verifyEpipolar(v.p1, v.p2, kept, p, 5);
    const EpipolarResult subset = verifyEpipolar(k1, k2, p, 5);
    ASSERT_EQ(masked.inliers.size(), v.p1.size());
    EXPECT_EQ(masked.inlierCount, subset.inlierCount);
    EXPECT_GT(masked.inlierCount, 0);
    for (std::size_t i = 0, j = 0; i < kept.size(); ++i)
        EXPECT_EQ(masked.inliers[i], kept[i] ? subset.inliers[j++] : 0) << i;
    // every pair kept: the plain call, bit for bit
    const std::vector<unsigned char> all(v.p1.size(), 1);
    EXPECT_EQ(verifyEpipolar(v.p1, v.p2, all, p, 5).inliers,
              verifyEpipolar(v.p1, v.p2, p, 5).inliers);
    EXPECT_THROW((void)verifyEpipolar(v.p1, v.p2, std::vector<unsigned char>(3, 1), p, 5), Error);
}

TEST(EpipolarVerification, BadInput) {
    const FeatureParameters p;
    EXPECT_THROW((void)verifyEpipolar({{1, 2}}, {}, p, 1), Error);
    std::vector<cv::Point2f> a(30, {1, 1}), b(30, {2, 2});
    a[3].x = std::numeric_limits<float>::infinity();
    EXPECT_THROW((void)verifyEpipolar(a, b, p, 1), Error);
    a[3].x = 1;
    const EpipolarResult r = verifyEpipolar(a, b, p, 1);  // all points coincide
    EXPECT_FALSE(r.ransacRan);
}

}  // namespace
}  // namespace srs
