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
    // Every draw is its own statement: the order of a call's arguments is unspecified
    // (GCC takes them right to left, clang left to right), and the world must not
    // depend on the compiler. The order below is the one GCC gave before.
    for (int i = 0; i < shapes; ++i) {
        const int red = c(rng), green = c(rng), blue = c(rng);
        const cv::Scalar colour(blue, green, red);
        if (i % 2) {
            const int radius = r(rng);
            const int cx = x(rng), cy = y(rng);
            cv::circle(w, {cx, cy}, radius, colour, cv::FILLED, cv::LINE_AA);
        } else {
            const int barHeight = r(rng), barWidth = r(rng) * 2;
            const int top = y(rng), left = x(rng);
            cv::rectangle(w, cv::Rect(left, top, barWidth, barHeight), colour, cv::FILLED);
        }
    }
    return w;
}

}  // namespace srs::testing
