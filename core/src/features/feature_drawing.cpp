#include "srs/features/feature_drawing.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "srs/error.hpp"

namespace srs {
namespace {

cv::Mat asBgr(const cv::Mat& image) {
    cv::Mat bgr;
    if (image.channels() == 1) {
        cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    } else {
        bgr = image.clone();
    }
    return bgr;
}

}  // namespace

cv::Scalar channelColour(Channel channel) {
    switch (channel) {
        case Channel::H:
            return {255, 0, 255};
        case Channel::S:
            return {0, 255, 255};
        case Channel::V:
            break;
    }
    return {0, 255, 0};
}

cv::Mat drawChannelKeypoints(const cv::Mat& image, const ChannelKeypoints& keypoints) {
    cv::Mat out = asBgr(image);
    for (const Channel channel : {Channel::H, Channel::S, Channel::V}) {
        const cv::Scalar colour = channelColour(channel);
        for (const SurfKeypoint& k : keypoints[channel].keypoints) {
            const cv::Point centre(static_cast<int>(std::lround(k.x)),
                                   static_cast<int>(std::lround(k.y)));
            const int radius = std::max(2, static_cast<int>(std::lround(2.0 * k.scale)));
            cv::drawMarker(out, centre, colour, cv::MARKER_CROSS, 5, 1, cv::LINE_AA);
            cv::circle(out, centre, radius, colour, 1, cv::LINE_AA);
            const cv::Point tip(
                static_cast<int>(std::lround(k.x + radius * std::cos(k.orientation))),
                static_cast<int>(std::lround(k.y + radius * std::sin(k.orientation))));
            cv::line(out, centre, tip, colour, 1, cv::LINE_AA);
        }
    }
    return out;
}

cv::Mat drawCorrespondences(const cv::Mat& image1, const cv::Mat& image2,
                            const std::vector<cv::Point2f>& points1,
                            const std::vector<cv::Point2f>& points2,
                            const std::vector<unsigned char>& drawn) {
    const cv::Mat a = asBgr(image1);
    const cv::Mat b = asBgr(image2);
    cv::Mat out = cv::Mat::zeros(std::max(a.rows, b.rows), a.cols + b.cols, CV_8UC3);
    a.copyTo(out(cv::Rect(0, 0, a.cols, a.rows)));
    b.copyTo(out(cv::Rect(a.cols, 0, b.cols, b.rows)));
    const cv::Scalar cyan(255, 255, 0);
    const std::size_t n = std::min(points1.size(), points2.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!drawn.empty() && (i >= drawn.size() || !drawn[i])) {
            continue;
        }
        const cv::Point2f p = points1[i];
        const cv::Point2f q = points2[i] + cv::Point2f(static_cast<float>(a.cols), 0.0F);
        cv::line(out, p, q, cyan, 1, cv::LINE_AA);
        cv::circle(out, p, 2, cyan, 1, cv::LINE_AA);
        cv::circle(out, q, 2, cyan, 1, cv::LINE_AA);
    }
    return out;
}

ChannelMask channelsFromName(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "all")
        return {true, true, true};
    if (lower == "h")
        return {true, false, false};
    if (lower == "s")
        return {false, true, false};
    if (lower == "v")
        return {false, false, true};
    throwBadInput("--channel: expected H, S, V or all, got \"" + std::string(name) + "\"");
}

}  // namespace srs
