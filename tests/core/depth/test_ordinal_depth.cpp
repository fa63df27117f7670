// estimateOrdinalDepth: hand-computed Z_ord / d_prox (eq 5.4-5.6), the drop
// rules, the warnings about the pair, AHC layers and the maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/depth/ordinal_depth.hpp"
#include "srs/error.hpp"

namespace srs {
namespace {

const cv::Size kFrame(640, 480);

FlowCorrespondence moved(float x1, float y1, float u, float v = 0) {
    return {x1, y1, x1 - u, y1 - v, -1};
}

bool hasWarning(const OrdinalDepthResult& r, const std::string& text) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

TEST(OrdinalDepth, HandComputedValues) {
    // Camera moved right: points move left, u = x1 - x2 > 0 (eq 5.4).
    // f = 700: Z_ord = f / u = 70, 140, 350; nearest 70 -> normalised 1, 2, 5;
    // d_prox = 1, 0.5, 0.2 (eq 5.6).
    const std::vector<FlowCorrespondence> c = {moved(100, 50, 10), moved(200, 60, 5, 0.5f),
                                               moved(300, 70, 2)};
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    ASSERT_EQ(r.kept.size(), 3u);
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_FLOAT_EQ(r.flows[1].x, 5.0f);
    EXPECT_FLOAT_EQ(r.flows[1].y, 0.5f);
    const double depth[3] = {70, 140, 350}, normalised[3] = {1, 2, 5}, proximity[3] = {1, 0.5, 0.2};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.depth[i], depth[i], 1e-9);
        EXPECT_NEAR(r.normalisedDepth[i], normalised[i], 1e-12);
        EXPECT_NEAR(r.proximity[i], proximity[i], 1e-12);
    }
    EXPECT_NEAR(r.nearestDepth, 70, 1e-9);
    // N_clust = round(0.2 * 3) = 1: one layer, whose half-sample mode over
    // {0.2, 0.5, 1} is the mean of the closer pair, 0.35.
    EXPECT_EQ(r.clusterCount, 1);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(r.proximityAfterAhc[i], 0.35, 1e-12);
}

TEST(OrdinalDepth, RotationTermAndFocalLength) {
    // ω_y = 0.002, f = 700: ω_y f = 1.4 px; parallax u - 1.4 = 8.6, 3.6, 0.6.
    DepthParameters p;
    p.omegaY = 0.002;
    const std::vector<FlowCorrespondence> c = {moved(100, 50, 10), moved(200, 60, 5),
                                               moved(300, 70, 2)};
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, p);
    ASSERT_EQ(r.kept.size(), 3u);
    EXPECT_NEAR(r.depth[0], 700 / 8.6, 1e-9);
    EXPECT_NEAR(r.normalisedDepth[1], 8.6 / 3.6, 1e-9);
    EXPECT_NEAR(r.proximity[2], 0.6 / 8.6, 1e-9);
    // With ω_y = 0 the focal length cancels in the normalised depth.
    DepthParameters q;
    q.focalLengthPx = 3000;
    const OrdinalDepthResult s = estimateOrdinalDepth(c, kFrame, q);
    EXPECT_NEAR(s.depth[0], 300, 1e-9);
    EXPECT_NEAR(s.proximity[1], 0.5, 1e-12);
}

TEST(OrdinalDepth, CameraMovingLeftFlipsTheSign) {
    DepthParameters p;
    p.cameraMovesRight = SidewaysMotion::Left;
    const std::vector<FlowCorrespondence> c = {moved(100, 50, -10), moved(200, 60, -5)};
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, p);
    ASSERT_EQ(r.kept.size(), 2u);
    EXPECT_NEAR(r.proximity[1], 0.5, 1e-12);
    EXPECT_NEAR(r.parallax[0], 10, 1e-6);
}

