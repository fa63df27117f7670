#pragma once
// A synthetic "world" for tests and benchmarks: blurred grey noise with
// random coloured discs and bars. Sideways pairs are crops of it at nearby x.
#include <opencv2/imgproc.hpp>
#include <random>

namespace srs::testing {

inline cv::Mat syntheticWorld(std::uint64_t seed, int width, int height, int shapes) {
    std::mt19937_64 rng(seed);
    cv::Mat w(height, width, CV_8UC3);
    cv::randu(w, cv::Scalar(60, 60, 60), cv::Scalar(120, 120, 120));
    cv::GaussianBlur(w, w, {0, 0}, 2.0);
    std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1), r(8, 40), c(0, 255);
    for (int i = 0; i < shapes; ++i) {
        const cv::Scalar colour(c(rng), c(rng), c(rng));
        if (i % 2)
            cv::circle(w, {x(rng), y(rng)}, r(rng), colour, cv::FILLED, cv::LINE_AA);
        else
            cv::rectangle(w, cv::Rect(x(rng), y(rng), r(rng) * 2, r(rng)), colour, cv::FILLED);
    }
    return w;
}

}  // namespace srs::testing
