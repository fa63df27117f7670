#pragma once
// SURF: Speeded-Up Robust Features (Bay, Ess, Tuytelaars, Van Gool, CVIU
// 110(3) 2008), implemented from the paper: Fast-Hessian detector on box
// filters over an integral image, Haar-wavelet orientation, 64-D descriptor.
// Thesis sec 3.2 and definition 5.7 (x, y, scale a, strength b, Laplacian l, desc).
#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "srs/features/integral_image.hpp"
#include "srs/parameters/feature_parameters.hpp"

namespace srs {

inline constexpr int kSurfDescriptorSize = 64;

/// The localisation part of thesis definition 5.7 plus the 64-D description.
struct SurfKeypoint {
    float x = 0;            ///< sub-pixel column (pixel centres at integers)
    float y = 0;            ///< sub-pixel row
    float scale = 0;        ///< s = 1.2 L / 9 (L: interpolated filter size), thesis "a"
    float response = 0;     ///< interpolated det(H_approx), thesis "b" (corner strength)
    float orientation = 0;  ///< radians in [0, 2π), image axes (x right, y down); 0 if upright
    int laplacian = 0;      ///< sign of Dxx + Dyy: +1 dark blob on bright, -1 bright on dark
    int octave = 0;         ///< octave (0-based) and layer of the detection
    int layer = 0;
};

struct SurfResult {
    std::vector<SurfKeypoint> keypoints;
    cv::Mat descriptors;  ///< N x 64, CV_32F, each row of unit length (row i: keypoints[i])
    int candidates = 0;   ///< 3x3x3 maxima above the threshold (before interpolation)
    int rejectedByInterpolation = 0;  ///< quadratic fit offset beyond one sample
    int rejectedByMask = 0;           ///< interpolated position outside the mask
    int droppedByCap = 0;             ///< removed by surf_max_keypoints
    int addedBelowThreshold = 0;      ///< kept below the threshold by surf_min_keypoints
    double detectMilliseconds = 0;
    double describeMilliseconds = 0;
    int threadsUsed = 1;
};

/// Detects and describes SURF keypoints in a one-channel 8-bit image. `mask` (optional, CV_8UC1 of
/// the image size): keypoints are kept only where it is non-zero. Keypoints come in detection order
/// (octave, layer, row, column) whatever the thread count. Throws Error(BadInput) on a wrong image
/// type or mask.
[[nodiscard]] SurfResult detectAndDescribe(const cv::Mat& image, const FeatureParameters& params,
                                           const cv::Mat& mask = {});

// ---- Building blocks, exposed for tests and for researchers ----

/// Filter size L of (octave, layer), both 0-based: 3 (2^(o+1) (k+1) + 1),
/// i.e. 9 15 21 27 | 15 27 39 51 | 27 51 75 99 | 51 99 147 195 (paper sec 4.1).
[[nodiscard]] int surfFilterSize(int octave, int layer) noexcept;

struct HessianBoxResponses {
    double dxx = 0;  ///< box approximations, each divided by the filter area L²
    double dyy = 0;
    double dxy = 0;
    [[nodiscard]] double determinant() const noexcept { return dxx * dyy - 0.81 * dxy * dxy; }
};

/// The box filters of size L (L = 3l, l odd) centred on pixel (x, y); the
/// filter must lie inside the image.
[[nodiscard]] HessianBoxResponses hessianBoxResponses(const IntegralImage& integral, int x, int y,
                                                      int filterSize) noexcept;

/// det(H_approx) of filter size L on the grid of step `step` (pixel (c step,
/// r step) at (r, c)), as the detector computes it (float arithmetic on exact
/// box sums); 0 where the filter does not fit in the image.
[[nodiscard]] cv::Mat hessianDeterminantMap(const IntegralImage& integral, int filterSize,
                                            int step);

/// Haar wavelet responses centred on pixel (x, y): the `half` columns right of
/// it minus the `half` columns left of it over 2 half + 1 rows (dx), likewise
/// bottom minus top (dy); symmetric about the pixel; outside the image counts as 0.
struct HaarResponse {
    double dx = 0;
    double dy = 0;
};
[[nodiscard]] HaarResponse haarResponse(const IntegralImage& integral, int x, int y,
                                        int half) noexcept;

/// Dominant orientation (paper sec 3.1): Haar responses of side 4s at the
/// points of a grid of step s within radius 6s, Gaussian weighted (σ = 2s);
/// the π/3 window with the longest summed vector gives the angle in [0, 2π).
[[nodiscard]] float surfOrientation(const IntegralImage& integral, float x, float y,
                                    float scale) noexcept;

/// The 64-D descriptor (paper sec 3.2) of a keypoint at (x, y, scale,
/// orientation): 20s window, 4x4 sub-regions of 5x5 samples, Haar side 2s,
/// Gaussian σ = 3.3s, (Σdx, Σdy, Σ|dx|, Σ|dy|) per sub-region, unit length.
/// All zeros (not normalisable) for a flat region.
[[nodiscard]] std::array<float, kSurfDescriptorSize> surfDescriptor(const IntegralImage& integral,
                                                                    float x, float y, float scale,
                                                                    float orientation) noexcept;

namespace detail {
/// surfDescriptor one sample at a time, for the baseline target. Where the CPU has AVX2,
/// surfDescriptor takes four samples at a time instead (surf_descriptor_avx2.cpp) and must
/// give this result bit for bit; the tests compare both with a plain reference.
[[nodiscard]] std::array<float, kSurfDescriptorSize> surfDescriptorBaseline(
    const IntegralImage& integral, float x, float y, float scale, float orientation) noexcept;
}  // namespace detail

/// Number of worker threads `params.threads` asks for (0: all hardware threads).
[[nodiscard]] int resolveThreadCount(int requested) noexcept;

}  // namespace srs