TEST(OrdinalDepth, DropRules) {
    // Frame width 640, max flow 0.25 x 640 = 160 px; min flow 0.5 px; Z_max 100.
    std::vector<FlowCorrespondence> c = {
        moved(100, 100, 40),           // 0 kept, the nearest (u = 40)
        moved(110, 100, 170),          // 1 above the maximum flow
        moved(120, 100, 100, 130),     // 2 |(100,130)| = 164 > 160: above maximum
        moved(130, 100, -3),           // 3 wrong direction
        moved(140, 100, 0.3f),         // 4 no displacement
        moved(150, 100, -0.4f),        // 5 no displacement (within the tolerance)
        moved(160, 100, 0.5f),         // 6 exactly at min flow: no displacement
        moved(170, 100, 0.8f),         // 7 normalised depth 50: kept
        moved(180, 100, 0.45f),        // 8 below min flow: no displacement
        {std::nanf(""), 1, 2, 3, -1},  // 9 invalid
        moved(700, 100, 5),            // 10 outside the frame
        moved(190, 100, 39.0f),        // 11 kept
    };
    DepthParameters p;
    p.zMax = 60;
    c.push_back(moved(200, 100, 0.6f));  // 12 normalised 40 / 0.6 = 66.7 > 60: beyond Z_max
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, p);
    using S = FlowStatus;
    const std::vector<S> expected = {
        S::Kept,           S::FlowAboveMaximum,   S::FlowAboveMaximum,   S::WrongDirection,
        S::NoDisplacement, S::NoDisplacement,     S::NoDisplacement,     S::Kept,
        S::NoDisplacement, S::InvalidCoordinates, S::InvalidCoordinates, S::Kept,
        S::BeyondZMax};
    EXPECT_EQ(r.status, expected);
    EXPECT_EQ(r.kept, (std::vector<std::size_t>{0, 7, 11}));
    EXPECT_EQ(r.dropped.size(), c.size() - 3);
    EXPECT_EQ(r.dropped.front().correspondence, 1u);
    EXPECT_EQ(r.dropped.front().reason, S::FlowAboveMaximum);
    EXPECT_NEAR(r.normalisedDepth[7], 50, 1e-3);  // 40 / 0.8
    EXPECT_TRUE(std::isnan(r.proximity[3]));
    EXPECT_EQ(r.clusterLabels[3], -1);
    EXPECT_TRUE(hasWarning(r, "outside the frame"));
    EXPECT_EQ(toString(S::BeyondZMax), "depth beyond Z_max");
}

TEST(OrdinalDepth, IdenticalFramesWarn) {
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 50; ++i)
        c.push_back(moved(10.0f * i, 100, 0));
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_FALSE(r.hasDepth());
    EXPECT_TRUE(hasWarning(r, "no horizontal displacement"));
    EXPECT_TRUE(hasWarning(r, "identical frames"));
    EXPECT_TRUE(hasWarning(r, "no usable flow"));
    EXPECT_EQ(cv::countNonZero(r.denseProximity != 1.0f), 0);
    EXPECT_EQ(cv::countNonZero(r.sparseProximity), 0);
}

TEST(OrdinalDepth, SwappedFramesWarn) {
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 40; ++i)
        c.push_back(moved(100.0f + 10 * i, 100, -(5.0f + i % 7)));
    c.push_back(moved(50, 50, 8));  // one stray the right way
    DepthParameters right;          // the thesis: the camera moved right
    right.cameraMovesRight = SidewaysMotion::Right;
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, right);
    EXPECT_TRUE(hasWarning(r, "most flows point the other way"));
    EXPECT_EQ(r.kept.size(), 1u);
    EXPECT_EQ(r.motion, SidewaysMotion::Right);
    // The same pair with the motion declared the other way is fine.
    DepthParameters left;
    left.cameraMovesRight = SidewaysMotion::Left;
    const OrdinalDepthResult fixed = estimateOrdinalDepth(c, kFrame, left);
    EXPECT_FALSE(hasWarning(fixed, "other way"));
    EXPECT_EQ(fixed.kept.size(), 40u);
    // auto (the default): 40 of the 41 moving flows point left, so the camera moved left,
    // and the depths are those of the declared left motion
    const OrdinalDepthResult automatic = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_EQ(automatic.motion, SidewaysMotion::Left);
    EXPECT_TRUE(hasWarning(automatic, "frames in the other order"));
    EXPECT_EQ(automatic.kept, fixed.kept);
    for (const std::size_t i : fixed.kept)
        EXPECT_EQ(automatic.proximityAfterAhc[i], fixed.proximityAfterAhc[i]);
}

