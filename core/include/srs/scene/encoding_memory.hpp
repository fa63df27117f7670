#pragma once
// How much memory encoding a scene takes, estimated before any work from the frame size,
// the working size and the worker count, and refused above image.max_memory_mb (MiB; issue 19:
// a legal 50-megapixel pair would take about 25 GB). The model is fitted to peak RSS
// measured with /usr/bin/time on tiled Middlebury frames (docs/reliability.md, "Memory"),
// rounded up so that it overestimates every measurement:
//   bytes = 100 MiB + 24 B × (decoded frame pixels)
//         + workers × (250 B for a pair, 25 B for a single frame) × (working pixels per frame)
// with workers = features.threads resolved, at most 6 (3 channels × 2 frames run at once).
#include <cstdint>

#include <opencv2/core.hpp>

#include "srs/parameters.hpp"

namespace srs {

struct EncodingMemoryEstimate {
    std::int64_t bytes = 0;          ///< the estimated peak
    std::int64_t saliencyBytes = 0;  ///< of it, the saliency stage's (its own working size)
    cv::Size workingSize;            ///< the size the stages run at (features.working_long_side)
    int workers = 1;                 ///< the encoder's workers counted
};

/// The estimate for a frame of `frame` pixels (two of them when `pair`).
[[nodiscard]] EncodingMemoryEstimate estimateEncodingMemory(cv::Size frame, bool pair,
                                                            const Parameters& parameters);

/// Throws Error(BadInput) naming `what` (the frames), the estimate, image.max_memory_mb and
/// the ways out when the estimate exceeds it: features.working_long_side and fewer threads
/// when the frames' stages take the most, saliency's working size and ROI passes when that
/// stage does, or a larger cap.
void requireEncodingMemory(cv::Size frame, bool pair, const Parameters& parameters,
                           const std::string& what);

}  // namespace srs
