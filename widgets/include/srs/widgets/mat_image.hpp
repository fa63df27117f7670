#pragma once
// OpenCV pictures as Qt images (deep copies, safe to hand between threads).
#include <QImage>
#include <opencv2/core.hpp>

namespace srs::widgets {

/// CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA) to a QImage; any other
/// one-channel depth is scaled min..max to grey first. An empty Mat gives a null image.
[[nodiscard]] QImage matToImage(const cv::Mat& mat);

/// True when the image has at least two distinct pixel values (not blank).
[[nodiscard]] bool hasContent(const QImage& image);

}  // namespace srs::widgets
