// Beyond the thesis (issue 15): the working resolution and the keypoint budget
// of the encoder, on Debian's opencv-doc photos.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "srs/scene/scene_cell_file.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace {

namespace fs = std::filesystem;

srs::SceneCapture sample(const char* name) {
    const fs::path file = fs::path(SRS_OPENCV_SAMPLES) / name;
    if (!fs::exists(file))
        return {};
    return srs::loadSceneCapture(file);
}

srs::SceneCapture resized(const srs::SceneCapture& c, cv::Size size, int interpolation) {
    srs::SceneCapture out = c;
    cv::resize(c.f1, out.f1, size, 0, 0, interpolation);
    return out;
}

TEST(WorkingResolution, SizeKeepsTheAspectRatio) {
    EXPECT_EQ(srs::workingSizeFor({160, 120}, 640), cv::Size(640, 480));
    EXPECT_EQ(srs::workingSizeFor({1600, 1200}, 640), cv::Size(640, 480));
    EXPECT_EQ(srs::workingSizeFor({1390, 1110}, 640), cv::Size(640, 511));  // 1110·640/1390 = 511.1
    EXPECT_EQ(srs::workingSizeFor({435, 711}, 640), cv::Size(392, 640));    // portrait
    EXPECT_EQ(srs::workingSizeFor({800, 640}, 0), cv::Size(800, 640));      // 0: as given
    EXPECT_EQ(srs::workingSizeFor({640, 480}, 640), cv::Size(640, 480));
}

// A frame made by repeating every pixel of graf1 2×2 is, at half its size
// (INTER_AREA averages 2×2 equal pixels), graf1 itself: its encoding at that
// working size must be graf1's, each position mapped to (x + 0.5)·2 − 0.5 and
// each scale doubled.
TEST(WorkingResolution, KeypointsAreMappedBackToTheOriginalPixelsExactly) {
    const srs::SceneCapture graf = sample("graf1.png");
    if (graf.f1.empty())
        GTEST_SKIP() << "graf1.png not installed (opencv-doc)";
    const srs::SceneCapture doubled =
        resized(graf, {graf.f1.cols * 2, graf.f1.rows * 2}, cv::INTER_NEAREST);
    srs::Parameters thesis;
    thesis.features.threads = 1;
    srs::Parameters working = thesis;
    working.features.workingLongSide = std::max(graf.f1.cols, graf.f1.rows);
    const srs::SceneEncoding direct = srs::encodeScene(graf, thesis);
    const srs::SceneEncoding viaWorking = srs::encodeScene(doubled, working);
    EXPECT_EQ(viaWorking.workingSize, graf.f1.size());
    EXPECT_EQ(viaWorking.cell.workingSize, graf.f1.size());
    EXPECT_EQ(viaWorking.cell.frameSize, doubled.f1.size());
    std::size_t rows = 0;
    for (std::size_t c = 0; c < 3; ++c) {
        const auto& a = direct.cell.channels[c];
        const auto& b = viaWorking.cell.channels[c];
        ASSERT_EQ(a.size(), b.size()) << "channel " << c;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const auto& p = a.keypoints[i];
            const auto& q = b.keypoints[i];
            EXPECT_FLOAT_EQ(q.x, static_cast<float>((p.x + 0.5) * 2.0 - 0.5));
            EXPECT_FLOAT_EQ(q.y, static_cast<float>((p.y + 0.5) * 2.0 - 0.5));
            EXPECT_FLOAT_EQ(q.scale, 2.0f * p.scale);
            EXPECT_EQ(q.strength, p.strength);
            EXPECT_EQ(q.laplacian, p.laplacian);
        }
        if (a.size() > 0) {
            EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
        }
        rows += a.size();
    }
    EXPECT_GT(rows, 50u) << "too few keypoints: the test checks little";
    // whole-frame keypoints and ROIs are in original pixels too
    const auto& k = viaWorking.keypoints1.channels[2].keypoints;
    ASSERT_FALSE(k.empty());
    EXPECT_FLOAT_EQ(k[0].x, static_cast<float>(
                                (direct.keypoints1.channels[2].keypoints[0].x + 0.5) * 2.0 - 0.5));
    EXPECT_EQ(viaWorking.rois.labels.size(), doubled.f1.size());
    // the .srsc keeps the working size
    const auto back = srs::deserialiseSceneCell(srs::serialiseSceneCell(viaWorking.cell), "mem");
    EXPECT_EQ(back.workingSize, graf.f1.size());
    EXPECT_TRUE(srs::identical(back, viaWorking.cell));
}

// A caller that keeps only the cell (a database, an evaluation) skips resizing the
// inspection maps back to the original frame: the cell must be the same, byte for byte,
// and the maps stay at the working size.
TEST(WorkingResolution, TheCellAloneIsTheSameWithoutFrameSizedMaps) {
    const srs::SceneCapture graf = sample("graf1.png");
    if (graf.f1.empty())
        GTEST_SKIP() << "graf1.png not installed (opencv-doc)";
    const srs::SceneCapture doubled =
        resized(graf, {graf.f1.cols * 2, graf.f1.rows * 2}, cv::INTER_LINEAR);
    srs::Parameters p;
    p.features.threads = 1;
    p.features.workingLongSide = std::max(graf.f1.cols, graf.f1.rows);
    const srs::SceneEncoding full = srs::encodeScene(doubled, p);
    srs::EncodingOptions mapsAtWorkingSize;
    mapsAtWorkingSize.frameResolutionMaps = false;
    const srs::SceneEncoding lean = srs::encodeScene(doubled, p, mapsAtWorkingSize);
    const srs::SceneCell cell = srs::encodeSceneCell(doubled, p);
    ASSERT_GT(full.cell.keypointCount(), 50u);
    EXPECT_EQ(srs::serialiseSceneCell(cell), srs::serialiseSceneCell(full.cell));
    EXPECT_EQ(srs::serialiseSceneCell(lean.cell), srs::serialiseSceneCell(full.cell));
    EXPECT_EQ(full.rois.labels.size(), doubled.f1.size());
    EXPECT_EQ(full.saliency.saliencyFrame.size(), doubled.f1.size());
    EXPECT_EQ(lean.rois.labels.size(), graf.f1.size());
    EXPECT_EQ(lean.saliency.saliencyFrame.size(), graf.f1.size());
    EXPECT_EQ(lean.saliency.frameSize, graf.f1.size());
}

