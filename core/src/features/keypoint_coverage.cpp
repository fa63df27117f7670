#include "srs/features/keypoint_coverage.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace srs {

void keepCoveringKeypoints(std::vector<SurfKeypoint>& keypoints, std::size_t count) {
    if (keypoints.size() <= count)
        return;
    // by response, strongest first (ties: detection order), so that every keypoint that
    // can suppress keypoint i comes before it
    std::vector<std::size_t> byResponse(keypoints.size());
    std::iota(byResponse.begin(), byResponse.end(), std::size_t{0});
    std::stable_sort(byResponse.begin(), byResponse.end(), [&](std::size_t a, std::size_t b) {
        return keypoints[a].response > keypoints[b].response;
    });
    std::vector<double> radius(keypoints.size(), std::numeric_limits<double>::infinity());
    for (std::size_t r = 1; r < byResponse.size(); ++r) {
        const SurfKeypoint& k = keypoints[byResponse[r]];
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t s = 0; s < r; ++s) {
            const SurfKeypoint& stronger = keypoints[byResponse[s]];
            if (!(k.response < kAnmsRobustness * stronger.response))
                continue;
            const double dx = k.x - stronger.x, dy = k.y - stronger.y;
            nearest = std::min(nearest, dx * dx + dy * dy);
        }
        radius[byResponse[r]] = nearest;  // squared: the order is the same
    }
    std::vector<std::size_t> order(byResponse);  // ties of radius keep the response order
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
    order.resize(count);
    std::sort(order.begin(), order.end());
    std::vector<SurfKeypoint> kept;
    kept.reserve(order.size());
    for (const std::size_t i : order)
        kept.push_back(keypoints[i]);
    keypoints = std::move(kept);
}

}  // namespace srs
