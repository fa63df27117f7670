#pragma once
// The entropy weight H(C^j) of a conspicuity map (eq 4.4; Shannon 1948).
#include <opencv2/core.hpp>

namespace srs {

/// Shannon entropy in bits of the histogram of `map` (CV_32F) with `bins` equal bins over
/// [0, rangeMax]; values outside are clamped into the first or last bin. An empty map gives 0.
[[nodiscard]] double histogramEntropy(const cv::Mat& map, double rangeMax, int bins);

}  // namespace srs
