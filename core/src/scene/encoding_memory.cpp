#include "srs/scene/encoding_memory.hpp"

#include <algorithm>
#include <cstdio>

#include "srs/error.hpp"
#include "srs/features/surf.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {

namespace {

constexpr std::int64_t kMiB = 1024 * 1024;
constexpr std::int64_t kBaseBytes = 100 * kMiB;           // the program, OpenCV, the pools
constexpr std::int64_t kDecodedBytesPerPixel = 24;        // the decoded frames and their copies
constexpr std::int64_t kPairBytesPerWorkingPixel = 250;   // per worker: SURF, dense flow
constexpr std::int64_t kSingleBytesPerWorkingPixel = 25;  // per worker: SURF
constexpr int kMaxConcurrentTasks = 6;                    // 3 channels × 2 frames
// the saliency stage, per pixel of its own working size (saliency.working_width × height):
// its pyramids and maps, and at worst one edge, dilated, filled and selected mask per ROI
// pass (saliency.roi_max_iterations), which the result keeps for the Inspector
constexpr std::int64_t kSaliencyBytesPerPixel = 140;
constexpr std::int64_t kRoiPassBytesPerPixel = 4;

std::string gigabytes(std::int64_t bytes) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f GiB", static_cast<double>(bytes) / (1024.0 * kMiB));
    return b;
}

}  // namespace

EncodingMemoryEstimate estimateEncodingMemory(cv::Size frame, bool pair,
                                              const Parameters& parameters) {
    EncodingMemoryEstimate e;
    e.workingSize = workingSizeFor(frame, parameters.features.workingLongSide);
    e.workers = std::clamp(resolveThreadCount(parameters.features.threads), 1, kMaxConcurrentTasks);
    const std::int64_t frames = pair ? 2 : 1;
    const std::int64_t decoded = frames * static_cast<std::int64_t>(frame.width) * frame.height;
    const std::int64_t working =
        static_cast<std::int64_t>(e.workingSize.width) * e.workingSize.height;
    const std::int64_t saliency = static_cast<std::int64_t>(parameters.saliency.workingWidth) *
                                  parameters.saliency.workingHeight;
    e.saliencyBytes = saliency * (kSaliencyBytesPerPixel +
                                  kRoiPassBytesPerPixel * parameters.saliency.roiMaxIterations);
    e.bytes =
        kBaseBytes + kDecodedBytesPerPixel * decoded +
        e.workers * (pair ? kPairBytesPerWorkingPixel : kSingleBytesPerWorkingPixel) * working +
        e.saliencyBytes;
    return e;
}

void requireEncodingMemory(cv::Size frame, bool pair, const Parameters& parameters,
                           const std::string& what) {
    const auto e = estimateEncodingMemory(frame, pair, parameters);
    const std::int64_t cap = static_cast<std::int64_t>(parameters.image.maxMemoryMb) * kMiB;
    if (e.bytes <= cap)
        return;
    const auto& s = parameters.saliency;
    const bool saliencyMost = 2 * e.saliencyBytes > e.bytes;
    throwBadInput(
        what + ": encoding " + (pair ? "this pair" : "this frame") + " at " +
        std::to_string(e.workingSize.width) + "x" + std::to_string(e.workingSize.height) +
        " with " + std::to_string(e.workers) + (e.workers == 1 ? " worker" : " workers") +
        " would take about " + gigabytes(e.bytes) +
        (saliencyMost ? " (" + gigabytes(e.saliencyBytes) + " of it saliency at " +
                            std::to_string(s.workingWidth) + "x" + std::to_string(s.workingHeight) +
                            " with up to " + std::to_string(s.roiMaxIterations) + " ROI passes)"
                      : std::string()) +
        ", more than image.max_memory_mb = " + std::to_string(parameters.image.maxMemoryMb) +
        " allows; " +
        (saliencyMost ? "lower saliency.working_width and working_height (the thesis: 512x384) "
                        "or saliency.roi_max_iterations"
                      : "set features.working_long_side (resources/params/real_photos.json "
                        "has 640) or fewer features.threads") +
        ", or raise image.max_memory_mb");
}

}  // namespace srs
