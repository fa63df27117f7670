// The encoder (thesis chapters 4-5) end to end: depth order of the Scene cell
// against a known truth (a generated layered scene, Debian's aloe stereo pair
// with its ground truth), the edge cases of issue 5 (identical frames, the
// wrong direction, vertical motion, frames of different sizes, a flat image,
// a greyscale image) and determinism over thread counts.
#include <gtest/gtest.h>
#include <fstream>
#include <iterator>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "srs/decision/rank_correlation.hpp"
#include "srs/error.hpp"
#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace {

namespace fs = std::filesystem;

// ---- a generated layered scene ------------------------------------------
//
// Textured planes seen by a camera that moves right between f1 and f2. Plane k
// covers the f1 rectangle `area` and has the disparity d(x1) = a + b·x1 at f1
// column x1: a point of f1 column x1 is seen in f2 at x2 = x1 − d(x1) (u =
// x1 − x2 = d > 0, eq 5.4), nearer planes having the larger disparity. The
// planes are slightly slanted (b ≠ 0) so that the truth is not tied inside a
// plane: with fronto-parallel planes Spearman's ρ of even a perfect estimate
// is capped at √(1 − Σp_k³) for planes holding fractions p_k of the keypoints
// (docs/depth.md measured the same cap). Planes are drawn far to near, so a
// nearer plane occludes a farther one in both frames.
struct Plane {
    cv::Rect area;  ///< in f1 (the background may extend beyond the frame)
    double a = 0, b = 0;
};

struct LayeredScene {
    cv::Mat f1, f2;
    cv::Mat disparity;       ///< CV_64F, the true disparity of f1 (the visible plane's)
    cv::Mat plane1, plane2;  ///< CV_8U, the plane visible at each pixel of f1 and f2
};

/// A random texture of coloured blobs of many sizes: every SURF scale and
/// every HSV channel finds structure, and no two places look alike.
cv::Mat randomTexture(cv::Size size, cv::RNG& rng) {
    // one draw per statement, in the order GCC evaluated the arguments (right to left):
    // the texture must not depend on the compiler
    auto colour = [&] {
        const int value = rng.uniform(40, 256), saturation = rng.uniform(60, 256);
        const int hue = rng.uniform(0, 180);
        cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, saturation, value));
        cv::Mat bgr;
        cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
        const auto v = bgr.at<cv::Vec3b>(0, 0);
        return cv::Scalar(v[0], v[1], v[2]);
    };
    cv::Mat t(size, CV_8UC3, colour());
    const int blobs = size.area() / 120;
    for (int i = 0; i < blobs; ++i) {
        const int cy = rng.uniform(0, size.height);
        const cv::Point centre(rng.uniform(0, size.width), cy);
        const int r = static_cast<int>(std::exp(rng.uniform(std::log(2.0), std::log(14.0))));
        if (rng.uniform(0, 3) == 0)
            cv::rectangle(t, centre - cv::Point(r, r / 2), centre + cv::Point(r, r / 2), colour(),
                          cv::FILLED, cv::LINE_AA);
        else
            cv::circle(t, centre, r, colour(), cv::FILLED, cv::LINE_AA);
    }
    cv::GaussianBlur(t, t, {0, 0}, 0.8);
    return t;
}

