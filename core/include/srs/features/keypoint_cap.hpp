#pragma once
// Which keypoints a cap keeps (features.surf_max_keypoints, surf_min_keypoints): the
// strongest by response, or (features.surf_cap_selection = anms, issue 34) those that cover
// the frame, by adaptive non-maximal suppression (ANMS; Brown, Szeliski & Winder,
// "Multi-image matching using multi-scale oriented patches", CVPR 2005, sec 3.2). The
// strongest keypoints of a photo cluster in its most textured part; ANMS keeps instead
// those that are the strongest over the widest neighbourhood. Each keypoint's suppression
// radius is its distance to the nearest keypoint that is clearly stronger
// (response_i < c_robust · response_j, c_robust = 0.9 as in the paper); the strongest has
// an infinite radius; the `count` largest radii are kept.
#include <cstddef>
#include <vector>

#include "srs/features/surf.hpp"

namespace srs {

/// c_robust of Brown et al. (2005).
inline constexpr float kAnmsRobustness = 0.9F;

/// Keeps the `count` strongest keypoints by response (ties: the earlier detection), in
/// their detection order.
void keepStrongestKeypoints(std::vector<SurfKeypoint>& keypoints, std::size_t count);

/// Keeps the `count` keypoints of largest suppression radius (ties: the larger response,
/// then the earlier detection), in their detection order. O(n²) in the keypoints given.
void keepCoveringKeypoints(std::vector<SurfKeypoint>& keypoints, std::size_t count);

}  // namespace srs
