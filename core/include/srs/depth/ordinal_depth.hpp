#pragma once
// Ordinal depth from a sideways frame pair (thesis sec 5.2.2-5.2.3, App. B):
// epipolar-verified correspondences -> flow (eq 5.4) -> Z_ord (eq 5.5) ->
// normalised depth in [1, Z_max] -> d_prox (eq 5.6) -> AHC layers -> D_prox and
// D̂_prox (eq 5.7). docs/depth.md explains the sign convention and the choices.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/depth/flow_correspondence.hpp"
#include "srs/parameters/depth_parameters.hpp"

namespace srs {

/// What happened to one correspondence.
enum class FlowStatus {
    Kept,                ///< has a depth and a d_prox
    InvalidCoordinates,  ///< not finite, or frame-1 position outside the frame
    FlowAboveMaximum,    ///< |(u, v)| > max_flow_fraction x frame width (sec 5.2.2)
    WrongDirection,      ///< moves against the camera motion by more than min_flow_px
    NoDisplacement,      ///< |horizontal flow| <= min_flow_px: at infinity, or no motion
    BeyondZMax,          ///< normalised depth above Z_max (flow below u_near / Z_max)
};
[[nodiscard]] std::string_view toString(FlowStatus status);

struct DroppedCorrespondence {
    std::size_t correspondence = 0;  ///< index into the input span
    FlowStatus reason = FlowStatus::Kept;
};

/// Every intermediate of the stage. Per-correspondence vectors are aligned with
/// the input span; entries of dropped correspondences are NaN (labels: -1).
struct OrdinalDepthResult {
    cv::Size frameSize;
    std::vector<cv::Point2f> flows;  ///< (u, v) = (x1 - x2, y1 - y2), eq 5.4
    /// s (u - ω_y f), s = +1 for a camera moving right: the depth-bearing
    /// horizontal flow, positive for a correspondence moving the expected way.
    std::vector<double> parallax;
    std::vector<FlowStatus> status;
    std::vector<DroppedCorrespondence> dropped;  ///< the non-kept ones, in input order
    std::vector<std::size_t> kept;               ///< input indices of the kept ones
    std::vector<double> depth;                   ///< Z_ord = f / parallax (eq 5.5), in baselines
    std::vector<double> normalisedDepth;         ///< Z_ord / nearest Z_ord, in [1, Z_max]
    std::vector<double> proximity;               ///< d_prox = 1 / normalised depth (eq 5.6), (0, 1]
    std::vector<double> proximityAfterAhc;       ///< d_prox replaced by its cluster's mode (5.2.3)
    std::vector<int> clusterLabels;     ///< AHC layer, 0 = farthest .. clusterCount-1 = nearest
    std::vector<double> clusterValues;  ///< the mode (half-sample mode) of each layer
    std::vector<int> clusterSizes;
    int clusterCount = 0;     ///< N_clust actually used
    double nearestDepth = 0;  ///< smallest Z_ord among the usable flows (normalisation unit)
    double maxFlowPx = 0;     ///< the flow ceiling used, pixels
    /// The camera's sideways motion used: the parameter's, or with camera_moves_right = auto
    /// the sign of the median horizontal flow; Auto when that was ambiguous (then no flow is
    /// kept: no depth).
    SidewaysMotion motion = SidewaysMotion::Right;
    /// camera_moves_right = auto: the vertical flow dominates (median |v| > median |u|), so the
    /// pair is not a sideways one and has no depth (motion stays Auto). With a fixed direction
    /// (the thesis's) the depth still comes from the horizontal flow, with a warning.
    bool verticalMotion = false;
    cv::Mat sparseProximity;  ///< D_prox, CV_32F frameSize, 0 where no keypoint
    cv::Mat denseProximity;   ///< D̂_prox, CV_32F frameSize, in (0, 1], nearer = larger
    std::vector<std::string> warnings;

    [[nodiscard]] bool hasDepth() const { return !kept.empty(); }
};

/// The whole stage. Bad frame size or parameters throw Error(BadInput) naming
/// the key; every problem of the data itself (no correspondences, identical or
/// swapped frames, vertical motion, ...) is a warning in the result, never an
/// exception. Deterministic: no randomness, bit-identical for any thread count.
[[nodiscard]] OrdinalDepthResult estimateOrdinalDepth(
    std::span<const FlowCorrespondence> correspondences, cv::Size frameSize,
    const DepthParameters& parameters);

}  // namespace srs
