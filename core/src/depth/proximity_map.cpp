#include "srs/depth/proximity_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {
namespace {

void checkFrameSize(cv::Size frameSize, const char* what) {
    if (frameSize.width <= 0 || frameSize.height <= 0)
        throwBadInput(std::string(what) + ": empty frame size " + std::to_string(frameSize.width) +
                      "x" + std::to_string(frameSize.height));
}

void checkProximity(const ProximitySample& sample, std::size_t index, const char* what) {
    if (!(std::isfinite(sample.proximity) && sample.proximity > 0))
        throwBadInput(std::string(what) + ": d_prox of sample " + std::to_string(index) +
                      " must be positive and finite");
}

// Unnormalised Gaussian taps exp(-j^2 / 2 sigma^2), |j| <= ceil(5 sigma): peak 1.
// (At 5 sigma the tail, 4e-6, is far below the prior weight c of the support.)
cv::Mat gaussianTaps(double sigma) {
    const int radius = std::max(1, static_cast<int>(std::ceil(5.0 * sigma)));
    cv::Mat taps(2 * radius + 1, 1, CV_32F);
    for (int j = -radius; j <= radius; ++j)
        taps.at<float>(j + radius) = static_cast<float>(std::exp(-0.5 * j * j / (sigma * sigma)));
    return taps;
}

}  // namespace

