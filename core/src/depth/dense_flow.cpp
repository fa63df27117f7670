#include "srs/depth/dense_flow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "srs/error.hpp"

namespace srs {
namespace {

/// Bilinear read of a CV_32FC2 field; false outside [0, w−1] × [0, h−1].
bool bilinear(const cv::Mat& field, float x, float y, cv::Point2f& out) {
    if (!(x >= 0.0f && y >= 0.0f && x <= static_cast<float>(field.cols - 1) &&
          y <= static_cast<float>(field.rows - 1)))
        return false;
    const int x0 = std::min(static_cast<int>(x), field.cols - 2 < 0 ? 0 : field.cols - 2);
    const int y0 = std::min(static_cast<int>(y), field.rows - 2 < 0 ? 0 : field.rows - 2);
    const int x1 = std::min(x0 + 1, field.cols - 1);
    const int y1 = std::min(y0 + 1, field.rows - 1);
    const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
    const auto& a = field.at<cv::Point2f>(y0, x0);
    const auto& b = field.at<cv::Point2f>(y0, x1);
    const auto& c = field.at<cv::Point2f>(y1, x0);
    const auto& d = field.at<cv::Point2f>(y1, x1);
    out = (a * (1 - ax) + b * ax) * (1 - ay) + (c * (1 - ax) + d * ax) * ay;
    return true;
}

float roundTripError(const DenseFlowField& field, float x1, float y1, cv::Point2f& forward) {
    if (!bilinear(field.forward, x1, y1, forward))
        return std::numeric_limits<float>::infinity();
    cv::Point2f back;
    if (!bilinear(field.backward, x1 + forward.x, y1 + forward.y, back))
        return std::numeric_limits<float>::infinity();
    return static_cast<float>(cv::norm(forward + back));
}

}  // namespace

cv::Mat denseFlowOneWay(const cv::Mat& from, const cv::Mat& to,
                        const DenseFlowParameters& parameters) {
    if (from.empty() || from.type() != CV_8UC1 || to.type() != CV_8UC1 || from.size() != to.size())
        throwBadInput("dense flow: two 8-bit grey frames of equal size are needed");
    if (parameters.preset < 0 || parameters.preset > 2)
        throwBadInput("depth.dense_flow_preset must be 0, 1 or 2");
    // One DIS per thread and settings, kept between calls: a fresh one spends
    // as long again allocating (and faulting in) its pyramid buffers as it
    // does computing (230 against 117 ms at 640x480). DIS starts every call
    // from zero flow, so reuse changes no value (tested).
    struct Cached {
        std::array<int, 5> settings{};
        cv::Ptr<cv::DISOpticalFlow> dis;
        std::uint64_t lastUse = 0;
    };
    // two: the forward and the backward flow may have different settings
    thread_local std::array<Cached, 2> cache;
    thread_local std::uint64_t calls = 0;
    const std::array<int, 5> settings{parameters.preset, parameters.finestScale,
                                      parameters.patchStride, parameters.descentIterations,
                                      parameters.refinementIterations};
    Cached* slot = nullptr;
    for (auto& c : cache)
        if (c.dis && c.settings == settings)
            slot = &c;
    if (slot == nullptr) {  // the least recently used one makes way
        slot = cache[0].lastUse <= cache[1].lastUse ? &cache[0] : &cache[1];
        slot->dis = cv::DISOpticalFlow::create(parameters.preset);
        if (parameters.finestScale >= 0)
            slot->dis->setFinestScale(parameters.finestScale);
        if (parameters.patchStride > 0)
            slot->dis->setPatchStride(parameters.patchStride);
        if (parameters.descentIterations > 0)
            slot->dis->setGradientDescentIterations(parameters.descentIterations);
        if (parameters.refinementIterations >= 0)
            slot->dis->setVariationalRefinementIterations(parameters.refinementIterations);
        slot->settings = settings;
    }
    slot->lastUse = ++calls;
    cv::DISOpticalFlow& dis = *slot->dis;
    cv::Mat flow;  // empty: DIS starts from zero flow
    // DIS wants continuous images
    dis.calc(from.isContinuous() ? from : from.clone(), to.isContinuous() ? to : to.clone(), flow);
    return flow;
}

DenseFlowParameters backwardFlowParameters(const DenseFlowParameters& parameters) {
    DenseFlowParameters b = parameters;
    if (parameters.backwardFinestScale != DenseFlowParameters::kSameAsForward)
        b.finestScale = parameters.backwardFinestScale;
    return b;
}

DenseFlowField computeDenseFlow(const cv::Mat& grey1, const cv::Mat& grey2,
                                const DenseFlowParameters& parameters) {
    return {denseFlowOneWay(grey1, grey2, parameters),
            denseFlowOneWay(grey2, grey1, backwardFlowParameters(parameters)), parameters};
}

cv::Mat forwardBackwardErrorMap(const DenseFlowField& field) {
    if (field.forward.empty() || field.forward.type() != CV_32FC2 ||
        field.backward.size() != field.forward.size() || field.backward.type() != CV_32FC2)
        throwBadInput("forward-backward error: two CV_32FC2 flow fields of equal size are needed");
    cv::Mat error(field.forward.size(), CV_32F);
    for (int y = 0; y < error.rows; ++y) {
        const auto* forward = field.forward.ptr<cv::Point2f>(y);
        auto* out = error.ptr<float>(y);
        for (int x = 0; x < error.cols; ++x) {
            cv::Point2f f = forward[x];
            out[x] = roundTripError(field, static_cast<float>(x), static_cast<float>(y), f);
        }
    }
    return error;
}

DenseFlowSample sampleDenseFlow(const DenseFlowField& field, float x1, float y1,
                                const DenseFlowParameters& parameters) {
    DenseFlowSample s;
    cv::Point2f forward;
    s.forwardBackwardError = roundTripError(field, x1, y1, forward);
    s.x2 = x1 + forward.x;
    s.y2 = y1 + forward.y;
    const auto tolerance = static_cast<float>(parameters.forwardBackwardTolerancePx);
    s.trusted = s.forwardBackwardError <= tolerance;
    if (!s.trusted || parameters.sampleRadius <= 0)
        return s;
    // the median of the trusted flows around it: a keypoint's own pixel can
    // sit on the other side of a depth edge from its patch
    std::vector<float> us, vs;
    const int r = parameters.sampleRadius;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            cv::Point2f f;
            if (roundTripError(field, x1 + static_cast<float>(dx), y1 + static_cast<float>(dy),
                               f) <= tolerance) {
                us.push_back(f.x);
                vs.push_back(f.y);
            }
        }
    const auto median = [](std::vector<float>& v) {
        const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
        std::nth_element(v.begin(), mid, v.end());
        return *mid;
    };
    s.x2 = x1 + median(us);
    s.y2 = y1 + median(vs);
    return s;
}

