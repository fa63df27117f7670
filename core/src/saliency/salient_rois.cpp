#include "srs/saliency/salient_rois.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"

namespace srs {

namespace {

class StepTimer {
  public:
    explicit StepTimer(std::map<std::string, double>& out) : out_(out) {}
    void lap(const std::string& step) {
        const auto now = std::chrono::steady_clock::now();
        out_[step] += std::chrono::duration<double, std::milli>(now - start_).count();
        start_ = now;
    }

  private:
    std::map<std::string, double>& out_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Steps 1-3 of sec 4.5 for one t_edge.
RoiIteration runPass(const cv::Mat& input, double maxGradient, double tEdge, const cv::Mat& disk,
                     const cv::Mat& cross, int minArea, const SaliencyParameters& p,
                     StepTimer& timer) {
    RoiIteration it;
    it.tEdge = tEdge;
    it.cannyHigh = tEdge * maxGradient;
    it.cannyLow = p.tEdgeLowRatio * it.cannyHigh;
    cv::Canny(input, it.edges, it.cannyLow, it.cannyHigh, 3, true);
    timer.lap("canny");
    it.dilated = it.edges.clone();
    if (!disk.empty())
        cv::dilate(it.dilated, it.dilated, disk);
    if (!cross.empty())
        cv::dilate(it.dilated, it.dilated, cross);
    timer.lap("dilate");
    // Fill: everything the outside cannot reach through non-edge pixels is inside an ROI.
    cv::Mat padded;
    cv::copyMakeBorder(it.dilated, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat outside = padded.clone();
    cv::floodFill(outside, cv::Point(0, 0), cv::Scalar(255), nullptr, cv::Scalar(0), cv::Scalar(0),
                  4);
    cv::Mat holes = outside == 0;
    const cv::Mat filledPadded = padded | holes;
    it.filled = filledPadded(cv::Rect(1, 1, input.cols, input.rows)).clone();
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(it.filled, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
        if (stats.at<int>(i, cv::CC_STAT_AREA) >= minArea)
            ++it.count;
    }
    timer.lap("fill_count");
    return it;
}

/// Keeps the components of `filled` with area >= minArea, at most maxCount of them ranked by
/// the sum of `saliency` inside (ties: raster order of the component).
cv::Mat selectRois(const cv::Mat& filled, const cv::Mat& saliency, int minArea, int maxCount) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(filled, labels, stats, centroids, 8, CV_32S);
    std::vector<double> mass(static_cast<size_t>(n), 0.0);
    for (int y = 0; y < labels.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        const unsigned char* s = saliency.ptr<unsigned char>(y);
        for (int x = 0; x < labels.cols; ++x)
            mass[static_cast<size_t>(l[x])] += s[x];
    }
    std::vector<int> order;
    for (int i = 1; i < n; ++i) {
        if (stats.at<int>(i, cv::CC_STAT_AREA) >= minArea)
            order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return mass[static_cast<size_t>(a)] > mass[static_cast<size_t>(b)];
    });
    if (static_cast<int>(order.size()) > maxCount)
        order.resize(static_cast<size_t>(maxCount));
    std::vector<unsigned char> keep(static_cast<size_t>(n), 0);
    for (const int i : order)
        keep[static_cast<size_t>(i)] = 255;
    cv::Mat out(filled.size(), CV_8U);
    for (int y = 0; y < labels.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        unsigned char* o = out.ptr<unsigned char>(y);
        for (int x = 0; x < labels.cols; ++x)
            o[x] = keep[static_cast<size_t>(l[x])];
    }
    return out;
}

int distanceToRange(int count, int lo, int hi) {
    if (count < lo)
        return lo - count;
    if (count > hi)
        return count - hi;
    return 0;
}

}  // namespace

std::vector<double> RoiResult::tEdgeSequence() const {
    std::vector<double> out;
    for (const auto& it : iterations)
        out.push_back(it.tEdge);
    return out;
}

RoiResult extractSalientRois(const cv::Mat& sdm, cv::Size frameSize, const SaliencyParameters& p) {
    if (sdm.empty() || sdm.channels() != 1) {
        throwBadInput("saliency: ROI extraction needs a non-empty one-channel S_dm");
    }
    if (frameSize.width < 1 || frameSize.height < 1) {
        throwBadInput("saliency: ROI extraction needs a positive frame size");
    }
    if (p.roiMin > p.roiMax)
        throwBadInput("saliency: roi_min must not exceed roi_max");
    RoiResult r;
    StepTimer timer(r.timingMs);
    {
        cv::Mat f;
        sdm.convertTo(f, CV_32F);
        cv::max(f, 0.0, f);
        double hi = 0.0;
        cv::minMaxLoc(f, nullptr, &hi);
        f.convertTo(r.input, CV_8U, hi > 0.0 ? 255.0 / hi : 0.0);
    }
    cv::Mat gx, gy, magnitude;
    cv::Sobel(r.input, gx, CV_32F, 1, 0, 3);
    cv::Sobel(r.input, gy, CV_32F, 0, 1, 3);
    cv::magnitude(gx, gy, magnitude);
    double maxGradient = 0.0;
    cv::minMaxLoc(magnitude, nullptr, &maxGradient);
    timer.lap("gradient");

    const cv::Mat disk =
        p.roiDiskRadius > 0
            ? cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                        cv::Size(2 * p.roiDiskRadius + 1, 2 * p.roiDiskRadius + 1))
            : cv::Mat();
    const cv::Mat cross =
        p.roiCrossSize > 1
            ? cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(p.roiCrossSize, p.roiCrossSize))
            : cv::Mat();
    const int minArea = std::max(1, static_cast<int>(std::lround(p.roiMinArea * r.input.total())));

    if (maxGradient > 0.0) {
        // Step 3's adjustment: bisection of t_edge; too many ROIs -> raise it, too few -> lower.
        double lo = 0.0, hi = 1.0, t = p.tEdgeInitial;
        for (int k = 0; k < p.roiMaxIterations; ++k) {
            r.iterations.push_back(
                runPass(r.input, maxGradient, t, disk, cross, minArea, p, timer));
            const int count = r.iterations.back().count;
            if (count >= p.roiMin && count <= p.roiMax)
                break;
            if (count > p.roiMax) {
                lo = t;
            } else {
                hi = t;
            }
            t = 0.5 * (lo + hi);
        }
        int best = 0;
        for (int k = 1; k < static_cast<int>(r.iterations.size()); ++k) {
            const int dk =
                distanceToRange(r.iterations[static_cast<size_t>(k)].count, p.roiMin, p.roiMax);
            const int db =
                distanceToRange(r.iterations[static_cast<size_t>(best)].count, p.roiMin, p.roiMax);
            // Closer to the range wins; at equal distance prefer more ROIs (they are trimmed).
            if (dk < db || (dk == db && r.iterations[static_cast<size_t>(k)].count >
                                            r.iterations[static_cast<size_t>(best)].count)) {
                best = k;
            }
        }
        r.chosen = best;
        r.converged =
            distanceToRange(r.iterations[static_cast<size_t>(best)].count, p.roiMin, p.roiMax) == 0;
        r.selected =
            selectRois(r.iterations[static_cast<size_t>(best)].filled, r.input, minArea, p.roiMax);
    } else {
        r.selected = cv::Mat::zeros(r.input.size(), CV_8U);
    }
    timer.lap("select");

    // Step 4: back to the frame's resolution. The labels are given at the working size and
    // resized with nearest neighbour, so two ROIs never merge and an ROI never splits in two.
    cv::Mat labels32;
    const int n = cv::connectedComponents(r.selected, labels32, 8, CV_32S);
    if (n - 1 > 65535)
        throw Error(ErrorKind::Internal, "saliency: more than 65535 ROIs");
    cv::Mat workingLabels;
    labels32.convertTo(workingLabels, CV_16U);
    cv::resize(workingLabels, r.labels, frameSize, 0, 0, cv::INTER_NEAREST);
    r.filledFrame = r.labels > 0;
    cv::morphologyEx(r.filledFrame, r.perimeters, cv::MORPH_GRADIENT,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    r.perimeters &= r.filledFrame;
    cv::Mat saliencyFrame;
    cv::resize(r.input, saliencyFrame, frameSize, 0, 0, cv::INTER_LINEAR);
    std::vector<SalientRoi> rois(static_cast<size_t>(std::max(0, n - 1)));
    std::vector<cv::Point> lo(rois.size(), cv::Point(frameSize.width, frameSize.height));
    std::vector<cv::Point> hi(rois.size(), cv::Point(-1, -1));
    std::vector<double> sums(rois.size(), 0.0);
    for (int y = 0; y < r.labels.rows; ++y) {
        const unsigned short* l = r.labels.ptr<unsigned short>(y);
        const unsigned char* s = saliencyFrame.ptr<unsigned char>(y);
        for (int x = 0; x < r.labels.cols; ++x) {
            if (l[x] == 0)
                continue;
            const size_t i = static_cast<size_t>(l[x] - 1);
            ++rois[i].area;
            sums[i] += s[x];
            lo[i] = cv::Point(std::min(lo[i].x, x), std::min(lo[i].y, y));
            hi[i] = cv::Point(std::max(hi[i].x, x), std::max(hi[i].y, y));
        }
    }
    for (size_t i = 0; i < rois.size(); ++i) {
        SalientRoi roi = rois[i];
        if (roi.area == 0)
            continue;  // vanished when shrunk to a small frame
        roi.label = static_cast<int>(i) + 1;
        roi.box = cv::Rect(lo[i], hi[i] + cv::Point(1, 1));
        roi.meanSaliency = sums[i] / roi.area / 255.0;
        r.rois.push_back(roi);
    }
    timer.lap("frame_labels");
    return r;
}

}  // namespace srs