TEST(OrdinalDepth, AutoDirectionWithoutAMajorityGivesNoDepth) {
    // 20 flows each way: neither reaches depth.direction_agreement (60 %)
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 20; ++i) {
        c.push_back(moved(100.0f + 10 * i, 100, 6.0f + i % 5));
        c.push_back(moved(100.0f + 10 * i, 200, -(6.0f + i % 5)));
    }
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_EQ(r.motion, SidewaysMotion::Auto);
    EXPECT_FALSE(r.hasDepth());
    EXPECT_TRUE(hasWarning(r, "sideways direction cannot be told"));
    EXPECT_TRUE(hasWarning(r, "20 point right, 20 left"));
    // 27 of 40 right (67.5 %) is a majority: right
    std::vector<FlowCorrespondence> d;
    for (int i = 0; i < 40; ++i)
        d.push_back(moved(100.0f + 10 * i, 100, (i < 27 ? 1.0f : -1.0f) * (6.0f + i % 5)));
    const OrdinalDepthResult m = estimateOrdinalDepth(d, kFrame, DepthParameters{});
    EXPECT_EQ(m.motion, SidewaysMotion::Right);
    EXPECT_EQ(m.kept.size(), 27u);
}

TEST(OrdinalDepth, VerticalMotionGivesNoDepth) {
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 30; ++i)
        c.push_back(moved(20.0f * i, 200, 1.0f + 0.1f * (i % 5), 12));
    // auto (the default): not a sideways pair, so no order at all
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_TRUE(hasWarning(r, "vertical motion dominates"));
    EXPECT_TRUE(hasWarning(r, "not a sideways pair: no depth"));
    EXPECT_TRUE(r.verticalMotion);
    EXPECT_EQ(r.motion, SidewaysMotion::Auto);
    EXPECT_FALSE(r.hasDepth());
    // the thesis's fixed direction still takes the depth from the horizontal flow
    DepthParameters thesis;
    thesis.cameraMovesRight = SidewaysMotion::Right;
    const OrdinalDepthResult t = estimateOrdinalDepth(c, kFrame, thesis);
    EXPECT_TRUE(hasWarning(t, "the ordinal depth uses the horizontal flow only"));
    EXPECT_FALSE(t.verticalMotion);
    EXPECT_TRUE(t.hasDepth());
    // Mostly horizontal motion: no such warning.
    std::vector<FlowCorrespondence> h;
    for (int i = 0; i < 30; ++i)
        h.push_back(moved(20.0f * i, 200, 5.0f + i % 5, 0.3f));
    EXPECT_FALSE(hasWarning(estimateOrdinalDepth(h, kFrame, DepthParameters{}), "vertical"));
}

TEST(OrdinalDepth, ManyTooLongFlowsWarn) {
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 10; ++i)
        c.push_back(moved(300.0f + i, 100, 200));
    for (int i = 0; i < 10; ++i)
        c.push_back(moved(300.0f + i, 200, 20));
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_TRUE(hasWarning(r, "longer than the expected maximum"));
    EXPECT_EQ(r.kept.size(), 10u);
}

TEST(OrdinalDepth, EmptyInputAndBadArguments) {
    const OrdinalDepthResult r = estimateOrdinalDepth({}, kFrame, DepthParameters{});
    EXPECT_FALSE(r.hasDepth());
    EXPECT_TRUE(hasWarning(r, "no correspondences"));
    EXPECT_EQ(r.denseProximity.size(), kFrame);
    const std::vector<FlowCorrespondence> c = {moved(10, 10, 3)};
    EXPECT_THROW((void)estimateOrdinalDepth(c, cv::Size(0, 480), DepthParameters{}), Error);
    DepthParameters p;
    p.zMax = 0.5;
    try {
        (void)estimateOrdinalDepth(c, kFrame, p);
        FAIL() << "z_max 0.5 accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("depth.z_max"), std::string::npos);
    }
    p = DepthParameters{};
    p.clusterFraction = 0;
    EXPECT_THROW((void)estimateOrdinalDepth(c, kFrame, p), Error);
    p = DepthParameters{};
    p.focalLengthPx = std::nan("");
    EXPECT_THROW((void)estimateOrdinalDepth(c, kFrame, p), Error);
}