/// Renders one frame: shift = false gives f1, true gives f2.
void renderPlane(const Plane& p, int index, const cv::Mat& texture, bool f2, cv::Mat& frame,
                 cv::Mat& planeOf, cv::Mat* disparity) {
    const cv::Size size = frame.size();
    cv::Mat mapX(size, CV_32F), mapY(size, CV_32F), inside(size, CV_8U);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            // f1 column of the plane point seen at column x: x1 = x in f1,
            // x1 = (x + a) / (1 − b) in f2 (x = x1 − a − b·x1).
            const double x1 = f2 ? (x + p.a) / (1.0 - p.b) : x;
            const double tx = x1 - p.area.x, ty = y - p.area.y;
            mapX.at<float>(y, x) = static_cast<float>(tx);
            mapY.at<float>(y, x) = static_cast<float>(ty);
            inside.at<std::uint8_t>(y, x) =
                tx >= 0 && tx < p.area.width && ty >= 0 && ty < p.area.height ? 255 : 0;
            if (disparity && inside.at<std::uint8_t>(y, x))
                disparity->at<double>(y, x) = p.a + p.b * x1;
        }
    cv::Mat warped;
    cv::remap(texture, warped, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    warped.copyTo(frame, inside);
    planeOf.setTo(index, inside);
}

/// `planes` layers (3-5, the background included) at seed-dependent textures.
LayeredScene layeredScene(int planes, std::uint64_t seed, cv::Size size = {512, 384}) {
    const int w = size.width, h = size.height;
    std::vector<Plane> layers = {
        {{0, 0, w + 48, h}, 4.0, 2.0 / w},  // background: 4 → 6 px
        {{w / 14, h / 12, w / 2, 3 * h / 5}, 11.0, 4.0 / w},
        {{2 * w / 5, 2 * h / 5, w / 2, h / 2}, 19.0, 4.0 / w},
        {{w / 6, 3 * h / 5, w / 3, h / 3}, 28.0, 5.0 / w},
        {{2 * w / 3, h / 16, w / 4, h / 3}, 38.0, 5.0 / w},
    };
    layers.resize(static_cast<std::size_t>(std::clamp(planes, 3, 5)));
    cv::RNG rng(seed);
    LayeredScene s;
    s.f1.create(size, CV_8UC3);
    s.f2.create(size, CV_8UC3);
    s.disparity = cv::Mat(size, CV_64F, cv::Scalar(0));
    s.plane1 = cv::Mat(size, CV_8U, cv::Scalar(0));
    s.plane2 = cv::Mat(size, CV_8U, cv::Scalar(0));
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const Plane& p = layers[k];
        const cv::Mat texture = randomTexture(p.area.size(), rng);
        renderPlane(p, static_cast<int>(k), texture, false, s.f1, s.plane1, &s.disparity);
        renderPlane(p, static_cast<int>(k), texture, true, s.f2, s.plane2, nullptr);
    }
    return s;
}

srs::SceneCapture captureOf(const cv::Mat& f1, const cv::Mat& f2 = {}) {
    srs::SceneCapture c;
    c.f1 = f1;
    c.f2 = f2;
    c.f1Path = "f1";
    c.f2Path = f2.empty() ? fs::path() : fs::path("f2");
    return c;
}

struct DepthScore {
    std::size_t keypoints = 0;  ///< Scene-cell keypoints with a valid truth
    double rho = -2;            ///< Spearman ρ of the cell's d_prox against the truth
};

/// ρ between each Scene-cell keypoint's d_prox (after AHC) and the true
/// disparity at its pixel (truth ≤ 0: unknown, skipped), all channels pooled.
DepthScore scoreDepth(const srs::SceneCell& cell, const cv::Mat& truth) {
    std::vector<double> prox, t;
    for (const auto& m : cell.channels)
        for (const auto& k : m.keypoints) {
            const int x = std::clamp(static_cast<int>(std::lround(k.x)), 0, truth.cols - 1);
            const int y = std::clamp(static_cast<int>(std::lround(k.y)), 0, truth.rows - 1);
            const double d = truth.at<double>(y, x);
            if (d <= 0 || std::isnan(k.dProx))  // no truth, or depth unknown
                continue;
            prox.push_back(k.dProx);
            t.push_back(d);
        }
    DepthScore s;
    s.keypoints = prox.size();
    if (const auto r = srs::spearmanRho(prox, t))
        s.rho = *r;
    return s;
}

