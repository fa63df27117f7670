// SURF detect-and-describe pipeline: integral image, Fast-Hessian, cap,
// orientation and descriptor (Bay et al. 2008).
#include "srs/features/surf.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "fast_hessian.hpp"
#include "srs/error.hpp"
#include "srs/features/keypoint_cap.hpp"
#include "srs/parallel_for.hpp"
#include "srs/stage_timer.hpp"

namespace srs {
namespace {

constexpr int kKeypointsPerTask = 64;

IntegralImage& callerIntegralImage() {
    thread_local IntegralImage integral;
    return integral;
}

}  // namespace

int resolveThreadCount(int requested) noexcept {
    if (requested > 0) {
        return requested;
    }
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

SurfResult detectAndDescribe(const cv::Mat& image, const FeatureParameters& params,
                             const cv::Mat& mask) {
    if (!image.empty() && image.type() != CV_8UC1) {
        throwBadInput("SURF: expected a one-channel 8-bit image, got " +
                      std::to_string(image.channels()) + " channel(s) of depth " +
                      std::to_string(image.depth()));
    }
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != image.size())) {
        throwBadInput("SURF: the mask must be 8-bit, one channel and of the image size (" +
                      std::to_string(image.cols) + "x" + std::to_string(image.rows) + "), got " +
                      std::to_string(mask.cols) + "x" + std::to_string(mask.rows) + " of type " +
                      std::to_string(mask.type()));
    }
    if (params.surfOctaves < 1 || params.surfLayers < 3 || params.surfInitialSampling < 1) {
        throwBadInput(
            "SURF: features.surf_octaves must be >= 1, surf_layers >= 3 and "
            "surf_initial_sampling >= 1");
    }
    SurfResult result;
    result.threadsUsed = resolveThreadCount(params.threads);
    result.descriptors = cv::Mat(0, kSurfDescriptorSize, CV_32F);
    if (image.empty()) {
        return result;
    }
    const auto detectStart = std::chrono::steady_clock::now();
    // Per calling thread and reused: fresh memory costs page faults every call.
    // (A reference, so that the worker threads below use this thread's table.)
    IntegralImage& integral = callerIntegralImage();
    integral.assign(image);
    // surf_min_keypoints: detect down to the lower threshold, then keep those
    // above the threshold or, if they are too few, the strongest up to the minimum.
    const bool makeUp =
        params.surfMinKeypoints > 0 && params.surfMinThreshold < params.surfHessianThreshold;
    FeatureParameters detectParams = params;
    if (makeUp)
        detectParams.surfHessianThreshold = params.surfMinThreshold;
    detail::FastHessianDetections detections =
        detail::detectFastHessian(integral, detectParams, mask, result.threadsUsed);
    result.candidates = detections.candidates;
    result.rejectedByInterpolation = detections.rejectedByInterpolation;
    result.rejectedByMask = detections.rejectedByMask;
    std::vector<SurfKeypoint>& keypoints = detections.keypoints;
    if (makeUp) {
        const auto above = static_cast<std::size_t>(std::count_if(
            keypoints.begin(), keypoints.end(),
            [&](const SurfKeypoint& k) { return k.response > params.surfHessianThreshold; }));
        const std::size_t keep = std::min(
            keypoints.size(), std::max(above, static_cast<std::size_t>(params.surfMinKeypoints)));
        keepStrongestKeypoints(keypoints, keep);
        result.addedBelowThreshold = static_cast<int>(keep - above);
    }

    // The cap: the strongest, or those covering the frame.
    if (params.surfMaxKeypoints > 0 &&
        static_cast<int>(keypoints.size()) > params.surfMaxKeypoints) {
        const std::size_t before = keypoints.size();
        if (params.surfCapSelection == CapSelection::Covering)
            keepCoveringKeypoints(keypoints, static_cast<std::size_t>(params.surfMaxKeypoints));
        else
            keepStrongestKeypoints(keypoints, static_cast<std::size_t>(params.surfMaxKeypoints));
        result.droppedByCap = static_cast<int>(before - keypoints.size());
    }
    result.detectMilliseconds = millisecondsSince(detectStart);

    const auto describeStart = std::chrono::steady_clock::now();
    const int count = static_cast<int>(keypoints.size());
    result.descriptors = cv::Mat(count, kSurfDescriptorSize, CV_32F);
    const int tasks = (count + kKeypointsPerTask - 1) / kKeypointsPerTask;
    detail::parallelFor(tasks, result.threadsUsed, [&](int t) {
        const int end = std::min(count, (t + 1) * kKeypointsPerTask);
        for (int i = t * kKeypointsPerTask; i < end; ++i) {
            SurfKeypoint& kp = keypoints[i];
            kp.orientation =
                params.surfUpright ? 0.0F : surfOrientation(integral, kp.x, kp.y, kp.scale);
            const auto d = surfDescriptor(integral, kp.x, kp.y, kp.scale, kp.orientation);
            std::copy(d.begin(), d.end(), result.descriptors.ptr<float>(i));
        }
    });
    result.keypoints = std::move(keypoints);
    result.describeMilliseconds = millisecondsSince(describeStart);
    return result;
}

}  // namespace srs
