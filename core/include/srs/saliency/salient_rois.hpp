#pragma once
// Salient ROIs from the depth-weighted saliency map (thesis sec 4.5, Fig 4.10).
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/parameters/saliency_parameters.hpp"

namespace srs {

/// One pass of steps 1-3 with one t_edge.
struct RoiIteration {
    double tEdge = 0.0;
    double cannyLow = 0.0, cannyHigh = 0.0;  ///< the thresholds in Sobel units
    int count = 0;                           ///< ROIs counted (area >= roiMinArea)
    cv::Mat edges;                           ///< step 1: Canny of S_dm (CV_8U)
    cv::Mat dilated;                         ///< step 2: dilated with a disk, then a cross
    cv::Mat filled;                          ///< step 3: holes filled
};

struct SalientRoi {
    int label = 0;              ///< value in L_m
    cv::Rect box;               ///< at the frame's resolution
    int area = 0;               ///< pixels at the frame's resolution
    double meanSaliency = 0.0;  ///< mean S_dm inside
};

struct RoiResult {
    cv::Mat input;                         ///< S_dm as 8 bits at the working size
    std::vector<RoiIteration> iterations;  ///< in order; t_edge sequence = their tEdge
    int chosen = -1;                       ///< iteration whose mask was kept
    bool converged = false;                ///< its count was within [N_roi_min, N_roi_max]
    cv::Mat selected;     ///< the chosen filled mask after dropping small / surplus ROIs (working)
    cv::Mat filledFrame;  ///< step 4: resized to the frame (CV_8U)
    cv::Mat perimeters;   ///< step 4: the ROI outlines at the frame's resolution (CV_8U)
    cv::Mat labels;       ///< L_m: CV_16U, 0 = background, 1..N the ROIs
    std::vector<SalientRoi> rois;
    std::map<std::string, double> timingMs;  ///< per step, wall clock, summed over passes

    [[nodiscard]] std::vector<double> tEdgeSequence() const;
};

/// Extracts the salient ROIs of `sdm` (one channel, any depth, working size) for a frame of
/// `frameSize`. t_edge moves by bisection in [0, 1] until the count lies in
/// [N_roi_min, N_roi_max] or roiMaxIterations passes were made; then the pass closest to the
/// range is kept, and if it has more than N_roi_max ROIs only the N_roi_max with the largest
/// saliency mass stay. A flat map gives no ROI.
[[nodiscard]] RoiResult extractSalientRois(const cv::Mat& sdm, cv::Size frameSize,
                                           const SaliencyParameters& p);

}  // namespace srs