/// resources/params/precise_depth.json, single-threaded.
srs::Parameters preciseDepthParameters() {
    std::ifstream in(SRS_SOURCE_DIR "/resources/params/precise_depth.json");
    EXPECT_TRUE(in.good()) << "resources/params/precise_depth.json not found";
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    srs::Parameters p = srs::parametersFromJson(json, "precise_depth.json");
    p.features.threads = 1;
    return p;
}

bool anyWarningContains(const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

std::string joined(const std::vector<std::string>& warnings) {
    std::string all;
    for (const auto& w : warnings)
        all += "\n  " + w;
    return all;
}

srs::Parameters singleThreaded() {
    srs::Parameters p;
    p.features.threads = 1;
    return p;
}

/// resources/params/surf_depth.json (the SURF match's flow, as the thesis measures it),
/// single-threaded.
srs::Parameters surfDepthParameters() {
    srs::Parameters p = singleThreaded();
    p.depth.flowSource = srs::FlowSource::Surf;
    p.depth.keepUnreliableWithoutDepth = false;
    return p;
}

}  // namespace

// ---- depth order against a known truth ------------------------------------

TEST(SceneEncoder, GeneratedSceneRendersTheParallaxItClaims) {
    // The generator itself, checked independently of the encoder: a texture
    // pixel of plane k at f1 column x1 reappears in f2 at x1 − d(x1).
    const LayeredScene s = layeredScene(5, 7);
    int checked = 0;
    for (int y = 60; y < 300; y += 37)
        for (int x = 60; x < 450; x += 41) {
            const double d = s.disparity.at<double>(y, x);
            const int x2 = static_cast<int>(std::lround(x - d));
            // only where the same plane is visible around both positions (not occluded in f2)
            if (x2 < 2)
                continue;
            const int k = s.plane1.at<std::uint8_t>(y, x);
            bool same = true;
            for (int dx = -2; dx <= 2 && same; ++dx)
                same = s.plane1.at<std::uint8_t>(y, x + dx) == k &&
                       s.plane2.at<std::uint8_t>(y, x2 + dx) == k;
            if (!same)
                continue;
            const double offset = x - d - x2;  // sub-pixel remainder, |offset| ≤ 0.5
            const cv::Vec3b a = s.f1.at<cv::Vec3b>(y, x);
            cv::Mat patch;
            cv::getRectSubPix(s.f2, {1, 1},
                              cv::Point2f(static_cast<float>(x2 + offset), static_cast<float>(y)),
                              patch);
            const cv::Vec3b b = patch.at<cv::Vec3b>(0, 0);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(a[c], b[c], 40) << "at " << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 20);
}

// The depth path of the encoder (f1→f2 flow, epipolar check, d_prox, AHC) on
// every f1 keypoint: EncodingOptions::useRoi = false (the no_roi ablation),
// all other parameters the defaults. About 3,000 keypoints per scene.
TEST(SceneEncoder, LayeredSceneDepthOrderOverTheWholeFrame) {
    for (int planes = 3; planes <= 5; ++planes) {
        const LayeredScene s = layeredScene(planes, 100 + static_cast<std::uint64_t>(planes));
        srs::EncodingOptions wholeFrame;
        wholeFrame.useRoi = false;
        const srs::SceneEncoding e =
            srs::encodeScene(captureOf(s.f1, s.f2), singleThreaded(), wholeFrame);
        ASSERT_TRUE(e.cell.hasDepth) << planes << " planes:" << joined(e.warnings);
        const DepthScore score = scoreDepth(e.cell, s.disparity);
        std::printf("layered scene, %d planes, whole frame: %zu keypoints, Spearman rho %.4f\n",
                    planes, score.keypoints, score.rho);
        ASSERT_GE(score.keypoints, 1000u) << planes << " planes";
        EXPECT_GE(score.rho, 0.95) << planes << " planes";
        RecordProperty("layered_whole_frame_rho_" + std::to_string(planes),
                       std::to_string(score.rho));
    }
}

