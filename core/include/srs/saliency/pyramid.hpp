#pragma once
// Gaussian image pyramids (eq 4.1): P_1 = C_f, P_{k+1} = ↓2(P_k * G).
#include <opencv2/core.hpp>
#include <vector>

namespace srs {

/// `scales` levels, element 0 holding P_1 = level1 (CV_32F; shares level1's data when it is
/// already CV_32FC1). The 5-tap binomial Gaussian of
/// Burt & Adelson (cv::pyrDown) smooths before each halving.
[[nodiscard]] std::vector<cv::Mat> gaussianPyramid(const cv::Mat& level1, int scales);

}  // namespace srs
