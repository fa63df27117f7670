#include "srs/features/integral_image.hpp"

#include <algorithm>
#include <string>

#include "srs/error.hpp"

namespace srs {

void IntegralImage::assign(const cv::Mat& image) {
    width_ = 0;
    height_ = 0;
    if (image.empty()) {
        return;
    }
    if (image.type() != CV_8UC1) {
        throwBadInput("IntegralImage: expected a one-channel 8-bit image, got type " +
                      std::to_string(image.type()));
    }
    width_ = image.cols;
    height_ = image.rows;
    table_.resize(stride() * (static_cast<std::size_t>(height_) + 1));
    std::fill(table_.begin(), table_.begin() + static_cast<std::ptrdiff_t>(stride()), 0U);
    for (int y = 0; y < height_; ++y) {
        const unsigned char* pixels = image.ptr<unsigned char>(y);
        const std::uint32_t* above = row(y);
        std::uint32_t* here = table_.data() + static_cast<std::size_t>(y + 1) * stride();
        here[0] = 0;
        std::uint32_t rowSum = 0;
        for (int x = 0; x < width_; ++x) {
            rowSum += pixels[x];  // unsigned: wraps modulo 2^32 by definition
            here[x + 1] = above[x + 1] + rowSum;
        }
    }
}

double IntegralImage::boxSum(int x, int y, int w, int h) const noexcept {
    const int x0 = std::clamp(x, 0, width_);
    const int y0 = std::clamp(y, 0, height_);
    const int x1 = std::clamp(x + w, 0, width_);
    const int y1 = std::clamp(y + h, 0, height_);
    if (x1 <= x0 || y1 <= y0) {
        return 0.0;
    }
    return static_cast<double>(boxSumUnchecked(x0, y0, x1, y1));
}

}  // namespace srs
