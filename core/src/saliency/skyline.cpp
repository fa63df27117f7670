#include "srs/saliency/skyline.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace srs {

namespace {

/// Mean of `values` rows [y0, y1) in column x (clamped to the image).
double columnMean(const cv::Mat& values, int x, int y0, int y1) {
    y0 = std::max(0, y0);
    y1 = std::min(values.rows, y1);
    if (y1 <= y0)
        return 0.0;
    double s = 0.0;
    for (int y = y0; y < y1; ++y)
        s += values.at<float>(y, x);
    return s / (y1 - y0);
}

std::vector<int> runningMedian(const std::vector<int>& rows, int width) {
    const int n = static_cast<int>(rows.size());
    const int half = std::max(0, width / 2);
    std::vector<int> out(rows.size(), -1);
    std::vector<int> window;
    for (int x = 0; x < n; ++x) {
        if (rows[static_cast<size_t>(x)] < 0)
            continue;
        window.clear();
        for (int k = std::max(0, x - half); k <= std::min(n - 1, x + half); ++k) {
            if (rows[static_cast<size_t>(k)] >= 0)
                window.push_back(rows[static_cast<size_t>(k)]);
        }
        std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
        out[static_cast<size_t>(x)] = window[window.size() / 2];
    }
    return out;
}

}  // namespace

SkylineResult detectSkyline(const cv::Mat& bgr, const cv::Mat& intensity, const cv::Mat& canny,
                            const SaliencyParameters& p) {
    CV_Assert(bgr.type() == CV_8UC3 && intensity.type() == CV_32FC1 && canny.type() == CV_8UC1);
    const int width = bgr.cols, height = bgr.rows;
    SkylineResult s;
    s.composite = cv::Mat::zeros(bgr.size(), CV_32F);
    s.skyMask = cv::Mat::zeros(bgr.size(), CV_8U);
    s.rowPerColumn.assign(static_cast<size_t>(width), -1);

    // Blueness: the blue chromaticity b / (r + g + b).
    cv::Mat blueness(bgr.size(), CV_32F);
    for (int y = 0; y < height; ++y) {
        const cv::Vec3b* q = bgr.ptr<cv::Vec3b>(y);
        float* o = blueness.ptr<float>(y);
        for (int x = 0; x < width; ++x) {
            const int sum = q[x][0] + q[x][1] + q[x][2];
            o[x] = sum > 0 ? static_cast<float>(q[x][0]) / static_cast<float>(sum) : 1.0f / 3.0f;
        }
    }
    // Steps 1-2 of Fig 4.4: edges, dilated so the textured ground becomes one solid region.
    const int r = p.skylineDilationRadius;
    if (r > 0) {
        cv::dilate(canny, s.textureMask,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    } else {
        s.textureMask = canny.clone();
    }
    // Per column: the edge-free run from the top is the sky candidate.
    const int minHeight = std::max(1, static_cast<int>(p.skylineMinSkyHeight * height));
    std::vector<int> rows(static_cast<size_t>(width), -1);
    int skyColumns = 0;
    for (int x = 0; x < width; ++x) {
        int y = 0;
        while (y < height && s.textureMask.at<unsigned char>(y, x) == 0)
            ++y;
        if (y >= height || y < minHeight)
            continue;  // no ground below, or no sky above
        // Refine: the strongest drop of luminosity plus blueness near the texture boundary.
        constexpr int kWindow = 3;
        int best = y;
        double bestScore = -1e9;
        for (int c = std::max(kWindow, y - r - p.skylineRefineRadius);
             c <= std::min(height - kWindow, y + p.skylineRefineRadius); ++c) {
            const double score =
                (columnMean(intensity, x, c - kWindow, c) -
                 columnMean(intensity, x, c, c + kWindow)) +
                (columnMean(blueness, x, c - kWindow, c) - columnMean(blueness, x, c, c + kWindow));
            if (score > bestScore) {
                bestScore = score;
                best = c;
            }
        }
        // The column's sky must be brighter and bluer than the ground just below it.
        const int band = std::max(best, 2 * kWindow);
        const double dI =
            columnMean(intensity, x, 0, best) - columnMean(intensity, x, best, best + band);
        const double dB =
            columnMean(blueness, x, 0, best) - columnMean(blueness, x, best, best + band);
        if (dI <= 0.0 || dB <= 0.0)
            continue;
        rows[static_cast<size_t>(x)] = best;
        ++skyColumns;
    }
    s.skyColumnFraction = static_cast<double>(skyColumns) / width;
    if (s.skyColumnFraction < p.skylineMinColumns) {
        s.reason = "too few columns with an edge-free top run";
        return s;
    }
    const std::vector<int> smooth = runningMedian(rows, p.skylineSmoothing);
    // Sky above, ground below: compare the two regions (the thesis's assumptions 2-4).
    double skyI = 0, groundI = 0, skyB = 0, groundB = 0, skyE = 0, groundE = 0;
    long long skyN = 0, groundN = 0;
    for (int x = 0; x < width; ++x) {
        const int row = smooth[static_cast<size_t>(x)];
        if (row < 0)
            continue;
        for (int y = 0; y < height; ++y) {
            const double i = intensity.at<float>(y, x);
            const double b = blueness.at<float>(y, x);
            const double e = canny.at<unsigned char>(y, x) != 0 ? 1.0 : 0.0;
            if (y < row) {
                skyI += i, skyB += b, skyE += e, ++skyN;
                s.skyMask.at<unsigned char>(y, x) = 255;
            } else {
                groundI += i, groundB += b, groundE += e, ++groundN;
            }
        }
    }
    if (skyN == 0 || groundN == 0) {
        s.reason = "no sky or no ground";
        return s;
    }
    s.skyIntensity = skyI / skyN;
    s.groundIntensity = groundI / groundN;
    s.skyBlueness = skyB / skyN;
    s.groundBlueness = groundB / groundN;
    s.skyEdgeDensity = skyE / skyN;
    s.groundEdgeDensity = groundE / groundN;
    if (s.skyIntensity - s.groundIntensity < p.skylineMinBrightness) {
        s.reason = "the candidate sky is not brighter than the ground";
    } else if (s.skyBlueness - s.groundBlueness < p.skylineMinBlueness) {
        s.reason = "the candidate sky is not bluer than the ground";
    } else if (s.skyEdgeDensity >= s.groundEdgeDensity) {
        s.reason = "the candidate sky is not less textured than the ground";
    }
    if (!s.reason.empty()) {
        s.skyMask.setTo(0);
        return s;
    }
    s.found = true;
    s.rowPerColumn = smooth;
    for (int x = 0; x < width; ++x) {
        const int row = smooth[static_cast<size_t>(x)];
        if (row >= 0)
            s.polyline.emplace_back(x, row);
    }
    for (size_t i = 0; i < s.polyline.size(); ++i) {
        const bool joined = i + 1 < s.polyline.size() && s.polyline[i + 1].x == s.polyline[i].x + 1;
        cv::line(s.composite, s.polyline[i], joined ? s.polyline[i + 1] : s.polyline[i],
                 cv::Scalar(1.0), p.skylineThickness, cv::LINE_8);
    }
    return s;
}

}  // namespace srs
