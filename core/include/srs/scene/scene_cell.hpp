#pragma once
// The Scene matrix m_s (def 5.9) per colour channel and the Scene cell
// M_s = <m_s^H, m_s^S, m_s^V> (def 5.10): what the decision compares.
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/features/channel_keypoints.hpp"
#include "srs/parameters/depth_parameters.hpp"
#include "srs/parameters/feature_parameters.hpp"
#include "srs/variant.hpp"

namespace srs {

/// The localisation part of a salient-SURF keypoint (def 5.7): a Scene matrix
/// row without its descriptor. Coordinates are in f1's pixels.
struct SceneKeypoint {
    float x = 0, y = 0;  ///< sub-pixel position in f1
    float dProx = 0;  ///< ordinal proximity d_prox (eq 5.6); 0 when the cell has no depth, NaN when
                      ///< this keypoint's is unknown
    float scale = 0;  ///< SURF scale s
    float strength = 0;         ///< determinant-of-Hessian response
    float orientation = 0;      ///< radians
    std::int8_t laplacian = 0;  ///< sign of the Laplacian (+1 / -1)

    friend bool operator==(const SceneKeypoint&, const SceneKeypoint&) = default;
};

/// m_s for one channel: N_d rows of [x y d_prox scale strength orientation laplacian desc(64)].
struct SceneMatrix {
    std::vector<SceneKeypoint> keypoints;
    cv::Mat descriptors;  ///< N_d x 64, CV_32F, unit rows (empty when N_d = 0)

    [[nodiscard]] std::size_t size() const { return keypoints.size(); }
    /// The thesis's N_d x 71 matrix (CV_32F) for inspection and export.
    [[nodiscard]] cv::Mat asMatrix() const;
};

struct SceneCell {
    std::array<SceneMatrix, 3> channels;  ///< indexed by Channel: H, S, V
    bool hasDepth = true;                 ///< false for a single-frame scene: z unavailable
    bool greyscale = false;               ///< only V was encoded (H and S are empty)
    cv::Size frameSize;                   ///< f1's size in pixels (keypoints are in these)
    cv::Size workingSize;                 ///< the size it was encoded at (working_long_side)
    /// The camera's sideways motion the depth was measured with (Right: the thesis's f1, f2
    /// order; Left: frames in the other order); Auto when the cell has no depth.
    SidewaysMotion motion = SidewaysMotion::Auto;
    /// How the descriptors are kept (features.descriptor_storage): their values are
    /// already rounded to it, and the .srsc file stores them so.
    DescriptorStorage descriptorStorage = DescriptorStorage::Float32;
    std::uint64_t parametersHash = 0;   ///< encodingHash of the parameters used
    std::string parametersJson;         ///< the parameters used (toJson)
    std::vector<std::string> warnings;  ///< encoder warnings (identical frames, ...)

    [[nodiscard]] const SceneMatrix& channel(Channel c) const {
        return channels[static_cast<std::size_t>(c)];
    }
    [[nodiscard]] SceneMatrix& channel(Channel c) { return channels[static_cast<std::size_t>(c)]; }
    /// N_1d: salient-SURF keypoints over the channels of the mask (eq 6.4).
    [[nodiscard]] std::size_t keypointCount(const ChannelMask& mask = {true, true, true}) const;
};

/// Rounds descriptors (N x 64, CV_32F) in place to what `storage` keeps: float16
/// (IEEE half, round to nearest even) or int8 (round(x · 127), clamped to ±127, / 127).
void roundDescriptors(cv::Mat& descriptors, DescriptorStorage storage);

/// One channel of a Scene cell as SURF keypoints (x, y, scale, strength,
/// orientation, Laplacian; no descriptors), e.g. for drawChannelKeypoints.
[[nodiscard]] ChannelKeypoints channelKeypointsOf(const SceneCell& cell, Channel channel);

/// Exact equality, descriptors compared bit for bit.
[[nodiscard]] bool identical(const SceneCell& a, const SceneCell& b);

/// The same rows, field by field, floats by their bits: a NaN d_prox (depth
/// unknown) equals itself, which operator== does not give.
[[nodiscard]] bool identicalKeypoints(const std::vector<SceneKeypoint>& a,
                                      const std::vector<SceneKeypoint>& b);

}  // namespace srs
