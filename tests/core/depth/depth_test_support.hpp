#pragma once
// Helpers of the depth tests: a reference Spearman rho and an OpenCV-only
// (imgproc) sparse matcher for rectified stereo pairs.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "srs/depth/flow_correspondence.hpp"

namespace srs::test {

/// Ranks 1..n, ties given their average rank.
inline std::vector<double> averageRanks(std::span<const double> values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> ranks(values.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]])
            ++j;
        const double rank = 0.5 * (i + j) + 1.0;
        for (std::size_t k = i; k <= j; ++k)
            ranks[order[k]] = rank;
        i = j + 1;
    }
    return ranks;
}

/// Spearman rho: the Pearson correlation of the average ranks.
inline double spearmanRho(std::span<const double> a, std::span<const double> b) {
    const std::vector<double> ra = averageRanks(a), rb = averageRanks(b);
    const double n = static_cast<double>(ra.size());
    const double meanA = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
    const double meanB = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        sab += (ra[i] - meanA) * (rb[i] - meanB);
        saa += (ra[i] - meanA) * (ra[i] - meanA);
        sbb += (rb[i] - meanB) * (rb[i] - meanB);
    }
    return sab / std::sqrt(saa * sbb);
}

/// Best match of `patch` along `strip` (one row of TM_CCOEFF_NORMED scores):
/// the sub-pixel column of the peak, or NaN when the peak is weak or not unique.
inline double bestColumn(const cv::Mat& strip, const cv::Mat& patch, double minScore) {
    cv::Mat scores;
    cv::matchTemplate(strip, patch, scores, cv::TM_CCOEFF_NORMED);
    const float* s = scores.ptr<float>(0);
    const int count = scores.cols;
    const int best = static_cast<int>(std::max_element(s, s + count) - s);
    if (s[best] < minScore)
        return NAN;
    float rival = -1;
    for (int j = 0; j < count; ++j)
        if (std::abs(j - best) > 2)
            rival = std::max(rival, s[j]);
    if (rival > s[best] - 0.05f)
        return NAN;
    double offset = 0;
    if (best > 0 && best + 1 < count) {
        const double curvature = s[best - 1] - 2.0 * s[best] + s[best + 1];
        if (curvature < 0)
            offset = 0.5 * (s[best - 1] - s[best + 1]) / curvature;
    }
    return best + std::clamp(offset, -0.5, 0.5);
}

/// Sparse correspondences of a rectified pair (right camera to the right of the
/// left one): Shi-Tomasi corners of the left view, matched along the same row
/// of the right view by normalised cross-correlation within [0, maxDisparity],
/// kept when unique and confirmed by the right-to-left match (within 1 px).
/// The epipolar verification is the rectification itself (same row).
inline std::vector<FlowCorrespondence> matchRectifiedPair(const cv::Mat& left, const cv::Mat& right,
                                                          int maxDisparity, int maxCorners,
                                                          int half = 6) {
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(left, corners, maxCorners, 0.005, 4);
    std::vector<FlowCorrespondence> matches;
    const int width = left.cols, height = left.rows;
    for (const cv::Point2f& corner : corners) {
        const int x = cvRound(corner.x), y = cvRound(corner.y);
        if (x < half || y < half || x >= width - half || y >= height - half)
            continue;
        const cv::Mat patch = left(cv::Rect(x - half, y - half, 2 * half + 1, 2 * half + 1));
        const int first = std::max(half, x - maxDisparity);
        if (first >= x)
            continue;
        const cv::Mat strip =
            right(cv::Rect(first - half, y - half, x - first + 2 * half + 1, 2 * half + 1));
        const double column = bestColumn(strip, patch, 0.8);
        if (std::isnan(column))
            continue;
        const double xRight = first + column;
        // Right-to-left confirmation.
        const int xr = cvRound(xRight);
        const cv::Mat backPatch = right(cv::Rect(xr - half, y - half, 2 * half + 1, 2 * half + 1));
        const int last = std::min(width - 1 - half, xr + maxDisparity);
        if (last <= xr)
            continue;
        const cv::Mat backStrip =
            left(cv::Rect(xr - half, y - half, last - xr + 2 * half + 1, 2 * half + 1));
        const double backColumn = bestColumn(backStrip, backPatch, 0.8);
        if (std::isnan(backColumn) || std::abs(xr + backColumn - x) > 1.0)
            continue;
        matches.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(xRight),
                           static_cast<float>(y), static_cast<std::int32_t>(matches.size())});
    }
    return matches;
}

}  // namespace srs::test