// Issues 5 and 20: the salient-SURF keypoints (the ROIs of S_dm) with the
// default parameters order the generated disparity at ρ ≥ 0.95 in every scene
// (measured 0.961-0.997), and better on average than the SURF
// match's own flow (measured: mean 0.944, 5 of 9 scenes at 0.95; one or two
// mismatches at an occlusion boundary cost 0.05-0.15 of ρ each).
TEST(SceneEncoder, LayeredSceneDepthOrderOfTheSalientKeypoints) {
    double sumDefault = 0, sumSurf = 0;
    int scenes = 0;
    for (std::uint64_t seed : {101u, 102u, 103u})
        for (int planes = 3; planes <= 5; ++planes) {
            const LayeredScene s = layeredScene(planes, seed);
            const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f1, s.f2), singleThreaded());
            const srs::SceneEncoding surf =
                srs::encodeScene(captureOf(s.f1, s.f2), surfDepthParameters());
            const DepthScore score = scoreDepth(e.cell, s.disparity);
            const DepthScore base = scoreDepth(surf.cell, s.disparity);
            std::printf(
                "layered scene, seed %d, %d planes, salient: %zu keypoints rho %.4f; SURF flow "
                "%zu keypoints rho %.4f\n",
                static_cast<int>(seed), planes, score.keypoints, score.rho, base.keypoints,
                base.rho);
            ASSERT_TRUE(e.cell.hasDepth) << joined(e.warnings);
            EXPECT_GE(score.keypoints, 40u);
            EXPECT_GE(score.rho, 0.95) << "seed " << seed << ", " << planes << " planes";
            sumDefault += score.rho;
            sumSurf += base.rho;
            ++scenes;
        }
    RecordProperty("mean_rho_defaults", std::to_string(sumDefault / scenes));
    RecordProperty("mean_rho_surf_flow", std::to_string(sumSurf / scenes));
    EXPECT_GT(sumDefault, sumSurf);
}

// The same scenes with the precise-depth profile (resources/params/
// precise_depth.json: ZNCC refinement with the 2-D sub-pixel alignment, and
// the local flow consistency, on the SURF match's flow) against that flow
// alone: issue 5's ρ ≥ 0.95 in every scene (measured: 0.952-0.997, mean
// 0.981; the SURF flow alone reaches it in 5 of 9, mean 0.944), and the
// profile beats the SURF flow alone on average.
TEST(SceneEncoder, LayeredSceneDepthOrderOfTheSalientKeypointsPreciseDepth) {
    const srs::Parameters precise = preciseDepthParameters();
    double sumPrecise = 0, sumSurf = 0;
    int scenes = 0;
    for (std::uint64_t seed : {101u, 102u, 103u})
        for (int planes = 3; planes <= 5; ++planes) {
            const LayeredScene s = layeredScene(planes, seed);
            const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f1, s.f2), precise);
            const srs::SceneEncoding d =
                srs::encodeScene(captureOf(s.f1, s.f2), surfDepthParameters());
            ASSERT_TRUE(e.cell.hasDepth) << joined(e.warnings);
            const DepthScore score = scoreDepth(e.cell, s.disparity);
            const DepthScore base = scoreDepth(d.cell, s.disparity);
            std::printf(
                "layered scene, seed %d, %d planes: precise depth %zu keypoints rho %.4f; "
                "SURF flow %zu keypoints rho %.4f\n",
                static_cast<int>(seed), planes, score.keypoints, score.rho, base.keypoints,
                base.rho);
            EXPECT_GE(score.rho, 0.95) << "seed " << seed << ", " << planes << " planes";
            sumPrecise += score.rho;
            sumSurf += base.rho;
            ++scenes;
        }
    const double meanPrecise = sumPrecise / scenes, meanSurf = sumSurf / scenes;
    std::printf("mean rho: precise depth %.4f, SURF flow %.4f\n", meanPrecise, meanSurf);
    RecordProperty("mean_rho_precise", std::to_string(meanPrecise));
    RecordProperty("mean_rho_surf_flow", std::to_string(meanSurf));
    EXPECT_GT(meanPrecise, meanSurf);
}

