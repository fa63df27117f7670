#pragma once
// k-means for visual vocabularies: k-means++ seeding (Arthur & Vassilvitskii
// 2007) and Lloyd iterations with our own seeded generator (cv::kmeans draws
// from a global RNG), so a vocabulary is the same for the same data and seed.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace srs {

/// k centres (k x D, CV_32F) of the rows of `data` (N x D, CV_32F, N >= k):
/// k-means++ seeding from `seed`, then at most `iterations` Lloyd steps (fewer
/// when the assignment stops changing). An empty cluster keeps its centre.
[[nodiscard]] cv::Mat kmeansPlusPlus(const cv::Mat& data, int k, int iterations,
                                     std::uint64_t seed);

/// The index of the centre nearest x (squared L2; the lowest index on ties);
/// `centreNorms2[c]` = |centre c|^2.
[[nodiscard]] int nearestCentre(const float* x, const cv::Mat& centres,
                                const std::vector<float>& centreNorms2);

}  // namespace srs
