// D_prox and D̂_prox (thesis eq 5.7): the coarse-grid normalised convolution
// against a direct full-resolution evaluation of its defining formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/depth/proximity_map.hpp"
#include "srs/error.hpp"

namespace srs {
namespace {

// N(p) = [Σ d_i g + c d_far] / [Σ g + c] pixel by pixel; D̂ = N / max N.
cv::Mat directDenseMap(const std::vector<ProximitySample>& samples, cv::Size size,
                       double sigmaFraction, double supportSigmas) {
    const double sigma = sigmaFraction * size.width;
    const double c = std::exp(-0.5 * supportSigmas * supportSigmas);
    double far = 1e9;
    for (const auto& s : samples)
        far = std::min(far, s.proximity);
    cv::Mat map(size, CV_32F);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            double num = c * far, den = c;
            for (const auto& s : samples) {
                const double r2 = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y);
                const double g = std::exp(-0.5 * r2 / (sigma * sigma));
                num += s.proximity * g;
                den += g;
            }
            map.at<float>(y, x) = static_cast<float>(num / den);
        }
    double highest = 0;
    cv::minMaxLoc(map, nullptr, &highest);
    return map / highest;
}

std::vector<ProximitySample> randomSamples(cv::Size size, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> x(0, size.width - 1.0f), y(0, size.height - 1.0f);
    std::uniform_real_distribution<double> d(0.05, 1.0);
    std::vector<ProximitySample> samples;
    for (int i = 0; i < count; ++i)
        samples.push_back({x(rng), y(rng), d(rng)});
    return samples;
}

TEST(DenseProximityMap, MatchesDirectEvaluation) {
    const cv::Size size(200, 150);
    // sigma 16 px (grid 2x coarser) and sigma 40 px (5x coarser).
    for (double fraction : {0.08, 0.2}) {
        const auto samples = randomSamples(size, 25, 5);
        const cv::Mat fast = denseProximityMap(samples, size, fraction, 3.0);
        const cv::Mat direct = directDenseMap(samples, size, fraction, 3.0);
        ASSERT_EQ(fast.type(), CV_32F);
        ASSERT_EQ(fast.size(), size);
        // The outermost pixels read the first coarse node, half a cell inside
        // the frame (cv::resize clamps): a little larger error there.
        const cv::Rect interior(1, 1, size.width - 2, size.height - 2);
        double worst = 0, worstInside = 0;
        cv::minMaxLoc(cv::abs(fast - direct), nullptr, &worst);
        cv::minMaxLoc(cv::abs(fast(interior) - direct(interior)), nullptr, &worstInside);
        EXPECT_LT(worstInside, 0.01) << "sigma fraction " << fraction;
        EXPECT_LT(worst, 0.03) << "sigma fraction " << fraction;
    }
}

TEST(DenseProximityMap, FullResolutionPathForSmallSigma) {
    const cv::Size size(120, 90);
    const auto samples = randomSamples(size, 15, 8);
    const cv::Mat fast = denseProximityMap(samples, size, 0.04, 3.0);  // sigma 4.8 px: no grid
    const cv::Mat direct = directDenseMap(samples, size, 0.04, 3.0);
    double worst = 0;
    cv::minMaxLoc(cv::abs(fast - direct), nullptr, &worst);
    EXPECT_LT(worst, 0.01);
}

TEST(DenseProximityMap, RangeOrderAndFallback) {
    const cv::Size size(320, 240);
    // A near keypoint on the left, a far one on the right.
    const std::vector<ProximitySample> samples = {{40, 120, 1.0}, {280, 120, 0.25}};
    const cv::Mat map = denseProximityMap(samples, size, 0.05, 3.0);  // sigma 16 px
    EXPECT_NEAR(map.at<float>(120, 40), 1.0, 0.01);
    EXPECT_NEAR(map.at<float>(120, 280), 0.25, 0.01);
    // Far from both (> 5 sigma): the farthest layer's value, relative to the
    // maximum (1 + 0.25 c) / (1 + c) = 0.992 at the near keypoint (c = e^-4.5).
    EXPECT_NEAR(map.at<float>(5, 160), 0.25 / 0.992, 0.005);
    // Nearer = larger along the line between them, within [0, 1].
    for (int x = 40; x < 280; x += 10)
        EXPECT_GE(map.at<float>(120, x), map.at<float>(120, x + 10) - 1e-4f);
    double low = 0, high = 0;
    cv::minMaxLoc(map, &low, &high);
    EXPECT_GE(low, 0.25 - 1e-6);
    EXPECT_LE(high, 1.0);
}

TEST(DenseProximityMap, DegenerateInputs) {
    const cv::Size size(64, 48);
    const cv::Mat none = denseProximityMap({}, size, 0.08, 3.0);
    EXPECT_EQ(cv::countNonZero(none != 1.0f), 0);  // no depth: no weighting
    const std::vector<ProximitySample> one = {{10, 10, 0.3}};
    const cv::Mat single = denseProximityMap(one, size, 0.08, 3.0);
    double low = 0, high = 0;
    cv::minMaxLoc(single, &low, &high);
    EXPECT_NEAR(low, 1.0, 1e-6);  // one layer: everything is "nearest"
    EXPECT_NEAR(high, 1.0, 1e-6);
    EXPECT_THROW((void)denseProximityMap(one, cv::Size(0, 10), 0.08, 3.0), Error);
    EXPECT_THROW((void)denseProximityMap(one, size, 0.0, 3.0), Error);
    const std::vector<ProximitySample> bad = {{10, 10, 0.0}};
    EXPECT_THROW((void)denseProximityMap(bad, size, 0.08, 3.0), Error);
}

TEST(SparseProximityMap, ValuesAtRoundedPixels) {
    const cv::Size size(50, 40);
    const std::vector<ProximitySample> samples = {
        {10.2f, 5.4f, 0.5},
        {9.8f, 4.6f, 0.25},  // both on pixel (10, 5): mean 0.375
        {30.0f, 20.0f, 1.0},
        {-3.0f, 2.0f, 0.7},  // the last lies outside: ignored
    };
    const cv::Mat map = sparseProximityMap(samples, size);
    ASSERT_EQ(map.type(), CV_32F);
    EXPECT_FLOAT_EQ(map.at<float>(5, 10), 0.375f);
    EXPECT_FLOAT_EQ(map.at<float>(20, 30), 1.0f);
    EXPECT_EQ(cv::countNonZero(map), 2);
}

}  // namespace
}  // namespace srs
