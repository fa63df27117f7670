#pragma once
// Epipolar verification (thesis sec 5.2.2): RANSAC on the normalised
// eight-point fundamental matrix (Hartley 1997); matches consistent with the
// epipolar geometry are "epipolar-verified".
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/parameters/feature_parameters.hpp"

namespace srs {

struct EpipolarResult {
    bool ransacRan = false;     ///< false: fewer matches than ransac_min_points (or degenerate)
    std::string skippedReason;  ///< why RANSAC did not run (empty when it ran)
    std::vector<unsigned char> inliers;  ///< per input pair: 1 = epipolar-verified
    int inlierCount = 0;
    cv::Matx33d fundamental = cv::Matx33d::zeros();  ///< F (pixels): x2ᵀ F x1 = 0, |F| = 1
    std::vector<int> inliersPerRun;                  ///< best inlier count of each run
    std::vector<int> trialsPerRun;                   ///< trials each run used (adaptive stop)
    int bestRun = -1;
    std::uint64_t seed = 0;
};

/// RANSAC verification of point correspondences points1[i] <-> points2[i].
/// features.ransac_runs independent runs (run r seeded from `seed` and r), each
/// drawing features.ransac_points_per_trial distinct pairs per trial (at most
/// ransac_max_trials, fewer once 99% confidence is reached), fitting F by the
/// normalised eight-point least squares with rank 2 enforced; a pair is an
/// inlier when its squared Sampson distance, in Hartley-normalised coordinates
/// (mean distance √2 from the centroid), is below features.ransac_tolerance.
/// The run with most inliers wins (ties: the earlier run); F is refitted on its
/// inliers. Fewer than features.ransac_min_points pairs: RANSAC is skipped and
/// every pair is marked per features.ransac_below_minimum (drop: 0, keep: 1).
/// Deterministic for a seed; thread-safe (no global state).
/// Throws Error(BadInput) when the two lists differ in length or hold non-finite values.
[[nodiscard]] EpipolarResult verifyEpipolar(const std::vector<cv::Point2f>& points1,
                                            const std::vector<cv::Point2f>& points2,
                                            const FeatureParameters& params, std::uint64_t seed);

/// The same on the pairs with kept[i] != 0 only (a similarity vote's matches): those are
/// verified as above, in their order, and `inliers` has one entry per input pair, 0 for
/// the pairs left out. Throws Error(BadInput) when kept is not one entry per pair.
[[nodiscard]] EpipolarResult verifyEpipolar(const std::vector<cv::Point2f>& points1,
                                            const std::vector<cv::Point2f>& points2,
                                            const std::vector<unsigned char>& kept,
                                            const FeatureParameters& params, std::uint64_t seed);

/// Squared Sampson distance of x2ᵀ F x1 = 0 for one pair (any coordinates F is expressed in).
[[nodiscard]] double sampsonDistanceSquared(const cv::Matx33d& f, const cv::Point2d& p1,
                                            const cv::Point2d& p2) noexcept;

}  // namespace srs
