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
