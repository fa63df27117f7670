// HSV channel keypoints (thesis sec 5.1.1).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "features/synthetic_images.hpp"
#include "srs/error.hpp"
#include "srs/features/channel_keypoints.hpp"

namespace srs {
namespace {

// A colour image whose hue, saturation and value all carry texture.
cv::Mat colourTexture(int w, int h) {
    cv::Mat planes[3] = {test::texturedImage(w, h, 1), test::texturedImage(w, h, 2),
                         test::texturedImage(w, h, 3)};
    cv::Mat bgr;
    cv::merge(planes, 3, bgr);
    return bgr;
}

FeatureParameters parameters() {
    FeatureParameters p;
    p.surfHessianThreshold = 100;
    return p;
}

TEST(ChannelKeypoints, ColourImageGivesThreeChannels) {
    const ChannelKeypoints k = detectChannelKeypoints(colourTexture(200, 200), false, parameters());
    EXPECT_FALSE(k.greyscale);
    for (const Channel c : {Channel::H, Channel::S, Channel::V}) {
        EXPECT_TRUE(k.computed[static_cast<int>(c)]);
        EXPECT_GT(k[c].keypoints.size(), 10U) << channelName(c);
        EXPECT_EQ(k[c].descriptors.rows, static_cast<int>(k[c].keypoints.size()));
    }
    EXPECT_EQ(k.totalKeypoints(),
              static_cast<int>(k[Channel::H].keypoints.size() + k[Channel::S].keypoints.size() +
                               k[Channel::V].keypoints.size()));
}

TEST(ChannelKeypoints, GreyscaleGivesOnlyValue) {
    const cv::Mat grey = test::texturedImage(200, 200, 4);
    cv::Mat bgr;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    for (const auto& [image, flag] : {std::pair{grey, false}, std::pair{bgr, true}}) {
        const ChannelKeypoints k = detectChannelKeypoints(image, flag, parameters());
        EXPECT_TRUE(k.greyscale);
        EXPECT_FALSE(k.computed[0]);
        EXPECT_FALSE(k.computed[1]);
        EXPECT_TRUE(k.computed[2]);
        EXPECT_TRUE(k[Channel::H].keypoints.empty());
        EXPECT_TRUE(k[Channel::S].keypoints.empty());
        EXPECT_EQ(k[Channel::H].descriptors.cols, 64);
        // V of a grey frame is the grey level: the same keypoints as SURF on it.
        EXPECT_EQ(k[Channel::V].keypoints.size(),
                  detectAndDescribe(grey, parameters()).keypoints.size());
    }
}

TEST(ChannelKeypoints, ChannelSelectionIsRespected) {
    const ChannelKeypoints k = detectChannelKeypoints(colourTexture(160, 160), false, parameters(),
                                                      {}, {false, true, false});
    EXPECT_FALSE(k.computed[0]);
    EXPECT_TRUE(k.computed[1]);
    EXPECT_FALSE(k.computed[2]);
    EXPECT_TRUE(k[Channel::V].keypoints.empty());
}

TEST(HsvChannels, HueIsMaskedWhereSaturationIsLow) {
    // Left half grey (S = 0: hue undefined), right half saturated colours.
    cv::Mat bgr = colourTexture(200, 100);
    cv::Mat left = bgr(cv::Rect(0, 0, 100, 100));
    cv::Mat grey;
    cv::cvtColor(left, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(grey, left, cv::COLOR_GRAY2BGR);
    const HsvChannels hsv = toHsvChannels(bgr, false, parameters());
    EXPECT_EQ(cv::countNonZero(hsv.hueMask(cv::Rect(0, 0, 100, 100))), 0);
    const ChannelKeypoints k = detectChannelKeypoints(bgr, false, parameters());
    for (const SurfKeypoint& p : k[Channel::H].keypoints) {
        EXPECT_GE(std::lround(p.x), 100);
    }
}

TEST(HsvChannels, WrapAroundEdgesAreExcludedFromHue) {
    // Saturated reds on both sides of 0°: hue 350° left, 10° right. On the
    // circle they are 20° apart; OpenCV's 8-bit hue puts them ~241 and ~7.
    cv::Mat hsvFull(60, 60, CV_8UC3);
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 60; ++x)
            hsvFull.at<cv::Vec3b>(y, x) = cv::Vec3b(x < 30 ? 249 : 7, 255, 200);
    cv::Mat bgr;
    cv::cvtColor(hsvFull, bgr, cv::COLOR_HSV2BGR_FULL);
    FeatureParameters p = parameters();
    p.hueWrapMargin = 3;
    const HsvChannels hsv = toHsvChannels(bgr, false, p);
    // The wrap edge is between columns 29 and 30: columns 26..33 are masked.
    EXPECT_EQ(cv::countNonZero(hsv.hueMask(cv::Rect(26, 0, 8, 60))), 0);
    EXPECT_EQ(cv::countNonZero(hsv.hueMask(cv::Rect(0, 0, 26, 60))), 26 * 60);
    EXPECT_EQ(cv::countNonZero(hsv.hueMask(cv::Rect(34, 0, 26, 60))), 26 * 60);
    // A real hue edge (red to green) is not masked.
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 60; ++x)
            hsvFull.at<cv::Vec3b>(y, x) = cv::Vec3b(x < 30 ? 7 : 85, 255, 200);
    cv::cvtColor(hsvFull, bgr, cv::COLOR_HSV2BGR_FULL);
    EXPECT_EQ(cv::countNonZero(toHsvChannels(bgr, false, p).hueMask), 60 * 60);
}

TEST(HsvChannels, BadInput) {
    const FeatureParameters p;
    EXPECT_THROW((void)toHsvChannels(cv::Mat(), false, p), Error);
    EXPECT_THROW((void)toHsvChannels(cv::Mat(10, 10, CV_16UC3), false, p), Error);
    EXPECT_THROW(
        (void)detectChannelKeypoints(cv::Mat(10, 10, CV_8UC3), false, p, cv::Mat(3, 3, CV_8U)),
        Error);
}

}  // namespace
}  // namespace srs
