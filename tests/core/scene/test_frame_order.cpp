// Issue 16: frames in either order. With depth.camera_moves_right = auto (the
// default) the encoder reads the sideways direction off pass (a)'s flows, so a
// pair given in the other order is encoded like the right order and matches it;
// the thesis's fixed direction (true) drops the flows that point "the wrong way".
#include <gtest/gtest.h>

#include <filesystem>

#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace {

namespace fs = std::filesystem;

bool have(std::initializer_list<const char*> files) {
    for (const char* f : files)
        if (!fs::exists(fs::path(SRS_OPENCV_SAMPLES) / f))
            return false;
    return true;
}

srs::SceneCapture pair(const char* a, const char* b) {
    const fs::path d = SRS_OPENCV_SAMPLES;
    return srs::loadSceneCapture(d / a, d / b);
}

bool warned(const srs::SceneEncoding& e, const std::string& text) {
    for (const auto& w : e.warnings)
        if (w.find(text) != std::string::npos)
            return true;
    return false;
}

/// Encodes (first, second) and (second, first) with auto: opposite motions, the
/// same as declaring each order's motion explicitly, about as many salient
/// keypoints; with the thesis's fixed direction the order that moved left loses
/// most of them. `firstMovesRight`: what the frames are known to be.
void expectEitherOrderWorks(const char* first, const char* second, bool firstMovesRight,
                            const srs::Parameters& base = {}) {
    const char* a = firstMovesRight ? first : second;  // the order the camera moved right
    const char* b = firstMovesRight ? second : first;
    const srs::Parameters& automatic = base;  // camera_moves_right = auto
    const auto right = srs::encodeScene(pair(a, b), automatic);
    const auto reversed = srs::encodeScene(pair(b, a), automatic);
    ASSERT_TRUE(right.cell.hasDepth);
    ASSERT_TRUE(reversed.cell.hasDepth);
    EXPECT_EQ(right.cell.motion, srs::SidewaysMotion::Right);
    EXPECT_EQ(reversed.cell.motion, srs::SidewaysMotion::Left);
    EXPECT_TRUE(warned(reversed, "frames in the other order"));
    // auto gives what declaring the motion gives
    srs::Parameters left = base;
    left.depth.cameraMovesRight = srs::SidewaysMotion::Left;
    const auto declared = srs::encodeScene(pair(b, a), left);
    for (std::size_t c = 0; c < 3; ++c)
        EXPECT_TRUE(srs::identicalKeypoints(declared.cell.channels[c].keypoints,
                                            reversed.cell.channels[c].keypoints))
            << "channel " << c;
    const double n = static_cast<double>(right.cell.keypointCount());
    const double m = static_cast<double>(reversed.cell.keypointCount());
    std::printf("%s then %s: %g salient keypoints; reversed %g\n", a, b, n, m);
    EXPECT_GT(n, 30.0);
    // the reversed pair's keypoints are those of the other frame: about as many
    EXPECT_NEAR(m / n, 1.0, 0.15);
    // the thesis's fixed direction loses most of the reversed pair's flows: no depth at
    // all, or depth for fewer than half as many keypoints
    srs::Parameters thesis = base;
    thesis.depth.cameraMovesRight = srs::SidewaysMotion::Right;
    const auto fixedReversed = srs::encodeScene(pair(b, a), thesis);
    if (fixedReversed.cell.hasDepth) {
        EXPECT_LT(static_cast<double>(fixedReversed.cell.keypointCount()), 0.5 * m);
    }
    EXPECT_TRUE(warned(fixedReversed, "other way")) << "the thesis's warning of swapped frames";
}

TEST(FrameOrder, AloeInEitherOrder) {
    if (!have({"aloeL.jpg", "aloeR.jpg"}))
        GTEST_SKIP() << "aloeL/aloeR not installed (opencv-doc)";
    expectEitherOrderWorks("aloeL.jpg", "aloeR.jpg", true);
}

TEST(FrameOrder, LeftRightInEitherOrder) {
    if (!have({"left.jpg", "right.jpg"}))
        GTEST_SKIP() << "left/right not installed (opencv-doc)";
    // opencv-doc's left.jpg is the view from the right: the scene moves right from
    // left.jpg to right.jpg (seen in the flows, and the thesis's fixed direction
    // keeps (right.jpg, left.jpg) whole). Its disparities reach a quarter of the
    // width, beyond the dense flow (no salient flow passes its forward-backward
    // check), so the direction logic is checked on the SURF match's flow.
    srs::Parameters surfFlow;
    surfFlow.depth.flowSource = srs::FlowSource::Surf;
    surfFlow.depth.keepUnreliableWithoutDepth = false;
    expectEitherOrderWorks("left.jpg", "right.jpg", false, surfFlow);
    // the default: depth unknown, saying why, rather than the SURF matches' order
    const auto dense = srs::encodeScene(pair("right.jpg", "left.jpg"), srs::Parameters{});
    EXPECT_FALSE(dense.cell.hasDepth);
    EXPECT_TRUE(warned(dense, "failed its forward-backward check"));
    EXPECT_TRUE(warned(dense, "a baseline too wide"));
}

// The newcomer's query of issue 16: aloeR + aloeL against a database holding
// aloeL + aloeR (and other photos) is accepted as aloe.
TEST(FrameOrder, SwappedAloeIsAcceptedAsAloe) {
    if (!have({"aloeL.jpg", "aloeR.jpg", "graf1.png", "home.jpg", "building.jpg"}))
        GTEST_SKIP() << "opencv-doc samples missing";
    const srs::Parameters p;
    const fs::path d = SRS_OPENCV_SAMPLES;
    std::vector<srs::ReferenceScene> refs;
    refs.push_back({"aloe", "aloe", srs::encodeScene(pair("aloeL.jpg", "aloeR.jpg"), p).cell});
    for (const char* f : {"graf1.png", "home.jpg", "building.jpg"})
        refs.push_back({f, f, srs::encodeScene(srs::loadSceneCapture(d / f), p).cell});
    const auto test = srs::encodeScene(pair("aloeR.jpg", "aloeL.jpg"), p).cell;
    const auto q = srs::queryScene(test, refs, p, srs::Variant{}, 0);
    ASSERT_TRUE(q.trace.accepted()) << q.trace.explanation();
    EXPECT_EQ(q.trace.match()->referenceId, "aloe");
}

// No sideways motion at all (the same frame twice): the direction is ambiguous, the
// scene is encoded as f1 alone, and the warning says so.
TEST(FrameOrder, NoSidewaysMotionIsEncodedAsASingleFrame) {
    if (!have({"aloeL.jpg"}))
        GTEST_SKIP() << "aloeL not installed (opencv-doc)";
    const auto e = srs::encodeScene(pair("aloeL.jpg", "aloeL.jpg"), srs::Parameters{});
    EXPECT_FALSE(e.cell.hasDepth);
    EXPECT_EQ(e.cell.motion, srs::SidewaysMotion::Auto);
    EXPECT_TRUE(warned(e, "encoded as a single frame")) << e.warnings.size();
    EXPECT_GT(e.cell.keypointCount(), 0u);
}

}  // namespace
