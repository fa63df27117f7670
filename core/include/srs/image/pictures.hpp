#pragma once
// Turning maps into pictures people can look at.
#include <opencv2/core.hpp>
#include <vector>

namespace srs {

/// A one-channel map (any depth) scaled min..max to 0..255, in a colour map
/// (cv::COLORMAP_* id; -1: grey). A constant map gives black.
[[nodiscard]] cv::Mat mapToPicture(const cv::Mat& map, int colourMap = -1);

/// Labels (CV_16U or CV_32S, 0 = background) in distinct false colours, background black.
[[nodiscard]] cv::Mat labelsToFalseColour(const cv::Mat& labels);

/// The colour of value t in [0, 1] on a blue (0, far) to red (1, near) ramp, BGR.
[[nodiscard]] cv::Scalar rampColour(double t);

}  // namespace srs

namespace srs {
/// A PNG thumbnail of `image` whose longer side is at most `maxSide` pixels.
[[nodiscard]] std::vector<unsigned char> thumbnailPng(const cv::Mat& image, int maxSide = 160);
}  // namespace srs