TEST(OrdinalDepth, AhcLayersAndMaps) {
    // Two groups of flows: 10 near (u about 30) on the left half, 10 far (u
    // about 6) on the right. N_clust = round(0.1 * 20) = 2: one layer each.
    DepthParameters p;
    p.clusterFraction = 0.1;
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 10; ++i)
        c.push_back(moved(50.0f + 15 * i, 100.0f + 10 * i, 30.0f + 0.1f * i));
    for (int i = 0; i < 10; ++i)
        c.push_back(moved(450.0f + 15 * i, 300.0f + 10 * i, 6.0f + 0.1f * i));
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, p);
    ASSERT_EQ(r.clusterCount, 2);
    EXPECT_EQ(r.clusterSizes, (std::vector<int>{10, 10}));
    for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(r.clusterLabels[i], 1);  // the nearer layer has the larger label
        EXPECT_EQ(r.clusterLabels[10 + i], 0);
        EXPECT_EQ(r.proximityAfterAhc[i], r.clusterValues[1]);
        EXPECT_EQ(r.proximityAfterAhc[10 + i], r.clusterValues[0]);
    }
    EXPECT_GT(r.clusterValues[1], r.clusterValues[0]);
    // Each layer's value lies inside the layer.
    EXPECT_GE(r.clusterValues[0], r.proximity[10]);
    EXPECT_LE(r.clusterValues[0], r.proximity[19]);
    // Sparse map: the adjusted d_prox at each keypoint pixel, 0 elsewhere.
    EXPECT_EQ(cv::countNonZero(r.sparseProximity), 20);
    EXPECT_FLOAT_EQ(r.sparseProximity.at<float>(100, 50), static_cast<float>(r.clusterValues[1]));
    // Dense map: in [0, 1], 1 at the near layer, the far layer's ratio there.
    double low = 0, high = 0;
    cv::minMaxLoc(r.denseProximity, &low, &high);
    EXPECT_GE(low, 0.0);
    EXPECT_LE(high, 1.0);
    EXPECT_NEAR(r.denseProximity.at<float>(150, 110), 1.0, 0.02);
    EXPECT_NEAR(r.denseProximity.at<float>(350, 520), r.clusterValues[0] / r.clusterValues[1],
                0.02);
    EXPECT_GT(r.denseProximity.at<float>(150, 110), r.denseProximity.at<float>(350, 520));
}

TEST(OrdinalDepth, MapsFromRawProximityOnRequest) {
    DepthParameters p;
    p.proximityMapsAfterAhc = false;
    const std::vector<FlowCorrespondence> c = {moved(100, 50, 10), moved(200, 60, 5),
                                               moved(300, 70, 2)};
    const OrdinalDepthResult r = estimateOrdinalDepth(c, kFrame, p);
    EXPECT_FLOAT_EQ(r.sparseProximity.at<float>(60, 200), 0.5f);  // raw d_prox, not 0.35
    EXPECT_GT(r.denseProximity.at<float>(50, 100), r.denseProximity.at<float>(70, 300));
    // After AHC the three share one layer (0.35): a flat map of 1.
    const OrdinalDepthResult adjusted = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    EXPECT_FLOAT_EQ(adjusted.sparseProximity.at<float>(60, 200), 0.35f);
    EXPECT_EQ(cv::countNonZero(adjusted.denseProximity != 1.0f), 0);
}

TEST(OrdinalDepth, DeterministicAcrossThreadCounts) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> x(0, 639), y(0, 479), u(1, 60);
    std::vector<FlowCorrespondence> c;
    for (int i = 0; i < 2000; ++i) {
        const float flow = u(rng), row = y(rng), column = x(rng);  // GCC's argument order
        c.push_back(moved(column, row, flow));
    }
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const OrdinalDepthResult one = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    cv::setNumThreads(std::max(2, threads));
    const OrdinalDepthResult many = estimateOrdinalDepth(c, kFrame, DepthParameters{});
    cv::setNumThreads(threads);
    EXPECT_EQ(one.proximityAfterAhc, many.proximityAfterAhc);
    EXPECT_EQ(one.clusterLabels, many.clusterLabels);
    EXPECT_EQ(cv::norm(one.denseProximity, many.denseProximity, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(one.sparseProximity, many.sparseProximity, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace srs
