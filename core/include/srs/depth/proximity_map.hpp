#pragma once
// The sparse ordinal proximity map D_prox and the dense D̂_prox = D_prox * G_large
// (thesis eq 5.7), computed as a normalised convolution.
#include <span>

#include <opencv2/core.hpp>

namespace srs {

/// One keypoint of the sparse map: frame-1 position and its d_prox.
struct ProximitySample {
    float x = 0, y = 0;
    double proximity = 0;
};

/// D_prox: CV_32F of `frameSize`, each sample's d_prox at its rounded pixel
/// (the mean where several samples share a pixel), 0 elsewhere. Samples outside
/// the frame are ignored.
[[nodiscard]] cv::Mat sparseProximityMap(std::span<const ProximitySample> samples,
                                         cv::Size frameSize);

/// D̂_prox, CV_32F of `frameSize`, values in (0, 1], nearer = larger:
///   N(p) = [ Σ_i d_i g(p - p_i) + c d_far ] / [ Σ_i g(p - p_i) + c ],  D̂ = N / max_p N
/// with g(r) = exp(-|r|^2 / 2σ^2) (σ = sigmaFraction x frame width), c =
/// exp(-k^2/2) (k = supportSigmas), d_far the smallest d_prox: the Gaussian-
/// weighted mean of the nearby d_prox (normalised convolution), fading to the
/// farthest layer where no keypoint lies within about kσ, scaled so the map's
/// maximum is 1. No samples: 1 everywhere (no depth, no weighting). Computed on
/// a grid coarser by about σ/8 (bilinear splatting, separable Gaussian, bilinear
/// upsampling). Throws Error(BadInput) on an empty frame size, a non-positive
/// sigma or a d_prox that is not positive and finite.
[[nodiscard]] cv::Mat denseProximityMap(std::span<const ProximitySample> samples,
                                        cv::Size frameSize, double sigmaFraction,
                                        double supportSigmas);

}  // namespace srs