cv::Mat sparseProximityMap(std::span<const ProximitySample> samples, cv::Size frameSize) {
    checkFrameSize(frameSize, "sparse proximity map");
    // (pixel index, d_prox) of the samples inside the frame, grouped by pixel.
    std::vector<std::pair<long, double>> placed;
    placed.reserve(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const ProximitySample& s = samples[i];
        checkProximity(s, i, "sparse proximity map");
        if (!std::isfinite(s.x) || !std::isfinite(s.y))
            continue;
        const long column = std::lround(s.x), row = std::lround(s.y);
        if (column < 0 || row < 0 || column >= frameSize.width || row >= frameSize.height)
            continue;
        placed.emplace_back(row * frameSize.width + column, s.proximity);
    }
    std::stable_sort(placed.begin(), placed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    cv::Mat map(frameSize, CV_32F, cv::Scalar(0));
    float* pixels = map.ptr<float>(0);  // continuous: freshly allocated
    for (std::size_t i = 0; i < placed.size();) {
        std::size_t j = i;
        double sum = 0;
        for (; j < placed.size() && placed[j].first == placed[i].first; ++j)
            sum += placed[j].second;
        pixels[placed[i].first] = static_cast<float>(sum / static_cast<double>(j - i));
        i = j;
    }
    return map;
}

cv::Mat denseProximityMap(std::span<const ProximitySample> samples, cv::Size frameSize,
                          double sigmaFraction, double supportSigmas) {
    checkFrameSize(frameSize, "dense proximity map");
    if (!(std::isfinite(sigmaFraction) && sigmaFraction > 0))
        throwBadInput("dense proximity map: depth.proximity_sigma_fraction must be positive");
    if (!(std::isfinite(supportSigmas) && supportSigmas > 0))
        throwBadInput("dense proximity map: depth.proximity_support_sigmas must be positive");

    double nearest = 0, farthest = std::numeric_limits<double>::infinity();
    std::size_t usable = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        checkProximity(samples[i], i, "dense proximity map");
        if (!std::isfinite(samples[i].x) || !std::isfinite(samples[i].y))
            continue;
        nearest = std::max(nearest, samples[i].proximity);
        farthest = std::min(farthest, samples[i].proximity);
        ++usable;
    }
    if (usable == 0)
        return cv::Mat(frameSize, CV_32F, cv::Scalar(1));

    // A grid coarser by about sigma/8: binning error stays far below sigma.
    const double sigma = sigmaFraction * frameSize.width;
    const int cell = std::max(1, static_cast<int>(std::floor(sigma / 8.0)));
    const cv::Size coarse((frameSize.width + cell - 1) / cell,
                          (frameSize.height + cell - 1) / cell);
    const double scaleX = static_cast<double>(coarse.width) / frameSize.width;
    const double scaleY = static_cast<double>(coarse.height) / frameSize.height;

    // Bilinear splatting at the coarse positions cv::resize(INTER_LINEAR) uses
    // when it brings the grid back to the frame: x_c = (x + 0.5) scale - 0.5.
    cv::Mat weighted(coarse, CV_32F, cv::Scalar(0)), support(coarse, CV_32F, cv::Scalar(0));
    for (const ProximitySample& s : samples) {
        if (!std::isfinite(s.x) || !std::isfinite(s.y))
            continue;
        const double cx = std::clamp((s.x + 0.5) * scaleX - 0.5, 0.0, coarse.width - 1.0);
        const double cy = std::clamp((s.y + 0.5) * scaleY - 0.5, 0.0, coarse.height - 1.0);
        const int x0 = static_cast<int>(std::floor(cx)), y0 = static_cast<int>(std::floor(cy));
        const int x1 = std::min(x0 + 1, coarse.width - 1), y1 = std::min(y0 + 1, coarse.height - 1);
        const double fx = cx - x0, fy = cy - y0;
        const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
        const int xs[4] = {x0, x1, x0, x1}, ys[4] = {y0, y0, y1, y1};
        for (int k = 0; k < 4; ++k) {
            support.at<float>(ys[k], xs[k]) += static_cast<float>(w[k]);
            weighted.at<float>(ys[k], xs[k]) += static_cast<float>(w[k] * s.proximity);
        }
    }

    const cv::Mat tapsX = gaussianTaps(sigma * scaleX), tapsY = gaussianTaps(sigma * scaleY);
    cv::Mat blurredWeighted, blurredSupport;
    cv::sepFilter2D(weighted, blurredWeighted, CV_32F, tapsX, tapsY, cv::Point(-1, -1), 0,
                    cv::BORDER_CONSTANT);
    cv::sepFilter2D(support, blurredSupport, CV_32F, tapsX, tapsY, cv::Point(-1, -1), 0,
                    cv::BORDER_CONSTANT);

    // Both blurred maps are smooth on the scale of sigma: interpolate them
    // bilinearly to each frame pixel (the coordinate mapping of cv::resize,
    // clamped at the border) and divide there, since the fade to the prior is
    // sharper than sigma.
    struct Tap {
        int low, high;
        float weight;  // of `high`
    };
    auto taps = [](int frameLength, int coarseLength) {
        std::vector<Tap> result(frameLength);
        const double scale = static_cast<double>(coarseLength) / frameLength;
        for (int i = 0; i < frameLength; ++i) {
            const double c = std::clamp((i + 0.5) * scale - 0.5, 0.0, coarseLength - 1.0);
            const int low = static_cast<int>(std::floor(c));
            result[i] = {low, std::min(low + 1, coarseLength - 1), static_cast<float>(c - low)};
        }
        return result;
    };
    const std::vector<Tap> columns = taps(frameSize.width, coarse.width);
    const std::vector<Tap> rows = taps(frameSize.height, coarse.height);

    // Normalised convolution with a prior of weight c at the farthest layer,
    // then scaled so the map's maximum is 1: a lone keypoint with an outlying
    // d_prox is averaged with its neighbours and cannot dim the whole map.
    const double prior = std::exp(-0.5 * supportSigmas * supportSigmas);
    cv::Mat dense(frameSize, CV_32F);
    double highest = 0;
    std::vector<float> numeratorRow(coarse.width), denominatorRow(coarse.width);
    for (int y = 0; y < frameSize.height; ++y) {
        const Tap& r = rows[y];
        const float* n0 = blurredWeighted.ptr<float>(r.low);
        const float* n1 = blurredWeighted.ptr<float>(r.high);
        const float* d0 = blurredSupport.ptr<float>(r.low);
        const float* d1 = blurredSupport.ptr<float>(r.high);
        for (int x = 0; x < coarse.width; ++x) {
            numeratorRow[x] = n0[x] + r.weight * (n1[x] - n0[x]);
            denominatorRow[x] = d0[x] + r.weight * (d1[x] - d0[x]);
        }
        float* out = dense.ptr<float>(y);
        for (int x = 0; x < frameSize.width; ++x) {
            const Tap& c = columns[x];
            const float numerator =
                numeratorRow[c.low] + c.weight * (numeratorRow[c.high] - numeratorRow[c.low]);
            const float denominator =
                denominatorRow[c.low] + c.weight * (denominatorRow[c.high] - denominatorRow[c.low]);
            const double value = (std::max(0.0f, numerator) + prior * farthest) /
                                 (std::max(0.0f, denominator) + prior);
            out[x] = static_cast<float>(std::clamp(value, farthest, nearest));
            highest = std::max(highest, static_cast<double>(out[x]));
        }
    }
    dense.convertTo(dense, CV_32F, 1.0 / highest);
    cv::min(dense, 1.0, dense);
    return dense;
}

}  // namespace srs
