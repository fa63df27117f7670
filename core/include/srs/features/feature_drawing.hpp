#pragma once
// Pictures of keypoints and correspondences (thesis Fig 5.6 and Fig 5.9).
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/features/channel_keypoints.hpp"

namespace srs {

/// BGR colour of a channel's keypoints: H magenta, S yellow, V green.
[[nodiscard]] cv::Scalar channelColour(Channel channel);

/// Draws each keypoint as a cross at (x, y) and a circle of radius 2s, with
/// a radius line along its orientation (thesis Fig 5.6), on a copy of `image`
/// (grey images are converted to BGR).
[[nodiscard]] cv::Mat drawChannelKeypoints(const cv::Mat& image, const ChannelKeypoints& keypoints);

/// The two frames side by side (second to the right) and a cyan line per
/// correspondence points1[i] -> points2[i] where `drawn[i]` is non-zero (all
/// when `drawn` is empty).
[[nodiscard]] cv::Mat drawCorrespondences(const cv::Mat& image1, const cv::Mat& image2,
                                          const std::vector<cv::Point2f>& points1,
                                          const std::vector<cv::Point2f>& points2,
                                          const std::vector<unsigned char>& drawn = {});

/// "H", "S", "V" or "all" (case-insensitive) to a channel selection; throws Error(BadInput).
[[nodiscard]] ChannelMask channelsFromName(std::string_view name);

}  // namespace srs
