#include "srs/features/channel_keypoints.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "srs/error.hpp"

namespace srs {

HsvChannels toHsvChannels(const cv::Mat& image, bool greyscale, const FeatureParameters& params) {
    if (image.empty()) {
        throwBadInput("HSV: empty image");
    }
    if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
        throwBadInput("HSV: expected an 8-bit grey or BGR image, got " +
                      std::to_string(image.channels()) + " channel(s) of depth " +
                      std::to_string(image.depth()));
    }
    HsvChannels out;
    out.greyscale = greyscale || image.channels() == 1;
    if (out.greyscale) {
        if (image.channels() == 1) {
            out.value = image.clone();
        } else {
            cv::Mat planes[3];
            cv::split(image, planes);
            out.value = cv::max(cv::max(planes[0], planes[1]), planes[2]);
        }
        return out;
    }
    cv::Mat hsv;
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV_FULL);  // H in 0..255 over the whole circle
    cv::Mat planes[3];
    cv::split(hsv, planes);
    out.hue = planes[0];
    out.saturation = planes[1];
    out.value = planes[2];

    // Hue is noise where saturation is low: no hue keypoints there.
    const double minSaturation = std::ceil(params.hueMinSaturation * 255.0);
    cv::Mat saturated = out.saturation >= minSaturation;
    // Edges created by the wrap: neighbours whose linear hue difference is
    // more than half the circle are in fact close on the circle.
    cv::Mat wrap = cv::Mat::zeros(image.size(), CV_8UC1);
    for (int y = 0; y < image.rows; ++y) {
        const unsigned char* h = out.hue.ptr<unsigned char>(y);
        const unsigned char* below =
            y + 1 < image.rows ? out.hue.ptr<unsigned char>(y + 1) : nullptr;
        unsigned char* w = wrap.ptr<unsigned char>(y);
        unsigned char* wBelow = below ? wrap.ptr<unsigned char>(y + 1) : nullptr;
        for (int x = 0; x < image.cols; ++x) {
            if (x + 1 < image.cols && std::abs(h[x] - h[x + 1]) > 128) {
                w[x] = w[x + 1] = 255;
            }
            if (below && std::abs(h[x] - below[x]) > 128) {
                w[x] = wBelow[x] = 255;
            }
        }
    }
    if (params.hueWrapMargin > 0) {
        const int side = 2 * params.hueWrapMargin + 1;
        cv::dilate(wrap, wrap, cv::getStructuringElement(cv::MORPH_RECT, {side, side}));
    }
    out.hueMask = saturated & ~wrap;
    return out;
}

int ChannelKeypoints::totalKeypoints() const {
    int total = 0;
    for (const SurfResult& c : channels) {
        total += static_cast<int>(c.keypoints.size());
    }
    return total;
}

namespace {

/// Throws Error(BadInput) unless `mask` is empty or CV_8UC1 of the frame's size.
void checkChannelMask(const cv::Mat& mask, cv::Size frame) {
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != frame)) {
        throwBadInput("channel keypoints: the mask must be 8-bit, one channel and " +
                      std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      " like the frame, got " + std::to_string(mask.cols) + "x" +
                      std::to_string(mask.rows));
    }
}

}  // namespace

SurfResult detectChannel(const HsvChannels& hsv, Channel channel, const FeatureParameters& params,
                         const cv::Mat& mask) {
    cv::Mat channelMask = mask;
    if (channel == Channel::H) {
        channelMask = hsv.hueMask;
        if (!channelMask.empty() && !mask.empty()) {
            channelMask = channelMask & mask;
        }
    }
    return detectAndDescribe(hsv.plane(channel), params, channelMask);
}

ChannelKeypoints detectChannelKeypoints(const cv::Mat& image, bool greyscale,
                                        const FeatureParameters& params, const cv::Mat& mask,
                                        ChannelMask channels) {
    checkChannelMask(mask, image.size());
    const HsvChannels hsv = toHsvChannels(image, greyscale, params);
    ChannelKeypoints out;
    out.greyscale = hsv.greyscale;
    for (int c = 0; c < 3; ++c) {
        out.channels[c].descriptors = cv::Mat(0, kSurfDescriptorSize, CV_32F);
        if (channels[c] && hsv.has(static_cast<Channel>(c))) {
            out.channels[c] = detectChannel(hsv, static_cast<Channel>(c), params, mask);
            out.computed[c] = true;
        }
    }
    return out;
}

}  // namespace srs
