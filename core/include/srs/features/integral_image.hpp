#pragma once
// Summed-area table (Viola & Jones 2001; Bay et al. 2008 sec 2.1): any
// axis-aligned box sum in four look-ups, the basis of SURF's box filters.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace srs {

class IntegralImage {
  public:
    IntegralImage() = default;
    /// `image`: CV_8UC1. Sums are kept modulo 2^32, so every box sum below
    /// 2^32 (any box of up to 16.8 million 8-bit pixels) is exact.
    explicit IntegralImage(const cv::Mat& image) { assign(image); }

    /// Recomputes the table for `image`, reusing the storage already held.
    void assign(const cv::Mat& image);

    [[nodiscard]] int width() const noexcept { return width_; }
    [[nodiscard]] int height() const noexcept { return height_; }
    [[nodiscard]] bool empty() const noexcept { return width_ == 0 || height_ == 0; }

    /// Sum of the pixels in [x, x + w) x [y, y + h), the part outside the image
    /// counting as zero (the box is clipped to the image).
    [[nodiscard]] double boxSum(int x, int y, int w, int h) const noexcept;

    /// Sum over [x0, x1) x [y0, y1) without clipping: the caller guarantees
    /// 0 <= x0 <= x1 <= width and 0 <= y0 <= y1 <= height.
    [[nodiscard]] std::int64_t boxSumUnchecked(int x0, int y0, int x1, int y1) const noexcept {
        const std::uint32_t* top = row(y0);
        const std::uint32_t* bottom = row(y1);
        return static_cast<std::int64_t>(bottom[x1] - bottom[x0] - top[x1] + top[x0]);
    }

    /// Row y (0..height) of the table: entry x is the sum over [0, x) x [0, y), modulo 2^32.
    [[nodiscard]] const std::uint32_t* row(int y) const noexcept {
        return table_.data() + static_cast<std::size_t>(y) * stride();
    }
    [[nodiscard]] std::size_t stride() const noexcept {
        return static_cast<std::size_t>(width_) + 1;
    }

  private:
    std::vector<std::uint32_t> table_;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace srs
