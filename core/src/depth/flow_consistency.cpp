#include "srs/depth/flow_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace srs {

std::vector<unsigned char> consistentFlows(std::span<const FlowCorrespondence> flows,
                                           std::span<const FlowCorrespondence> support,
                                           const FlowConsistencyParameters& parameters) {
    std::vector<unsigned char> keep(flows.size(), 1);
    if (parameters.neighbours <= 0 || parameters.minSupport <= 0)
        return keep;
    if (support.size() < static_cast<std::size_t>(parameters.minSupport))
        return keep;
    const auto exclude2 =
        static_cast<float>(parameters.excludeRadiusPx * parameters.excludeRadiusPx);
    // Brute force: O(N·M) squared distances and a partial sort; N, M are at most
    // a few thousand per scene (measured in bench_encoder's stage timings).
    std::vector<std::pair<float, float>> nearest;  // (squared distance, u)
    nearest.reserve(support.size());
    for (std::size_t i = 0; i < flows.size(); ++i) {
        const auto& f = flows[i];
        nearest.clear();
        for (const auto& s : support) {
            const float dx = s.x1 - f.x1, dy = s.y1 - f.y1;
            const float d2 = dx * dx + dy * dy;
            if (d2 >= exclude2)
                nearest.emplace_back(d2, s.x1 - s.x2);
        }
        if (nearest.size() < static_cast<std::size_t>(parameters.minSupport))
            continue;  // kept
        const std::size_t k =
            std::min(static_cast<std::size_t>(parameters.neighbours), nearest.size());
        std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(k),
                          nearest.end());
        const float u = f.x1 - f.x2;
        int agree = 0;
        for (std::size_t n = 0; n < k; ++n)
            if (std::abs(nearest[n].second - u) <=
                parameters.tolerancePx +
                    parameters.gradient * std::sqrt(static_cast<double>(nearest[n].first)))
                ++agree;
        keep[i] = agree >= parameters.minSupport ? 1 : 0;
    }
    return keep;
}

float neighbourhoodFlow(float x, float y, std::span<const FlowCorrespondence> support,
                        const FlowConsistencyParameters& parameters, FlowComponent component) {
    const auto exclude2 =
        static_cast<float>(parameters.excludeRadiusPx * parameters.excludeRadiusPx);
    std::vector<std::pair<float, float>> nearest;
    nearest.reserve(support.size());
    for (const auto& s : support) {
        const float dx = s.x1 - x, dy = s.y1 - y;
        const float d2 = dx * dx + dy * dy;
        if (d2 >= exclude2)
            nearest.emplace_back(
                d2, component == FlowComponent::Horizontal ? s.x1 - s.x2 : s.y1 - s.y2);
    }
    if (nearest.empty() || parameters.neighbours <= 0)
        return std::numeric_limits<float>::quiet_NaN();
    const std::size_t k = std::min(static_cast<std::size_t>(parameters.neighbours), nearest.size());
    std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(k),
                      nearest.end());
    std::vector<float> u(k);
    for (std::size_t n = 0; n < k; ++n)
        u[n] = nearest[n].second;
    std::sort(u.begin(), u.end());
    return k % 2 ? u[k / 2] : 0.5f * (u[k / 2 - 1] + u[k / 2]);
}

}  // namespace srs