std::vector<DenseFlowSample> trackFlows(const cv::Mat& grey1, const cv::Mat& grey2,
                                        std::span<const FlowCorrespondence> flows,
                                        const TrackedFlowParameters& parameters) {
    std::vector<DenseFlowSample> out(flows.size());
    if (flows.empty())
        return out;
    std::vector<cv::Point2f> p1, p2;
    for (const auto& f : flows) {
        p1.emplace_back(f.x1, f.y1);
        p2.emplace_back(f.x2, f.y2);
    }
    const cv::Size window(parameters.window, parameters.window);
    const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
    std::vector<unsigned char> ok1, ok2;
    std::vector<float> error;
    cv::calcOpticalFlowPyrLK(grey1, grey2, p1, p2, ok1, error, window, parameters.levels, stop,
                             cv::OPTFLOW_USE_INITIAL_FLOW);
    std::vector<cv::Point2f> back = p1;
    cv::calcOpticalFlowPyrLK(grey2, grey1, p2, back, ok2, error, window, parameters.levels, stop,
                             cv::OPTFLOW_USE_INITIAL_FLOW);
    for (std::size_t i = 0; i < flows.size(); ++i) {
        auto& s = out[i];
        s.x2 = p2[i].x;
        s.y2 = p2[i].y;
        s.forwardBackwardError = ok1[i] && ok2[i] ? static_cast<float>(cv::norm(back[i] - p1[i]))
                                                  : std::numeric_limits<float>::infinity();
        s.trusted = s.forwardBackwardError <= parameters.forwardBackwardTolerancePx;
    }
    return out;
}

}  // namespace srs
