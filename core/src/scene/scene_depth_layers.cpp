#include "srs/scene/scene_depth_layers.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>

#include "srs/depth/hierarchical_clustering.hpp"
#include "srs/parameters.hpp"

namespace srs {

namespace {
constexpr Channel kChannels[] = {Channel::H, Channel::S, Channel::V};
}  // namespace

// How the encoder's layers are recovered (core/src/scene/scene_encoder.cpp,
// core/src/depth/ordinal_depth.cpp): estimateOrdinalDepth runs AHC
// (clusterHierarchically1d, depth.linkage) on the d_prox of the kept pass-(b)
// flows, pooled over H, S and V, with N_clust = round(depth.cluster_fraction
// x n) clamped to [1, n]. A Scene matrix row is written exactly when its flow
// was kept, so the rows of the cell, pooled over the channels, are those n
// values; and each row stores its layer's half-sample mode
// (proximityAfterAhc), not its raw d_prox. Layers are intervals of the sorted
// values, so their modes are distinct and keep the layers' order. Running the
// same AHC on the stored values with k = min(N_clust, distinct values) merges
// equal values first (zero cost under every linkage) and stops when each
// distinct value is one cluster: the encoder's layers, numbered the same way
// (by increasing d_prox, 0 = farthest). N_clust and the linkage come from the
// cell's own parametersJson (defaults when it is absent or unreadable). For a
// cell whose rows hold raw d_prox (hand-made or from another tool) this is the
// AHC the encoder would have run on them. Rows of unknown depth (NaN: the flow
// was not trusted) never entered the encoder's AHC and get kUnknownDepthLayer.
SceneDepthLayers depthLayersOf(const SceneCell& cell) {
    SceneDepthLayers out;
    std::vector<double> values;  // the rows of known depth, pooled over the channels
    std::size_t rowCount = 0;
    for (const Channel c : kChannels) {
        const auto& rows = cell.channel(c).keypoints;
        rowCount += rows.size();
        out.layer[static_cast<std::size_t>(c)].assign(rows.size(), 0);
        for (const auto& k : rows)
            if (std::isfinite(k.dProx))
                values.push_back(double(k.dProx));
    }
    if (rowCount == 0)
        return out;
    out.count = 1;
    if (!cell.hasDepth)
        return out;
    // A row whose flow was not trusted stores NaN (z unknown): it belongs to no layer.
    for (const Channel c : kChannels) {
        const auto& rows = cell.channel(c).keypoints;
        auto& labels = out.layer[static_cast<std::size_t>(c)];
        for (std::size_t i = 0; i < rows.size(); ++i)
            if (!std::isfinite(rows[i].dProx))
                labels[i] = kUnknownDepthLayer;
    }
    if (values.empty()) {
        out.count = 0;
        return out;
    }
    DepthParameters depth;
    if (!cell.parametersJson.empty()) {
        try {
            depth = parametersFromJson(cell.parametersJson, "Scene cell parameters").depth;
        } catch (const std::exception&) {
            // keep the defaults
        }
    }
    const long n = static_cast<long>(values.size());
    const long requested = std::clamp<long>(std::lround(depth.clusterFraction * double(n)), 1, n);
    const long distinct = static_cast<long>(std::set<double>(values.begin(), values.end()).size());
    const int k = static_cast<int>(std::min(requested, distinct));
    const Clustering1d clustering = clusterHierarchically1d(values, k, depth.linkage);
    std::size_t j = 0;
    for (const Channel c : kChannels)
        for (int& label : out.layer[static_cast<std::size_t>(c)])
            if (label != kUnknownDepthLayer)
                label = clustering.labels[j++];
    out.count = static_cast<int>(clustering.sizes.size());
    return out;
}

}  // namespace srs
