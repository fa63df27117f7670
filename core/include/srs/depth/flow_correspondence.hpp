#pragma once
// One epipolar-verified match between frame 1 and frame 2 (thesis sec 5.2.2):
// the input of the ordinal depth stage.
#include <cstdint>

namespace srs {

struct FlowCorrespondence {
    float x1 = 0, y1 = 0;             ///< keypoint position in frame 1, pixels
    float x2 = 0, y2 = 0;             ///< matched position in frame 2, pixels
    std::int32_t keypointIndex = -1;  ///< index back to the caller's frame-1 keypoint
};

}  // namespace srs
