#include "srs/saliency/pyramid.hpp"

#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {

std::vector<cv::Mat> gaussianPyramid(const cv::Mat& level1, int scales) {
    if (level1.empty() || scales < 1)
        throwBadInput("saliency: pyramid needs an image, scales>=1");
    std::vector<cv::Mat> pyramid;
    pyramid.reserve(static_cast<size_t>(scales));
    if (level1.type() == CV_32FC1) {
        pyramid.push_back(level1);  // shared, not copied: pyramids are never written to
    } else {
        level1.convertTo(pyramid.emplace_back(), CV_32F);
    }
    for (int k = 1; k < scales; ++k) {
        const cv::Mat& prev = pyramid.back();
        if (prev.cols < 2 || prev.rows < 2) {
            throwBadInput("saliency: working size too small for " + std::to_string(scales) +
                          " pyramid scales");
        }
        cv::Mat next;
        cv::pyrDown(prev, next, cv::Size((prev.cols + 1) / 2, (prev.rows + 1) / 2),
                    cv::BORDER_REFLECT_101);
        pyramid.push_back(next);
    }
    return pyramid;
}

}  // namespace srs
