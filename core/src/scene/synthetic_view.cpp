#include "srs/scene/synthetic_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <random>

#include "srs/error.hpp"
#include "srs/seed_mixing.hpp"

namespace srs {

SyntheticView syntheticView(const SceneCapture& capture, std::uint64_t seed, std::size_t index) {
    if (capture.f1.empty() || capture.f1.type() != CV_8UC3 ||
        (capture.isPair() &&
         (capture.f2.size() != capture.f1.size() || capture.f2.type() != capture.f1.type())))
        throwBadInput("synthetic view: an 8-bit BGR f1 (and an f2 of its size) is needed");
    std::mt19937_64 rng(splitMix64(splitMix64(seed) ^ static_cast<std::uint64_t>(index)));
    const auto uniform = [&](double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng);
    };
    const auto w = static_cast<double>(capture.f1.cols), h = static_cast<double>(capture.f1.rows);
    // the geometry: where the output's corners come from in the frame
    const double keepX = uniform(0.80, 0.95), keepY = uniform(0.80, 0.95);
    const double cx = uniform(keepX * w / 2, w - keepX * w / 2);
    const double cy = uniform(keepY * h / 2, h - keepY * h / 2);
    const double angle = uniform(-6.0, 6.0) * CV_PI / 180.0;
    std::array<cv::Point2f, 4> from{}, to{};
    const std::array<cv::Point2d, 4> unit{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    for (std::size_t k = 0; k < 4; ++k) {
        const double x = unit[k].x * keepX * w / 2 + uniform(-0.03, 0.03) * w;
        const double y = unit[k].y * keepY * h / 2 + uniform(-0.03, 0.03) * h;
        from[k] = cv::Point2f(static_cast<float>(cx + x * std::cos(angle) - y * std::sin(angle)),
                              static_cast<float>(cy + x * std::sin(angle) + y * std::cos(angle)));
        to[k] = cv::Point2f(static_cast<float>((unit[k].x + 1) / 2 * (w - 1)),
                            static_cast<float>((unit[k].y + 1) / 2 * (h - 1)));
    }
    const cv::Mat homography = cv::getPerspectiveTransform(from.data(), to.data());
    // the light, blur and noise
    const double gain = uniform(0.75, 1.3), bias = uniform(-20, 20), gamma = uniform(0.8, 1.25);
    const double blur = uniform(0.0, 1.2), noise = uniform(0.0, 4.0);
    cv::Mat lut(1, 256, CV_8U);
    for (int v = 0; v < 256; ++v)
        lut.at<unsigned char>(v) = cv::saturate_cast<unsigned char>(
            255.0 * std::pow(std::clamp((gain * v + bias) / 255.0, 0.0, 1.0), gamma));
    cv::RNG noiseRng(rng());
    const auto perturb = [&](const cv::Mat& frame) {
        cv::Mat out;
        cv::warpPerspective(frame, out, homography, frame.size(), cv::INTER_LINEAR,
                            cv::BORDER_REFLECT);
        cv::LUT(out, lut, out);
        if (blur >= 0.2)
            cv::GaussianBlur(out, out, {0, 0}, blur);
        cv::Mat n(out.size(), CV_16SC3);
        noiseRng.fill(n, cv::RNG::NORMAL, 0, noise);
        cv::Mat wide;
        out.convertTo(wide, CV_16SC3);
        wide += n;
        wide.convertTo(out, CV_8UC3);
        if (capture.greyscale) {  // keep the frame grey: equal channels
            cv::Mat grey;
            cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
            cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
        }
        return out;
    };
    SyntheticView view;
    view.capture.greyscale = capture.greyscale;
    view.capture.f1 = perturb(capture.f1);
    if (capture.isPair())
        view.capture.f2 = perturb(capture.f2);
    char recipe[256];
    std::snprintf(recipe, sizeof recipe,
                  "crop %.0f × %.0f %% zoomed back, rotated %.1f°, corners jittered up to 3 %%, "
                  "gain %.2f, bias %+.0f, gamma %.2f, blur σ %.2f px, noise σ %.1f",
                  100 * keepX, 100 * keepY, angle * 180.0 / CV_PI, gain, bias, gamma, blur, noise);
    view.recipe = recipe;
    return view;
}

}  // namespace srs
