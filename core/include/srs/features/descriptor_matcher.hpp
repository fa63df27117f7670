#pragma once
// The thesis's one-to-one descriptor matcher (sec 5.1.3, eq 5.2-5.3): the dot
// product matrix m_dotp = Desc1 · Desc2ᵀ, angles θ = arccos(m_dotp), pairs
// that are the best of their row AND of their column (Pilu's mutual-maximum
// search, Fig 5.3), accepted when θ_best / θ_second < d_ratio (eq 5.1).
#include <vector>

#include <opencv2/core.hpp>

namespace srs {

struct DescriptorMatch {
    int index1 = 0;     ///< row of Desc1
    int index2 = 0;     ///< row of Desc2
    double theta1 = 0;  ///< θ of the best column of row index1 (= this pair), radians
    double theta2 = 0;  ///< θ of the second-best column of that row
};

struct MatchResult {
    std::vector<DescriptorMatch> matches;  ///< accepted pairs, in increasing index1
    int mutualBest = 0;                    ///< pairs best in row and column, before the ratio test
    int rows1 = 0;                         ///< descriptors in each set
    int rows2 = 0;
    double dRatio = 0;
};

/// Matches two descriptor sets (N1 x D and N2 x D, CV_32F; rows need not be
/// exactly unit length). The dot products come from a float GEMM (Eigen);
/// every entry that could be a row's best, second best or a column's best
/// within the GEMM's rounding bound is re-evaluated exactly (float products
/// summed in double, in index order), so the result equals
/// matchDescriptorsBruteForce exactly. Ties go to the smaller index. A row
/// needs a second-best with θ2 > 0, so N2 < 2 gives no matches.
/// Throws Error(BadInput) on mismatched widths, wrong type or non-finite values.
[[nodiscard]] MatchResult matchDescriptors(const cv::Mat& descriptors1, const cv::Mat& descriptors2,
                                           double dRatio);

/// The reference: every dot product evaluated exactly as above, then the same
/// rules. O(N1 N2 D) without a GEMM; for tests.
[[nodiscard]] MatchResult matchDescriptorsBruteForce(const cv::Mat& descriptors1,
                                                     const cv::Mat& descriptors2, double dRatio);

}  // namespace srs