// depth.keep_unreliable_without_depth: the keypoints whose flow fails the
// refinement or the consistency check stay, with d_prox NaN; every other row
// is exactly the row the encoder gives without the option.
TEST(SceneEncoder, UnreliableFlowsKeepTheirKeypointsWithoutDepth) {
    const srs::Parameters keep = preciseDepthParameters();
    ASSERT_TRUE(keep.depth.keepUnreliableWithoutDepth);
    srs::Parameters drop = keep;
    drop.depth.keepUnreliableWithoutDepth = false;
    int keptTotal = 0;
    for (std::uint64_t seed : {101u, 102u}) {
        const LayeredScene s = layeredScene(4, seed);
        const srs::SceneEncoding k = srs::encodeScene(captureOf(s.f1, s.f2), keep);
        const srs::SceneEncoding d = srs::encodeScene(captureOf(s.f1, s.f2), drop);
        ASSERT_TRUE(k.cell.hasDepth) << joined(k.warnings);
        for (std::size_t c = 0; c < 3; ++c) {
            std::vector<srs::SceneKeypoint> known;
            int unknown = 0;
            for (const auto& row : k.cell.channels[c].keypoints) {
                if (std::isnan(row.dProx))
                    ++unknown;
                else
                    known.push_back(row);
            }
            EXPECT_EQ(unknown, k.flows[c].keptWithoutDepth) << "channel " << c;
            EXPECT_EQ(d.flows[c].keptWithoutDepth, 0);
            // the failing flows are the same ones in both runs
            EXPECT_EQ(k.flows[c].inconsistent + k.flows[c].poorlyCorrelated,
                      d.flows[c].inconsistent + d.flows[c].poorlyCorrelated);
            EXPECT_EQ(unknown, k.flows[c].inconsistent + k.flows[c].poorlyCorrelated);
            EXPECT_EQ(known, d.cell.channels[c].keypoints) << "channel " << c;
            EXPECT_EQ(k.cell.channels[c].size(),
                      d.cell.channels[c].size() + static_cast<std::size_t>(unknown));
            keptTotal += unknown;
        }
        // the depth order of the rows with a depth is the profile's
        EXPECT_EQ(scoreDepth(k.cell, s.disparity).rho, scoreDepth(d.cell, s.disparity).rho);
        // NaN survives the identity check and the .srsc round trip
        EXPECT_TRUE(srs::identical(k.cell, srs::encodeScene(captureOf(s.f1, s.f2), keep).cell));
    }
    EXPECT_GT(keptTotal, 0) << "no flow failed: the test checks nothing";
}

