// The depth layers a view reads from a Scene cell (srs/scene/scene_depth_layers.hpp)
// are the encoder's own AHC clusters (SceneEncoding::depth): on the aloe pair every
// row's layer has the row's stored d_prox as its mode, the layers hold as many rows
// as the encoder's clusters, and there are as many.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "srs/scene/scene_depth_layers.hpp"
#include "srs/scene/scene_encoder.hpp"

TEST(SceneDepthLayers, AreTheEncodersClusters) {
    const std::filesystem::path dir(SRS_OPENCV_SAMPLES);
    if (!std::filesystem::exists(dir / "aloeL.jpg"))
        GTEST_SKIP() << "opencv-doc samples are not installed";
    const auto encoding =
        srs::encodeScene(srs::loadSceneCapture(dir / "aloeL.jpg", dir / "aloeR.jpg"), {});
    ASSERT_TRUE(encoding.depth.has_value());
    const auto& depth = *encoding.depth;
    ASSERT_GT(depth.clusterCount, 1);
    const auto layers = srs::depthLayersOf(encoding.cell);
    EXPECT_EQ(layers.count, depth.clusterCount);
    std::vector<int> rowsPerLayer(std::size_t(depth.clusterCount), 0);
    int unknown = 0;
    for (const srs::Channel c : {srs::Channel::H, srs::Channel::S, srs::Channel::V}) {
        const auto& rows = encoding.cell.channel(c).keypoints;
        const auto& labels = layers.layer[std::size_t(c)];
        ASSERT_EQ(labels.size(), rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const int l = labels[i];
            if (!std::isfinite(rows[i].dProx)) {  // z unknown: in no layer
                EXPECT_EQ(l, srs::kUnknownDepthLayer);
                ++unknown;
                continue;
            }
            ASSERT_GE(l, 0);
            ASSERT_LT(l, depth.clusterCount);
            ++rowsPerLayer[std::size_t(l)];
            EXPECT_NEAR(rows[i].dProx, depth.clusterValues[std::size_t(l)], 1e-6)
                << "row " << i << " of channel " << int(c);
        }
    }
    EXPECT_EQ(rowsPerLayer, depth.clusterSizes);
    std::printf("aloe: %d layers, %d rows of unknown depth\n", layers.count, unknown);
    // a single frame: one layer
    const auto single = srs::encodeScene(srs::loadSceneCapture(dir / "aloeL.jpg"), {});
    EXPECT_EQ(srs::depthLayersOf(single.cell).count, 1);
}
