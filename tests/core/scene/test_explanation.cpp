// Issue 16: the findings of a query on real photos (opencv-doc): the root
// cause of a reject, an empty channel and why, depth unavailable and why, the
// decision path, the competitor; and their counterfactuals.
#include <gtest/gtest.h>

#include <filesystem>

#include "srs/scene/explanation.hpp"

namespace {

namespace fs = std::filesystem;

const srs::Finding* find(const srs::Explanation& e, const std::string& code) {
    for (const auto& f : e.findings)
        if (f.code == code)
            return &f;
    return nullptr;
}

TEST(Explanation, SwappedPairWithTheThesisDirectionNamesTheKeypointsAsTheCause) {
    const fs::path d = SRS_OPENCV_SAMPLES;
    for (const char* f : {"aloeL.jpg", "aloeR.jpg", "graf1.png", "box.png"})
        if (!fs::exists(d / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    srs::Parameters thesis;  // the thesis's depth: its direction, the SURF match's flow
    thesis.depth.cameraMovesRight = srs::SidewaysMotion::Right;
    thesis.depth.flowSource = srs::FlowSource::Surf;
    thesis.depth.keepUnreliableWithoutDepth = false;
    std::vector<srs::ReferenceScene> refs;
    refs.push_back(
        {"aloe", "aloe",
         srs::encodeScene(srs::loadSceneCapture(d / "aloeL.jpg", d / "aloeR.jpg"), thesis).cell});
    for (const char* f : {"graf1.png", "box.png"})
        refs.push_back({f, f, srs::encodeScene(srs::loadSceneCapture(d / f), thesis).cell});
    const auto encoding =
        srs::encodeScene(srs::loadSceneCapture(d / "aloeR.jpg", d / "aloeL.jpg"), thesis);
    const auto q = srs::queryScene(encoding.cell, refs, thesis, srs::Variant{}, 0);
    const auto e =
        srs::explainQuery(encoding.cell, &encoding, refs, &q.comparisons, q.trace, thesis);
    ASSERT_FALSE(q.trace.accepted());
    ASSERT_NE(e.cause(), nullptr);
    EXPECT_EQ(e.cause()->code, "encoding.too_few_keypoints");
    EXPECT_LT(e.cause()->data.at("most_in_a_channel"), 20.0);
    EXPECT_NE(find(e, "matching.ransac_never_ran"), nullptr);
    EXPECT_NE(find(e, "decision.threshold_did_not_discriminate"), nullptr);  // Δ_s empty
    EXPECT_NE(find(e, "decision.below_floor"), nullptr);
    const auto* keypoints = find(e, "encoding.keypoints");
    ASSERT_NE(keypoints, nullptr);
    EXPECT_EQ(keypoints->data.at("V_scene_matrix"),
              static_cast<double>(encoding.cell.channels[2].size()));
    EXPECT_EQ(keypoints->data.at("V_whole_frame"), encoding.keypointCounts[2][0]);
    bool warned = false;
    for (const auto& f : e.findings)
        warned = warned ||
                 (f.code == "encoding.warning" && f.message.find("other way") != std::string::npos);
    EXPECT_TRUE(warned);
    // the counterfactual of D*_min flips it at G_cand
    bool found = false;
    for (const auto& c : e.counterfactuals)
        if (c.parameter == "decision.d_min_ambiguous") {
            ASSERT_TRUE(c.flipAt.has_value());
            EXPECT_EQ(*c.flipAt, q.trace.gCand);
            EXPECT_EQ(c.decisionAfter, srs::SceneDecision::Accept);
            found = true;
        }
    EXPECT_TRUE(found);
}

// The real-photo profile caps the whole frame (features.surf_max_keypoints); the explanation
// says how many keypoints the cap dropped, which is what the same frame has without it, less
// the cap.
TEST(Explanation, TheWholeFrameCapSaysHowManyKeypointsItDropped) {
    const fs::path d = SRS_OPENCV_SAMPLES;
    for (const char* f : {"graf1.png", "box.png"})
        if (!fs::exists(d / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    srs::Parameters uncapped;
    const auto whole = srs::encodeScene(srs::loadSceneCapture(d / "graf1.png"), uncapped);
    srs::Parameters capped;
    capped.features.surfMaxKeypoints = 300;
    const auto encoding = srs::encodeScene(srs::loadSceneCapture(d / "graf1.png"), capped);
    const std::vector<srs::ReferenceScene> refs = {
        {"box", "box", srs::encodeScene(srs::loadSceneCapture(d / "box.png"), capped).cell}};
    const auto q = srs::queryScene(encoding.cell, refs, capped, srs::Variant{}, 0);
    const auto e =
        srs::explainQuery(encoding.cell, &encoding, refs, &q.comparisons, q.trace, capped);
    const auto* keypoints = find(e, "encoding.keypoints");
    ASSERT_NE(keypoints, nullptr);
    int droppedSomewhere = 0;
    for (int c = 0; c < 3; ++c) {
        const std::string channel(srs::channelName(static_cast<srs::Channel>(c)));
        const int all = static_cast<int>(whole.keypoints1.channels[c].keypoints.size());
        ASSERT_GT(all, 0) << channel;
        EXPECT_EQ(keypoints->data.at(channel + "_dropped_by_cap"), std::max(0, all - 300))
            << channel;
        EXPECT_EQ(keypoints->data.at(channel + "_whole_frame"), std::min(all, 300)) << channel;
        droppedSomewhere += all > 300 ? 1 : 0;
    }
    ASSERT_GT(droppedSomewhere, 0);  // graf1 has more than 300 keypoints in some channel
    EXPECT_NE(keypoints->message.find("features.surf_max_keypoints"), std::string::npos)
        << keypoints->message;
    // without a cap, the finding says nothing of one
    const auto plain = srs::explainQuery(whole.cell, &whole, refs, nullptr, q.trace, uncapped);
    const auto* plainKeypoints = find(plain, "encoding.keypoints");
    ASSERT_NE(plainKeypoints, nullptr);
    EXPECT_EQ(plainKeypoints->message.find("surf_max_keypoints"), std::string::npos);
    EXPECT_EQ(plainKeypoints->data.count("V_dropped_by_cap"), 0U);
}

TEST(Explanation, GreyscaleSingleFrameSaysWhyChannelsAndDepthAreMissing) {
    const fs::path d = SRS_OPENCV_SAMPLES;
    for (const char* f : {"box.png", "box_in_scene.png", "graf1.png"})
        if (!fs::exists(d / f))
            GTEST_SKIP() << f << " not installed (opencv-doc)";
    const srs::Parameters p;
    std::vector<srs::ReferenceScene> refs;
    for (const char* f : {"box.png", "graf1.png"})
        refs.push_back({f, f, srs::encodeScene(srs::loadSceneCapture(d / f), p).cell});
    const auto encoding = srs::encodeScene(srs::loadSceneCapture(d / "box_in_scene.png"), p);
    ASSERT_TRUE(encoding.cell.greyscale);
    const auto q = srs::queryScene(encoding.cell, refs, p, srs::Variant{}, 0);
    const auto e = srs::explainQuery(encoding.cell, &encoding, refs, &q.comparisons, q.trace, p);
    int emptyGrey = 0;
    for (const auto& f : e.findings)
        if (f.code == "encoding.channel_empty" && f.message.find("greyscale") != std::string::npos)
            ++emptyGrey;
    EXPECT_EQ(emptyGrey, 2);  // H and S
    const auto* depth = find(e, "encoding.no_depth");
    ASSERT_NE(depth, nullptr);
    EXPECT_NE(depth->message.find("a single frame"), std::string::npos);
    const auto* rival = find(e, "decision.competitor");
    ASSERT_NE(rival, nullptr);
    EXPECT_NE(rival->reference, q.trace.pi[*q.trace.candidate].referenceId);
    EXPECT_EQ(e.cause() == nullptr, q.trace.accepted());  // a reject always has a cause
    const std::string json = srs::explanationToJson(e);
    EXPECT_NE(json.find("\"code\":\"encoding.channel_empty\""), std::string::npos);
    EXPECT_NE(json.find("\"counterfactuals\""), std::string::npos);
}

}  // namespace