TEST(SceneEncoder, DebianAloeDepthOrder) {
    const fs::path dir = SRS_OPENCV_SAMPLES;
    if (!fs::exists(dir / "aloeL.jpg") || !fs::exists(dir / "aloeR.jpg") ||
        !fs::exists(dir / "aloeGT.png"))
        GTEST_SKIP() << "aloeL/aloeR/aloeGT not installed (opencv-doc)";
    const srs::SceneCapture full = srs::loadSceneCapture(dir / "aloeL.jpg", dir / "aloeR.jpg");
    const cv::Mat gt = cv::imread((dir / "aloeGT.png").string(), cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(gt.size(), full.f1.size());
    // Full size (1282x1110): at half size only ~60 salient keypoints remain and
    // ρ falls to 0.84 (docs/encoding.md). aloeGT is the disparity × 1 of the
    // left view, 0 = unknown.
    cv::Mat truth;
    gt.convertTo(truth, CV_64F);
    srs::Parameters p;  // all threads: the largest frame of the file
    const srs::SceneEncoding e = srs::encodeScene(full, p);
    ASSERT_TRUE(e.cell.hasDepth) << joined(e.warnings);
    const DepthScore score = scoreDepth(e.cell, truth);
    std::printf("aloe: %zu keypoints, Spearman rho %.4f\n", score.keypoints, score.rho);
    ASSERT_GE(score.keypoints, 20u);
    EXPECT_GE(score.rho, 0.85);
    RecordProperty("aloe_rho", std::to_string(score.rho));
}

// ---- edge cases: never a crash, a clear warning or error -----------------

TEST(SceneEncoder, IdenticalFramesGiveNoDepthAndSaySo) {
    const LayeredScene s = layeredScene(4, 11);
    const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f1, s.f1.clone()), singleThreaded());
    EXPECT_FALSE(e.cell.hasDepth);
    EXPECT_TRUE(anyWarningContains(e.warnings, "identical")) << joined(e.warnings);
    EXPECT_TRUE(anyWarningContains(e.warnings, "without depth")) << joined(e.warnings);
    EXPECT_EQ(e.cell.warnings, e.warnings);
    for (const auto& m : e.cell.channels)
        for (const auto& k : m.keypoints)
            EXPECT_EQ(k.dProx, 0.0f);
}

TEST(SceneEncoder, PairMovedTheOtherWayWarns) {
    const LayeredScene s = layeredScene(4, 12);
    // f2 taken to the left of f1: every flow points the wrong way.
    // The thesis's fixed direction (camera_moves_right = true) says so;
    srs::Parameters thesis = singleThreaded();
    thesis.depth.cameraMovesRight = srs::SidewaysMotion::Right;
    const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f2, s.f1), thesis);
    EXPECT_TRUE(anyWarningContains(e.warnings, "other way")) << joined(e.warnings);
    // auto (the default) takes the frames in the other order and has the depth.
    const srs::SceneEncoding a = srs::encodeScene(captureOf(s.f2, s.f1), singleThreaded());
    EXPECT_TRUE(anyWarningContains(a.warnings, "frames in the other order")) << joined(a.warnings);
    EXPECT_TRUE(a.cell.hasDepth);
    EXPECT_EQ(a.cell.motion, srs::SidewaysMotion::Left);
}

TEST(SceneEncoder, VerticalMoveWarns) {
    const LayeredScene s = layeredScene(4, 13);
    // the camera moved up: the scene moves down by 12 px, no horizontal flow
    cv::Mat f2;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1, 12);
    cv::warpAffine(s.f1, f2, shift, s.f1.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f1, f2), singleThreaded());
    std::printf("vertical move, warnings:%s\n", joined(e.warnings).c_str());
    EXPECT_TRUE(anyWarningContains(e.warnings, "vertical") ||
                anyWarningContains(e.warnings, "no horizontal displacement"))
        << joined(e.warnings);
    EXPECT_FALSE(e.cell.hasDepth) << joined(e.warnings);
    // Issue 20: a sideways pair (6-30 px of parallax) moved 40 px down as well is
    // not a sideways pair: no depth at all, never an order from its horizontal flow.
    cv::Mat down;
    const cv::Mat lower = (cv::Mat_<double>(2, 3) << 1, 0, 0, 0, 1, 40);
    cv::warpAffine(s.f2, down, lower, s.f2.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    const srs::SceneEncoding d = srs::encodeScene(captureOf(s.f1, down), singleThreaded());
    EXPECT_FALSE(d.cell.hasDepth) << joined(d.warnings);
    EXPECT_TRUE(anyWarningContains(d.warnings, "moved vertically, not sideways"))
        << joined(d.warnings);
    for (const auto& m : d.cell.channels)
        for (const auto& k : m.keypoints)
            EXPECT_EQ(k.dProx, 0.0f);  // z unavailable, as for a single frame
    // the explanation of a query of it says why it has no depth
    const srs::Parameters p = singleThreaded();
    const std::vector<srs::ReferenceScene> refs{{"ref", "ref", e.cell}};
    const auto q = srs::queryScene(d.cell, refs, p, srs::Variant{}, 0);
    const auto x = srs::explainQuery(d.cell, &d, refs, &q.comparisons, q.trace, p);
    bool said = false;
    for (const auto& f : x.findings)
        said = said || (f.code == "encoding.no_depth" &&
                        f.message.find("moved vertically, not sideways") != std::string::npos);
    EXPECT_TRUE(said);
    // the thesis's fixed direction still orders the pair by its horizontal flow
    srs::Parameters thesis = surfDepthParameters();
    thesis.depth.cameraMovesRight = srs::SidewaysMotion::Right;
    const srs::SceneEncoding t = srs::encodeScene(captureOf(s.f1, down), thesis);
    EXPECT_TRUE(anyWarningContains(t.warnings, "the ordinal depth uses the horizontal flow only"))
        << joined(t.warnings);
}

