#pragma once
// Composite features C_f (def 4.6, Fig 4.2-4.3): intensity, opponent colour with colour
// constancy, Gabor orientations and long edges, all at the working size.
#include <array>
#include <opencv2/core.hpp>

#include "srs/parameters/saliency_parameters.hpp"

namespace srs {

/// C_int: (R + G + B) / 3 in [0, 1] (CV_32F) from an 8-bit BGR image.
[[nodiscard]] cv::Mat intensityFeature(const cv::Mat& bgr);

/// Opponent colour from normalised (chromaticity) r, g, b = R/(R+G+B)... (Itti 1998).
struct OpponentColour {
    cv::Mat r, g, b;                   ///< chromaticity, 0 where the intensity is below threshold
    cv::Mat red, green, blue, yellow;  ///< R', G', B', Y', clamped at 0
    cv::Mat redGreen;                  ///< RG = R' - G'
    cv::Mat blueYellow;                ///< BY = B' - Y'
    cv::Mat composite;                 ///< C_col for display: (|RG| + |BY|) / 2
};
[[nodiscard]] OpponentColour opponentColourFeature(const cv::Mat& bgr, const cv::Mat& intensity,
                                                   double intensityThreshold);

/// C_ort: |even Gabor * C_int| for θ = 0, 45, 90, 135 degrees (θ is the direction of the
/// kernel's wave vector, so θ = 0 responds to vertical structures).
struct OrientationFeature {
    std::array<cv::Mat, 4> responses;
    cv::Mat composite;  ///< for display: the mean of the four responses
    static constexpr std::array<int, 4> kDegrees{0, 45, 90, 135};
};
[[nodiscard]] OrientationFeature orientationFeature(const cv::Mat& intensity,
                                                    const SaliencyParameters& p);

/// C_edge (sec 4.2): Canny on the 8-bit intensity; only 8-connected edges with at least
/// longEdgeMinLength pixels are kept.
struct LongEdgeFeature {
    cv::Mat canny;      ///< every Canny edge (CV_8U, 0/255)
    cv::Mat longEdges;  ///< kept edges (CV_8U, 0/255)
    cv::Mat composite;  ///< C_edge: longEdges as CV_32F 0/1
    int edgeCount = 0;
    int longEdgeCount = 0;
};
[[nodiscard]] LongEdgeFeature longEdgeFeature(const cv::Mat& intensity,
                                              const SaliencyParameters& p);

}  // namespace srs
