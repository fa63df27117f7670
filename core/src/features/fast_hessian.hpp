#pragma once
// Fast-Hessian detector (Bay et al. 2008 sec 2): private to srs_features.
#include <vector>

#include <opencv2/core.hpp>

#include "srs/features/integral_image.hpp"
#include "srs/features/surf.hpp"
#include "srs/parameters/feature_parameters.hpp"

namespace srs::detail {

struct FastHessianDetections {
    std::vector<SurfKeypoint> keypoints;  ///< in (octave, layer, row, column) order
    int candidates = 0;
    int rejectedByInterpolation = 0;
    int rejectedByMask = 0;
};

[[nodiscard]] FastHessianDetections detectFastHessian(const IntegralImage& integral,
                                                      const FeatureParameters& params,
                                                      const cv::Mat& mask, int threads);

}  // namespace srs::detail
