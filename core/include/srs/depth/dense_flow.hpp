#pragma once
// Dense optical flow of the sideways frame pair, read at the salient keypoints
// (issue 20; docs/depth.md "Dense flow"). The thesis obtains depth from the
// optical flow of the keypoints (sec 5.2.2-5.2.3) and measures it by matching
// SURF keypoints of f1 and f2; their independent localisation and the
// mismatches along the horizontal epipolar line are what reorder the depths.
// Here OpenCV's DIS optical flow (Kroeger et al. 2016) is computed f1→f2 and
// f2→f1 over the whole frame, and a keypoint's flow is the forward flow at its
// f1 position. The flow is trusted only when it comes back: the backward flow
// at the end point must undo it within a tolerance (a forward-backward check,
// which fails at occlusions and on textureless or repetitive surfaces).
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "srs/depth/flow_correspondence.hpp"

namespace srs {

struct DenseFlowParameters {
    /// DIS preset: 0 ultrafast, 1 fast, 2 medium (cv::DISOpticalFlow::PRESET_*).
    int preset = 2;
    /// The finest pyramid level DIS estimates (0: full resolution; -1: the preset's own,
    /// 1 for medium, 2 for fast and ultrafast).
    int finestScale = 0;
    int patchStride = -1;           ///< px between DIS patches; -1: the preset's (3 for medium)
    int descentIterations = -1;     ///< DIS gradient-descent steps per patch; -1: the preset's
    int refinementIterations = -1;  ///< DIS variational refinement steps; -1: the preset's
    /// The finest level of the f2 → f1 flow, which only checks the forward one
    /// (a coarser one costs a quarter per level); kSameAsForward: finestScale.
    int backwardFinestScale = kSameAsForward;
    static constexpr int kSameAsForward = -2;
    /// |forward(p) + backward(p + forward(p))| above this many pixels: not trusted.
    double forwardBackwardTolerancePx = 0.5;
    /// The flow's value is taken as the median over the (2r+1)² pixels around
    /// the keypoint whose own forward-backward check passes; 0: the keypoint's pixel only.
    int sampleRadius = 0;
};

/// The dense flow of a pair, both ways (CV_32FC2, (dx, dy) per pixel of the source frame).
struct DenseFlowField {
    cv::Mat forward;   ///< f1 → f2, at f1's pixels
    cv::Mat backward;  ///< f2 → f1, at f2's pixels (at full size whatever its finest level)
    DenseFlowParameters parameters;  ///< what it was computed and is checked with
};

/// The settings of the f2 → f1 flow: `parameters` with backwardFinestScale as the finest level.
[[nodiscard]] DenseFlowParameters backwardFlowParameters(const DenseFlowParameters& parameters);

/// grey1, grey2: CV_8U single-channel frames of equal size. Deterministic (DIS
/// runs the same arithmetic whatever the thread count).
[[nodiscard]] DenseFlowField computeDenseFlow(const cv::Mat& grey1, const cv::Mat& grey2,
                                              const DenseFlowParameters& parameters);

/// One direction of it: DIS from `from` to `to` (CV_32FC2, at `from`'s pixels).
[[nodiscard]] cv::Mat denseFlowOneWay(const cv::Mat& from, const cv::Mat& to,
                                      const DenseFlowParameters& parameters);

/// The forward-backward error of every f1 pixel p, |forward(p) + backward(p + forward(p))|
/// in px (CV_32F, f1's size), as sampleDenseFlow reads it at one position (bilinear);
/// +inf where p + forward(p) leaves the frame. What the studio shows as the dense
/// flow's check (docs/depth.md).
[[nodiscard]] cv::Mat forwardBackwardErrorMap(const DenseFlowField& field);

/// The dense flow read at one f1 position.
struct DenseFlowSample {
    float x2 = 0, y2 = 0;            ///< the end point in f2
    float forwardBackwardError = 0;  ///< px; at the sample position (bilinear)
    bool trusted = false;            ///< inside the frame and within the tolerance
};

[[nodiscard]] DenseFlowSample sampleDenseFlow(const DenseFlowField& field, float x1, float y1,
                                              const DenseFlowParameters& parameters);

/// Pyramidal Lucas-Kanade (cv::calcOpticalFlowPyrLK) from each f1 position,
/// started at its given f2 position, then back from where it arrived: `trusted`
/// when LK converged both ways and the round trip ends within
/// forwardBackwardTolerancePx of the start.
struct TrackedFlowParameters {
    int window = 21;  ///< LK window side (px)
    int levels = 3;   ///< pyramid levels above the frame
    double forwardBackwardTolerancePx = 0.5;
};
[[nodiscard]] std::vector<DenseFlowSample> trackFlows(const cv::Mat& grey1, const cv::Mat& grey2,
                                                      std::span<const FlowCorrespondence> flows,
                                                      const TrackedFlowParameters& parameters);

}  // namespace srs
