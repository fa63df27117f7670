#pragma once
// Deterministic textured test images for the SURF tests.
#include <cmath>
#include <cstdint>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace srs::test {

/// Grey image: blurred rectangles and Gaussian blobs of random sizes and
/// contrasts on a mid-grey background (seeded, platform-independent draws).
inline cv::Mat texturedImage(int width, int height, std::uint64_t seed, int blobs = 500) {
    std::mt19937_64 rng(seed);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
    };
    cv::Mat image(height, width, CV_32F, cv::Scalar(128));
    for (int k = 0; k < 60; ++k) {
        const int x = static_cast<int>(uniform(0, width - 10));
        const int y = static_cast<int>(uniform(0, height - 10));
        const int w = static_cast<int>(uniform(8, 60));
        const int h = static_cast<int>(uniform(8, 60));
        cv::rectangle(image, cv::Rect(x, y, w, h), cv::Scalar(uniform(40, 215)), cv::FILLED);
    }
    cv::GaussianBlur(image, image, cv::Size(0, 0), 1.5);
    for (int k = 0; k < blobs; ++k) {
        const double cx = uniform(0, width);
        const double cy = uniform(0, height);
        const double sigma = uniform(1.5, 7.0);
        const double amplitude = (rng() & 1 ? 1.0 : -1.0) * uniform(30, 90);
        const int r = static_cast<int>(std::ceil(3 * sigma));
        for (int y = std::max(0, static_cast<int>(cy) - r);
             y < std::min(height, static_cast<int>(cy) + r + 1); ++y) {
            float* row = image.ptr<float>(y);
            for (int x = std::max(0, static_cast<int>(cx) - r);
                 x < std::min(width, static_cast<int>(cx) + r + 1); ++x) {
                const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
                row[x] += static_cast<float>(amplitude * std::exp(-d2 / (2 * sigma * sigma)));
            }
        }
    }
    cv::Mat out;
    image.convertTo(out, CV_8U);  // saturates to [0, 255]
    return out;
}

}  // namespace srs::test
