#pragma once
// The skyline composite feature (sec 4.3, Fig 4.4).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/parameters/saliency_parameters.hpp"

namespace srs {

struct SkylineResult {
    bool found = false;
    std::string reason;               ///< why no skyline was accepted ("" when found)
    std::vector<cv::Point> polyline;  ///< (x, y) at the working size, sky columns only
    std::vector<int> rowPerColumn;    ///< skyline row per column, -1 where no sky
    cv::Mat textureMask;              ///< dilated Canny edges (CV_8U)
    cv::Mat skyMask;                  ///< pixels above the skyline (CV_8U), empty-ish if none
    cv::Mat composite;                ///< C_sky: the skyline drawn as 1 (CV_32F); zeros if none
    double skyColumnFraction = 0.0;
    double skyIntensity = 0.0, groundIntensity = 0.0;
    double skyBlueness = 0.0, groundBlueness = 0.0;
    double skyEdgeDensity = 0.0, groundEdgeDensity = 0.0;
};

/// Detects the skyline of a working-size frame: sky is in the top of the frame, brighter,
/// bluer and less textured than the ground. Per column the sky is the edge-free run from the
/// top (Canny edges dilated); the skyline row is then refined to the strongest drop in
/// luminosity plus blueness near that texture boundary, and median-smoothed over columns.
/// `bgr` CV_8UC3, `intensity` CV_32F [0,1], `canny` CV_8U edges, all the same size.
[[nodiscard]] SkylineResult detectSkyline(const cv::Mat& bgr, const cv::Mat& intensity,
                                          const cv::Mat& canny, const SaliencyParameters& p);

}  // namespace srs
