#include "srs/features/keypoint_cap.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace srs {

namespace {

/// The keypoints' indices by response, strongest first (ties: detection order).
std::vector<std::size_t> byResponse(const std::vector<SurfKeypoint>& keypoints) {
    std::vector<std::size_t> order(keypoints.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return keypoints[a].response > keypoints[b].response;
    });
    return order;
}

/// Keeps the first `count` keypoints of `order`, in their detection order.
void keepFirst(std::vector<SurfKeypoint>& keypoints, std::vector<std::size_t> order,
               std::size_t count) {
    order.resize(std::min(count, order.size()));
    std::sort(order.begin(), order.end());
    std::vector<SurfKeypoint> kept;
    kept.reserve(order.size());
    for (const std::size_t i : order)
        kept.push_back(keypoints[i]);
    keypoints = std::move(kept);
}

}  // namespace

void keepStrongestKeypoints(std::vector<SurfKeypoint>& keypoints, std::size_t count) {
    keepFirst(keypoints, byResponse(keypoints), count);
}

void keepCoveringKeypoints(std::vector<SurfKeypoint>& keypoints, std::size_t count) {
    if (keypoints.size() <= count)
        return;
    // strongest first, so that every keypoint that can suppress keypoint i comes before it
    std::vector<std::size_t> order = byResponse(keypoints);
    std::vector<double> radius(keypoints.size(), std::numeric_limits<double>::infinity());
    for (std::size_t r = 1; r < order.size(); ++r) {
        const SurfKeypoint& k = keypoints[order[r]];
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t s = 0; s < r; ++s) {
            const SurfKeypoint& stronger = keypoints[order[s]];
            if (!(k.response < kAnmsRobustness * stronger.response))
                continue;
            const double dx = k.x - stronger.x, dy = k.y - stronger.y;
            nearest = std::min(nearest, dx * dx + dy * dy);
        }
        radius[order[r]] = nearest;  // squared: the order is the same
    }
    // ties of radius keep the response order
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
    keepFirst(keypoints, std::move(order), count);
}

}  // namespace srs