TEST(SceneEncoder, FramesOfDifferentSizesAreAnErrorNamingBothFiles) {
    const fs::path dir = fs::temp_directory_path() / "srs_test_scene_encoder_sizes";
    fs::create_directories(dir);
    const fs::path a = dir / "first_frame.png", b = dir / "second_frame.png";
    ASSERT_TRUE(cv::imwrite(a.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, 30))));
    ASSERT_TRUE(cv::imwrite(b.string(), cv::Mat(48, 80, CV_8UC3, cv::Scalar(10, 20, 30))));
    try {
        (void)srs::loadSceneCapture(a, b);
        ADD_FAILURE() << "frames of different sizes were accepted";
    } catch (const srs::Error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("first_frame.png"), std::string::npos) << message;
        EXPECT_NE(message.find("second_frame.png"), std::string::npos) << message;
        EXPECT_NE(message.find("64x48"), std::string::npos) << message;
        EXPECT_NE(message.find("80x48"), std::string::npos) << message;
    }
    // the same check when the capture is built in memory
    EXPECT_THROW((void)srs::encodeScene(captureOf(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(0)),
                                                  cv::Mat(48, 80, CV_8UC3, cv::Scalar::all(0))),
                                        singleThreaded()),
                 srs::Error);
    // a missing file names itself
    try {
        (void)srs::loadSceneCapture(a, dir / "missing_frame.png");
        ADD_FAILURE() << "a missing frame was accepted";
    } catch (const srs::Error& error) {
        EXPECT_NE(std::string(error.what()).find("missing_frame.png"), std::string::npos)
            << error.what();
    }
    fs::remove_all(dir);
}

TEST(SceneEncoder, FlatGreyImageHasNoKeypointsAndSaysSo) {
    const cv::Mat grey(384, 512, CV_8UC3, cv::Scalar::all(128));
    for (const bool pair : {false, true}) {
        const srs::SceneEncoding e =
            srs::encodeScene(captureOf(grey, pair ? grey.clone() : cv::Mat()), singleThreaded());
        EXPECT_EQ(e.cell.keypointCount(), 0u) << (pair ? "pair" : "single");
        EXPECT_TRUE(anyWarningContains(e.warnings, "no keypoints")) << joined(e.warnings);
        EXPECT_FALSE(e.cell.hasDepth);
    }
}

