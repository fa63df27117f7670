#pragma once
// Detector repeatability and descriptor matching score under a known
// homography (Mikolajczyk et al., IJCV 65 2005), with circular regions.
#include <filesystem>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace srs {

/// A detected region: centre and radius in pixels.
struct ScaleRegion {
    double x = 0;
    double y = 0;
    double radius = 0;
};

/// Overlap error 1 - |A ∩ B| / |A ∪ B| of two circles (0: identical, 1: disjoint).
[[nodiscard]] double circleOverlapError(double r1, double r2, double centreDistance) noexcept;

/// Overlap error of region a (image 1) mapped by H against region b (image
/// 2): a becomes the circle at H(a) whose area is scaled by |det| of H's
/// Jacobian at a; both are then scaled so that the mapped a has radius 30 px
/// (the normalisation of Mikolajczyk et al. 2005, sec 4.1).
[[nodiscard]] double regionOverlapError(const ScaleRegion& a, const ScaleRegion& b,
                                        const cv::Matx33d& homography) noexcept;

struct RepeatabilityScore {
    int keypoints1 = 0;        ///< regions of image 1 whose centre maps inside image 2
    int keypoints2 = 0;        ///< regions of image 2 whose centre maps back inside image 1
    int correspondences = 0;   ///< one-to-one pairs with overlap error < the limit
    double repeatability = 0;  ///< correspondences / min(keypoints1, keypoints2)
    int matches = 0;           ///< descriptor matches between regions of the common part
    int correctMatches = 0;    ///< of them, pairs with overlap error < the limit
    double matchingScore = 0;  ///< correctMatches / min(keypoints1, keypoints2)
};

/// Scores one image pair. Correspondences are assigned one-to-one greedily in
/// increasing overlap error (ties: smaller index in image 1, then image 2).
/// `matches`: descriptor matches (index in regions1, index in regions2).
[[nodiscard]] RepeatabilityScore scoreRepeatability(const std::vector<ScaleRegion>& regions1,
                                                    const std::vector<ScaleRegion>& regions2,
                                                    const cv::Matx33d& homography, cv::Size size1,
                                                    cv::Size size2,
                                                    const std::vector<std::pair<int, int>>& matches,
                                                    double maxOverlapError = 0.4);

/// Reads a 3x3 homography: a text file of nine numbers (Oxford format) or an
/// OpenCV FileStorage .xml/.yml with one 3x3 matrix. Throws Error naming the file.
[[nodiscard]] cv::Matx33d readHomography(const std::filesystem::path& file);

}  // namespace srs
