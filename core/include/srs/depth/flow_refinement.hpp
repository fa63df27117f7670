#pragma once
// Sub-pixel refinement of f1→f2 flows along the epipolar line (the project's
// addition to thesis sec 5.2.2, docs/depth.md "Flow refinement"). The SURF
// keypoints of f1 and f2 are localised independently, to a fraction of their
// scale; their difference u = x1 − x2 carries both errors, and with the narrow
// disparity ranges of real scenes that noise reorders depths. Here a patch of
// f1 around the keypoint is compared by zero-mean normalised cross-correlation
// (ZNCC) with patches of f2 along the horizontal through the matched point,
// within ±search px of it; the best offset, refined by a parabola through its
// neighbours, gives x2. A best ZNCC below minCorrelation marks the flow as a
// mismatch. Optionally (iterations > 0) x2 and y2 are then aligned together
// by Gauss-Newton steps on the patch, which removes the parabola's bias and
// the x error an imprecise y2 causes on oblique texture.
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "srs/depth/flow_correspondence.hpp"

namespace srs {

struct FlowRefinementParameters {
    int radius = 5;               ///< patch half-size: (2r+1)² pixels; 0 turns refinement off
    int searchPx = 3;             ///< offsets −search..search around the matched x2
    double minCorrelation = 0.8;  ///< best ZNCC below this: a mismatch
    /// Gauss-Newton steps of a 2-D sub-pixel alignment (x2 and y2, with gain
    /// and offset) from the ZNCC peak; 0: the parabola through the peak only.
    int iterations = 0;
    /// The given y2 is trusted (the caller took it from elsewhere, e.g. the
    /// neighbouring flows): the alignment moves x2 only.
    bool fixedRow = false;
};

struct RefinedFlows {
    std::vector<FlowCorrespondence> flows;  ///< x2 refined (and y2 with iterations > 0)
    std::vector<float> correlation;       ///< best ZNCC per flow (NaN: patch off the frame or flat)
    std::vector<unsigned char> accepted;  ///< best ZNCC ≥ minCorrelation
};

/// `grey1`, `grey2`: CV_32F single-channel frames of equal size. Flows whose
/// patch leaves a frame or whose f1 patch is flat keep their x2 and are
/// accepted (nothing to refine them with).
[[nodiscard]] RefinedFlows refineFlows(const cv::Mat& grey1, const cv::Mat& grey2,
                                       std::span<const FlowCorrespondence> flows,
                                       const FlowRefinementParameters& parameters);

}  // namespace srs