TEST(WorkingResolution, ZeroIsTheThesisEncodingBitForBit) {
    const srs::SceneCapture box = sample("box.png");
    if (box.f1.empty())
        GTEST_SKIP() << "box.png not installed (opencv-doc)";
    srs::Parameters p;
    p.features.threads = 1;
    srs::Parameters same = p;
    same.features.workingLongSide = std::max(box.f1.cols, box.f1.rows);  // already that size
    const auto a = srs::encodeScene(box, p);
    const auto b = srs::encodeScene(box, same);
    ASSERT_EQ(a.cell.keypointCount(), b.cell.keypointCount());
    for (std::size_t c = 0; c < 3; ++c)
        EXPECT_EQ(a.cell.channels[c].keypoints, b.cell.channels[c].keypoints);
    EXPECT_EQ(a.cell.workingSize, box.f1.size());
}

srs::Parameters budget(int minimum, int maximum) {
    srs::Parameters p;
    p.features.threads = 1;
    p.features.keypointBudgetMin = minimum;
    p.features.keypointBudgetMax = maximum;
    return p;
}

// A 160×120 frame (the corridor set's size) has too few salient keypoints for
// the thesis's pipeline; the budget makes up the minimum in every channel.
TEST(KeypointBudget, ASmallFrameReachesTheMinimum) {
    const srs::SceneCapture graf = sample("graf1.png");
    if (graf.f1.empty())
        GTEST_SKIP() << "graf1.png not installed (opencv-doc)";
    const srs::SceneCapture small = resized(graf, {160, 128}, cv::INTER_AREA);
    srs::Parameters thesis;
    thesis.features.threads = 1;
    const auto before = srs::encodeScene(small, thesis);
    const auto after = srs::encodeScene(small, budget(60, 150));
    for (std::size_t c = 0; c < 3; ++c) {
        const int wholeFrame = after.keypointCounts[c][0];
        EXPECT_LT(before.cell.channels[c].size(), 60u) << "channel " << c << ": nothing to make up";
        // as many as the minimum, or every keypoint the frame has down to the floor threshold
        EXPECT_EQ(after.cell.channels[c].size(),
                  std::min<std::size_t>(60u, static_cast<std::size_t>(wholeFrame)))
            << "channel " << c;
    }
    EXPECT_GE(after.cell.channels[2].size(), 60u);  // V and S have them; hue is masked
    EXPECT_GE(after.cell.channels[1].size(), 60u);
    int added = 0;
    for (const int a : after.budgetAddedOutsideRois)
        added += a;
    EXPECT_GT(added, 0) << "the ROIs alone held enough: the fill was not exercised";
}

// A large frame has far more salient keypoints than the maximum: the strongest stay.
TEST(KeypointBudget, ALargeFrameIsCappedToTheStrongest) {
    const srs::SceneCapture graf = sample("graf1.png");
    if (graf.f1.empty())
        GTEST_SKIP() << "graf1.png not installed (opencv-doc)";
    const srs::SceneCapture large = resized(graf, {1600, 1280}, cv::INTER_CUBIC);
    srs::Parameters thesis;
    thesis.features.threads = 1;
    const auto uncapped = srs::encodeScene(large, thesis);
    // the maximum alone: the same detection as the thesis's, then the strongest 150
    const auto capped = srs::encodeScene(large, budget(0, 150));
    for (std::size_t c = 0; c < 3; ++c) {
        ASSERT_GT(uncapped.keypointCounts[c][1], 150) << "channel " << c << ": nothing to cap";
        EXPECT_EQ(capped.keypointCounts[c][1], 150) << "channel " << c;
        EXPECT_LE(capped.cell.channels[c].size(), 150u);
        EXPECT_EQ(capped.budgetDroppedByMax[c], uncapped.keypointCounts[c][1] - 150);
        // the kept ones are the strongest of the uncapped salient set
        std::vector<float> all;
        for (const auto& k : uncapped.cell.channels[c].keypoints)
            all.push_back(k.strength);
        std::sort(all.begin(), all.end(), std::greater<>());
        float weakestKept = 1e30f;
        for (const auto& k : capped.cell.channels[c].keypoints)
            weakestKept = std::min(weakestKept, k.strength);
        EXPECT_GE(weakestKept, all[std::min<std::size_t>(all.size() - 1, 149)]);
    }
    // with the minimum too, the cap still holds
    const auto both = srs::encodeScene(large, budget(60, 150));
    for (std::size_t c = 0; c < 3; ++c)
        EXPECT_EQ(both.keypointCounts[c][1], 150) << "channel " << c;
}

}  // namespace