TEST(SceneEncoder, GreyscaleInputEncodesOnlyV) {
    const LayeredScene s = layeredScene(4, 14);
    const fs::path dir = fs::temp_directory_path() / "srs_test_scene_encoder_grey";
    fs::create_directories(dir);
    cv::Mat g1, g2;
    cv::cvtColor(s.f1, g1, cv::COLOR_BGR2GRAY);
    cv::cvtColor(s.f2, g2, cv::COLOR_BGR2GRAY);
    ASSERT_TRUE(cv::imwrite((dir / "g1.png").string(), g1));
    ASSERT_TRUE(cv::imwrite((dir / "g2.png").string(), g2));
    const srs::SceneCapture c = srs::loadSceneCapture(dir / "g1.png", dir / "g2.png");
    fs::remove_all(dir);
    EXPECT_TRUE(c.greyscale);
    const srs::SceneEncoding e = srs::encodeScene(c, singleThreaded());
    EXPECT_TRUE(e.cell.greyscale);
    EXPECT_EQ(e.cell.channel(srs::Channel::H).size(), 0u);
    EXPECT_EQ(e.cell.channel(srs::Channel::S).size(), 0u);
    EXPECT_GT(e.cell.channel(srs::Channel::V).size(), 0u) << joined(e.warnings);
    // V alone may give fewer salient matches than RANSAC needs; then the
    // encoder must say so (docs/encoding.md, "Problems found").
    EXPECT_TRUE(e.cell.hasDepth || anyWarningContains(e.warnings, "ransac_min_points"))
        << joined(e.warnings);
}

TEST(SceneEncoder, SingleFrameHasNoDepth) {
    const LayeredScene s = layeredScene(4, 15);
    const srs::SceneEncoding e = srs::encodeScene(captureOf(s.f1), singleThreaded());
    EXPECT_FALSE(e.cell.hasDepth);
    EXPECT_FALSE(e.depth.has_value());
    EXPECT_GT(e.cell.keypointCount(), 0u) << joined(e.warnings);
    for (const auto& m : e.cell.channels)
        for (const auto& k : m.keypoints)
            EXPECT_EQ(k.dProx, 0.0f);
}

// ---- determinism -----------------------------------------------------------

TEST(SceneEncoder, SameInputAndSeedGiveAnIdenticalCellWithAnyThreadCount) {
    const LayeredScene s = layeredScene(5, 16);
    const srs::SceneCapture c = captureOf(s.f1, s.f2);
    srs::EncodingOptions options;
    options.seed = 42;
    const srs::Parameters one = singleThreaded();
    const srs::SceneEncoding a = srs::encodeScene(c, one, options);
    const srs::SceneEncoding b = srs::encodeScene(c, one, options);
    ASSERT_GT(a.cell.keypointCount(), 0u);
    ASSERT_GT(a.proximityCorrespondences.size(), 0u);
    EXPECT_TRUE(srs::identical(a.cell, b.cell));
    // 2: SURF tasks, S_m and pass (a) side by side; 3 and 7: more workers
    // than some stages have tasks; 16: threads left over inside each SURF task
    for (const int threads : {2, 3, 7, 16}) {
        srs::Parameters many;
        many.features.threads = threads;
        const srs::SceneEncoding t = srs::encodeScene(c, many, options);
        // features.threads is left out of the encoding hash (it never changes a
        // result); only the recorded parameters JSON differs
        EXPECT_EQ(t.cell.parametersHash, a.cell.parametersHash);
        srs::SceneCell tc = t.cell;
        tc.parametersJson = a.cell.parametersJson;
        EXPECT_TRUE(srs::identical(a.cell, tc)) << threads << " threads";
        ASSERT_EQ(t.proximityCorrespondences.size(), a.proximityCorrespondences.size())
            << threads << " threads";
        for (std::size_t i = 0; i < a.proximityCorrespondences.size(); ++i) {
            EXPECT_EQ(t.proximityCorrespondences[i].x2, a.proximityCorrespondences[i].x2);
            EXPECT_EQ(t.proximityChannel[i], a.proximityChannel[i]);
        }
        EXPECT_EQ(cv::norm(t.saliency.depthWeighted, a.saliency.depthWeighted, cv::NORM_INF), 0.0)
            << threads << " threads";
        EXPECT_EQ(t.keypoints2.totalKeypoints(), a.keypoints2.totalKeypoints());
    }
}
