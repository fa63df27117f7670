#pragma once
// A local-consistency check of f1→f2 flows (the project's addition to thesis
// sec 5.2.2, docs/depth.md "Flow consistency"). The epipolar constraint of a
// sideways pair only bounds the vertical flow: a descriptor mismatch along the
// epipolar line passes it with a wrong horizontal flow u = x1 − x2, i.e. a
// wrong depth. A flow is kept when at least `minSupport` of its `neighbours`
// nearest flows of a support set (by f1 position) have a horizontal flow within
// `tolerancePx` (plus `gradient` × their distance) of its own: neighbours on
// the same surface agree, a gross
// mismatch agrees with none. Support by some neighbours, not the median of
// all, keeps true flows at depth discontinuities.
#include <span>
#include <vector>

#include "srs/depth/flow_correspondence.hpp"

namespace srs {

struct FlowConsistencyParameters {
    int neighbours = 8;        ///< k nearest support flows; 0 turns the check off
    int minSupport = 2;        ///< of them, at least this many must agree
    double tolerancePx = 2.0;  ///< |u − u_neighbour| ≤ tolerancePx + gradient · distance agrees
    /// Disparity-gradient allowance: flows on a slanted surface differ in
    /// proportion to their distance (pixels of flow per pixel of distance).
    double gradient = 0.0;
    /// Support flows this close to the flow (f1 pixels) are not neighbours: the
    /// same keypoint matched in another channel or pass would vouch for itself.
    double excludeRadiusPx = 1.5;
};

/// Per flow: 1 when consistent. Support flows within excludeRadiusPx of the
/// flow are skipped (so a flow is never its own neighbour). With fewer support
/// flows than minSupport every flow is kept: nothing to check against.
[[nodiscard]] std::vector<unsigned char> consistentFlows(
    std::span<const FlowCorrespondence> flows, std::span<const FlowCorrespondence> support,
    const FlowConsistencyParameters& parameters);

/// Which component of a flow: u = x1 − x2 or v = y1 − y2.
enum class FlowComponent { Horizontal, Vertical };

/// The median flow component of the `neighbours` nearest support flows of
/// (x, y) (support within excludeRadiusPx skipped); NaN without support.
[[nodiscard]] float neighbourhoodFlow(float x, float y, std::span<const FlowCorrespondence> support,
                                      const FlowConsistencyParameters& parameters,
                                      FlowComponent component = FlowComponent::Horizontal);

}  // namespace srs
