// A generated layered scene: planes at known depths seen by a camera translated
// sideways by a baseline B give flows u = f B / Z (App. B with W = 0, ω = 0),
// plus localisation noise and a few mismatches along the epipolar line. The
// planes are slanted (a plane's 1 / Z is affine in the image coordinates), so
// the true proximity has no ties: with fronto-parallel planes the truth would be
// tied within each layer, which caps Spearman's rho even for a perfect estimate
// (at sqrt(1 - 1/k^2) = 0.943 for k = 3 equal layers). The recovered d_prox must
// order the points like the true 1 / Z.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "depth/depth_test_support.hpp"
#include "srs/depth/ordinal_depth.hpp"

namespace srs {
namespace {

struct LayeredScene {
    std::vector<FlowCorrespondence> correspondences;
    std::vector<double> trueProximity;  // 1 / Z of the point on its plane
};

LayeredScene makeLayeredScene(unsigned seed, const std::vector<double>& depths,
                              double outlierFraction) {
    const double f = 600, baseline = 0.1;  // u = 60 / Z px: 30 .. 6 px for Z = 2 .. 10
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> x(0, 639), y(0, 479);
    std::normal_distribution<float> noise(0, 0.3f);
    std::uniform_real_distribution<float> wrongFlow(1, 40);
    std::uniform_real_distribution<double> chance(0, 1);
    LayeredScene scene;
    for (double z : depths)
        for (int i = 0; i < 150; ++i) {
            const float x1 = x(rng), y1 = y(rng);
            // 1/Z falls by 15% from the left edge to the right edge of the frame.
            const double proximity = (1.0 / z) * (1.0 - 0.15 * x1 / 640.0);
            float u = static_cast<float>(f * baseline * proximity);
            if (chance(rng) < outlierFraction)
                u = wrongFlow(rng);  // a mismatch on the same row
            const float x2 = x1 - u + noise(rng), y2 = y1 + noise(rng);
            scene.correspondences.push_back(
                {x1 + noise(rng), y1, x2, y2, static_cast<int>(scene.correspondences.size())});
            scene.trueProximity.push_back(proximity);
        }
    return scene;
}

// Spearman rho of d_prox (before, after AHC) against the true proximity, for
// three seeds and three layer sets; the smallest of each is checked.
void checkDepthOrder(double outlierFraction, double minimumRho) {
    const std::vector<std::vector<double>> layerSets = {
        {2, 3.5, 6}, {2, 3, 4.5, 7}, {1.5, 2.5, 4, 6, 10}};
    for (unsigned seed = 1; seed <= 3; ++seed)
        for (const auto& depths : layerSets) {
            const LayeredScene scene = makeLayeredScene(seed, depths, outlierFraction);
            const OrdinalDepthResult r =
                estimateOrdinalDepth(scene.correspondences, cv::Size(640, 480), DepthParameters{});
            ASSERT_GT(r.kept.size(), scene.correspondences.size() * 9 / 10);
            std::vector<double> before, after, truth;
            for (std::size_t i : r.kept) {
                before.push_back(r.proximity[i]);
                after.push_back(r.proximityAfterAhc[i]);
                truth.push_back(scene.trueProximity[i]);
            }
            const double rhoBefore = test::spearmanRho(before, truth);
            const double rhoAfter = test::spearmanRho(after, truth);
            std::printf("outliers %.0f%%, seed %u, %zu layers: rho %.4f before AHC, %.4f after\n",
                        100 * outlierFraction, seed, depths.size(), rhoBefore, rhoAfter);
            EXPECT_GE(rhoBefore, minimumRho)
                << "seed " << seed << ", " << depths.size() << " layers";
            EXPECT_GE(rhoAfter, minimumRho)
                << "seed " << seed << ", " << depths.size() << " layers";
        }
}

// Localisation noise only (0.3 px per coordinate).
TEST(LayeredScene, DepthOrderWithNoise) {
    checkDepthOrder(0.0, 0.975);
}

// Plus 1% mismatches with a random flow in [1, 40] px along the epipolar line:
// each such outlier takes a random rank, so rho falls by about twice the
// outlier fraction (docs/depth.md lists 0-5%).
TEST(LayeredScene, DepthOrderWithNoiseAndOutliers) {
    checkDepthOrder(0.01, 0.95);
}

// Not a check: the figures of docs/depth.md for 2% and 5% outliers.
TEST(LayeredScene, DISABLED_OutlierTable) {
    checkDepthOrder(0.02, 0.0);
    checkDepthOrder(0.05, 0.0);
}

TEST(LayeredScene, NoiseFreeLayersAreExactlyOrdered) {
    // Without noise or outliers every point of a nearer plane has a larger d_prox.
    const LayeredScene scene = [] {
        LayeredScene s;
        const double depths[] = {2, 4, 8};
        for (double z : depths)
            for (int i = 0; i < 20; ++i) {
                const float x1 = 30.0f * i + 5, y1 = 100.0f + 50 * static_cast<float>(z);
                s.correspondences.push_back({x1, y1, x1 - static_cast<float>(60 / z), y1, i});
                s.trueProximity.push_back(1 / z);
            }
        return s;
    }();
    const OrdinalDepthResult r =
        estimateOrdinalDepth(scene.correspondences, cv::Size(640, 640), DepthParameters{});
    ASSERT_EQ(r.kept.size(), 60u);
    for (std::size_t i = 0; i < 60; ++i) {
        // u = 30, 15, 7.5 -> d_prox = 1, 0.5, 0.25 exactly (proportional to the flow).
        EXPECT_NEAR(r.proximity[i], scene.trueProximity[i] * 2, 1e-6);
        EXPECT_NEAR(r.proximityAfterAhc[i], scene.trueProximity[i] * 2, 1e-6);
    }
}

}  // namespace
}  // namespace srs
