#include "srs/image/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace srs {

cv::Mat mapToPicture(const cv::Mat& map, int colourMap) {
    if (map.empty())
        return {};
    cv::Mat single = map;
    if (map.channels() > 1)
        cv::cvtColor(map, single, cv::COLOR_BGR2GRAY);
    double lo = 0, hi = 0;
    cv::minMaxLoc(single, &lo, &hi);
    cv::Mat out;
    if (hi > lo)
        single.convertTo(out, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));
    else
        out = cv::Mat::zeros(single.size(), CV_8U);
    if (colourMap >= 0) {
        cv::Mat coloured;
        cv::applyColorMap(out, coloured, colourMap);
        return coloured;
    }
    return out;
}

cv::Mat labelsToFalseColour(const cv::Mat& labels) {
    cv::Mat out(labels.size(), CV_8UC3, cv::Scalar(0, 0, 0));
    if (labels.empty())
        return out;
    cv::Mat l32;
    labels.convertTo(l32, CV_32S);
    double maxLabel = 0;
    cv::minMaxLoc(l32, nullptr, &maxLabel);
    // golden-angle hues: neighbouring labels get distant colours
    cv::Mat hsv(1, static_cast<int>(maxLabel) + 1, CV_8UC3), palette;
    for (int v = 0; v < hsv.cols; ++v)
        hsv.at<cv::Vec3b>(0, v) =
            cv::Vec3b(static_cast<unsigned char>(std::fmod(v * 137.508, 360.0) / 2.0), 200, 255);
    cv::cvtColor(hsv, palette, cv::COLOR_HSV2BGR);
    for (int y = 0; y < l32.rows; ++y)
        for (int x = 0; x < l32.cols; ++x) {
            const int v = l32.at<int>(y, x);
            if (v > 0)
                out.at<cv::Vec3b>(y, x) = palette.at<cv::Vec3b>(0, v);
        }
    return out;
}

cv::Scalar rampColour(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return {255.0 * (1.0 - t), 80.0 * (1.0 - std::abs(2.0 * t - 1.0)), 255.0 * t};
}

}  // namespace srs

namespace srs {
std::vector<unsigned char> thumbnailPng(const cv::Mat& image, int maxSide) {
    std::vector<unsigned char> png;
    if (image.empty())
        return png;
    const double f = std::min(1.0, static_cast<double>(maxSide) / std::max(image.cols, image.rows));
    cv::Mat small;
    cv::resize(image, small, {}, f, f, cv::INTER_AREA);
    cv::imencode(".png", small, png);
    return png;
}
}  // namespace srs
