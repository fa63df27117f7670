#pragma once
// The encoder's AHC depth layers (thesis sec 5.2.3) of a Scene cell's rows, for views that
// colour keypoints by layer (the studio's 3-D view). The cell stores each row's layer mode,
// not its label; scene_depth_layers.cpp says why the labels follow from the modes exactly.
#include <array>
#include <vector>

#include "srs/scene/scene_cell.hpp"

namespace srs {

/// The layer of a row whose depth is unknown (its d_prox is NaN: the flow was not trusted).
inline constexpr int kUnknownDepthLayer = -1;

/// Depth layers of a Scene cell, per channel and row: 0 = farthest.
struct SceneDepthLayers {
    std::array<std::vector<int>, 3> layer;  ///< indexed by Channel, one entry per row
    int count = 0;  ///< number of layers (0 for an empty cell or one without a known depth)
};

/// The encoder's layers of the rows (see the implementation for why this reproduces
/// them), kUnknownDepthLayer for a row of unknown depth; a cell without depth has one
/// layer. `SceneDepthLayers.AreTheEncodersClusters`
/// checks them against SceneEncoding's own AHC labels.
[[nodiscard]] SceneDepthLayers depthLayersOf(const SceneCell& cell);

}  // namespace srs
