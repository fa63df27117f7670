#pragma once
// SURF keypoints per HSV channel (thesis sec 5.1.1): H, S and V are detected
// and described separately and never matched across channels.
#include <array>

#include <opencv2/core.hpp>

#include "srs/features/surf.hpp"
#include "srs/parameters/feature_parameters.hpp"
#include "srs/variant.hpp"

namespace srs {

/// The three channels SURF runs on, 8-bit, plus where hue keypoints are allowed.
struct HsvChannels {
    cv::Mat hue;         ///< CV_8UC1: hue over the full circle, 0..255 for 0..360°, red at 0 = 256
    cv::Mat saturation;  ///< CV_8UC1, 0..255
    cv::Mat value;       ///< CV_8UC1, max(R, G, B); the grey level itself for a greyscale frame
    cv::Mat hueMask;  ///< CV_8UC1: 255 where hue keypoints may lie (saturated, away from the wrap)
    bool greyscale = false;
    [[nodiscard]] const cv::Mat& plane(Channel c) const {
        return c == Channel::H ? hue : c == Channel::S ? saturation : value;
    }
    /// False for H and S of a greyscale frame.
    [[nodiscard]] bool has(Channel c) const { return !plane(c).empty(); }
};

/// BGR (CV_8UC3) or grey (CV_8UC1) to H, S, V. For a greyscale frame (one
/// channel, or `greyscale` set by readImage) only V is filled.
/// Hue: the wrap-around (red, 0° = 360°) is kept where OpenCV's 8-bit full-range
/// conversion puts it; hueMask excludes pixels whose saturation is below
/// features.hue_min_saturation (hue is noise there) and pixels within
/// features.hue_wrap_margin of an edge that exists only because of the wrap
/// (neighbours whose linear hue differs by more than 180°).
[[nodiscard]] HsvChannels toHsvChannels(const cv::Mat& image, bool greyscale,
                                        const FeatureParameters& params);

struct ChannelKeypoints {
    std::array<SurfResult, 3> channels;  ///< indexed by srs::Channel (H, S, V)
    std::array<bool, 3> computed{false, false, false};
    bool greyscale = false;  ///< true: only V was computed, H and S are empty
    [[nodiscard]] const SurfResult& operator[](Channel c) const {
        return channels[static_cast<int>(c)];
    }
    [[nodiscard]] int totalKeypoints() const;
};

/// SURF in one channel of `hsv` (H restricted by hueMask); `mask` as below.
/// The channel must be present (HsvChannels::has). detectChannelKeypoints is
/// this per requested channel; the encoder calls it directly to run the
/// channels of both frames side by side.
[[nodiscard]] SurfResult detectChannel(const HsvChannels& hsv, Channel channel,
                                       const FeatureParameters& params, const cv::Mat& mask = {});

/// SURF in each requested channel; `mask` (optional, CV_8UC1 of the frame's
/// size: the ROIs L_m) restricts every channel, and hue further by hueMask.
[[nodiscard]] ChannelKeypoints detectChannelKeypoints(const cv::Mat& image, bool greyscale,
                                                      const FeatureParameters& params,
                                                      const cv::Mat& mask = {},
                                                      ChannelMask channels = {true, true, true});

}  // namespace srs
