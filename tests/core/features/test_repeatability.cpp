// Overlap error, repeatability and matching score; SURF on the Oxford
// graffiti pair shipped with Debian's opencv-doc (graf1 -> graf3, 30° viewpoint).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "srs/error.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/repeatability.hpp"
#include "srs/features/surf.hpp"

namespace srs {
namespace {

namespace fs = std::filesystem;

TEST(OverlapError, HandComputedCircles) {
    EXPECT_NEAR(circleOverlapError(5, 5, 0), 0.0, 1e-12);
    EXPECT_NEAR(circleOverlapError(5, 5, 10), 1.0, 1e-12);
    EXPECT_NEAR(circleOverlapError(2, 1, 0), 1.0 - 1.0 / 4.0, 1e-12);  // concentric: area ratio
    // Two unit circles at distance 1: lens area 2π/3 - √3/2.
    const double lens = 2 * std::numbers::pi / 3 - std::sqrt(3.0) / 2;
    EXPECT_NEAR(circleOverlapError(1, 1, 1), 1 - lens / (2 * std::numbers::pi - lens), 1e-12);
}

TEST(OverlapError, HomographyScalesTheRegion) {
    const cv::Matx33d zoom2(2, 0, 0, 0, 2, 0, 0, 0, 1);
    EXPECT_NEAR(regionOverlapError({10, 10, 3}, {20, 20, 6}, zoom2), 0.0, 1e-12);
    EXPECT_NEAR(regionOverlapError({10, 10, 3}, {20, 20, 3}, zoom2), 0.75, 1e-12);
}

TEST(Repeatability, CountsOneToOneCorrespondencesAndCorrectMatches) {
    const cv::Matx33d shift(1, 0, 5, 0, 1, 0, 0, 0, 1);
    const std::vector<ScaleRegion> a{{10, 10, 4}, {50, 50, 4}, {90, 10, 4}, {95, 95, 4}};
    // Image 2: a[0] and a[1] re-detected, a[2] at a wrong place, plus an extra
    // region near a[0] (competes, but one-to-one keeps one). a[3] maps to x = 100,
    // outside the 100-wide image 2: not in the common part.
    const std::vector<ScaleRegion> b{{15, 10, 4}, {55.5, 50, 4}, {40, 80, 4}, {15.2, 10, 4}};
    const RepeatabilityScore s =
        scoreRepeatability(a, b, shift, {100, 100}, {100, 100}, {{0, 3}, {1, 1}, {2, 2}});
    EXPECT_EQ(s.keypoints1, 3);
    EXPECT_EQ(s.keypoints2, 4);
    EXPECT_EQ(s.correspondences, 2);
    EXPECT_DOUBLE_EQ(s.repeatability, 2.0 / 3.0);
    EXPECT_EQ(s.matches, 3);
    EXPECT_EQ(s.correctMatches, 2);  // (0, 3) and (1, 1)
    EXPECT_DOUBLE_EQ(s.matchingScore, 2.0 / 3.0);
}

TEST(Repeatability, ReadsBothHomographyFormats) {
    const fs::path xml = fs::path(SRS_OPENCV_SAMPLES) / "H1to3p.xml";
    const fs::path text = fs::path(SRS_SHARED_DATA) / "repeatability/graf/H1to3p.txt";
    if (!fs::exists(xml) || !fs::exists(text))
        GTEST_SKIP() << "sample data absent";
    const cv::Matx33d a = readHomography(xml);
    const cv::Matx33d b = readHomography(text);
    EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 1e-6);
    EXPECT_NEAR(a(0, 2), 225.67123, 1e-4);  // the file's (0, 2) entry
    EXPECT_THROW((void)readHomography("/nonexistent/H.txt"), Error);
}

std::vector<ScaleRegion> regionsOf(const SurfResult& r) {
    std::vector<ScaleRegion> out;
    for (const SurfKeypoint& k : r.keypoints)
        out.push_back({k.x, k.y, 3.0 * k.scale});
    return out;
}

// Regions of OpenCV SIFT keypoints (σ = size / 2), one per distinct place and size.
std::vector<ScaleRegion> siftRegions(const cv::Mat& image) {
    std::vector<cv::KeyPoint> keypoints;
    cv::SIFT::create()->detect(image, keypoints);
    std::vector<ScaleRegion> out;
    for (const cv::KeyPoint& k : keypoints) {
        const ScaleRegion r{k.pt.x, k.pt.y, 3.0 * k.size / 2.0};
        if (out.empty() || out.back().x != r.x || out.back().y != r.y ||
            out.back().radius != r.radius) {
            out.push_back(r);
        }
    }
    return out;
}

// The same regions moved to uniformly random places: the chance level.
std::vector<ScaleRegion> shuffled(std::vector<ScaleRegion> regions, cv::Size size) {
    std::mt19937_64 rng(5);
    for (ScaleRegion& r : regions) {
        r.x = static_cast<double>(rng() % static_cast<unsigned>(size.width));
        r.y = static_cast<double>(rng() % static_cast<unsigned>(size.height));
    }
    return regions;
}

// graf1 -> graf3 (30° viewpoint change). References, measured in the same
// test under the same criterion: OpenCV's SIFT (the issue asks for SURF's
// repeatability within 10 points of SIFT's) and the chance level of the same
// regions at random places. Floors: repeatability >= SIFT - 10 points and
// >= 3x chance; matching score >= 10% (half of what SIFT's descriptor reaches
// here with the same matcher, 21%, allowing for SURF's 64-D descriptor) and
// >= 3x the chance level of its matches being correct.
TEST(Repeatability, SurfOnGraffitiOneToThree) {
    const fs::path dir = SRS_OPENCV_SAMPLES;
    if (!fs::exists(dir / "graf1.png") || !fs::exists(dir / "graf3.png") ||
        !fs::exists(dir / "H1to3p.xml"))
        GTEST_SKIP() << "opencv-doc samples absent";
    const cv::Mat a = cv::imread((dir / "graf1.png").string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat b = cv::imread((dir / "graf3.png").string(), cv::IMREAD_GRAYSCALE);
    const cv::Matx33d h = readHomography(dir / "H1to3p.xml");
    FeatureParameters p;
    p.surfHessianThreshold = 400;
    const SurfResult ka = detectAndDescribe(a, p);
    const SurfResult kb = detectAndDescribe(b, p);
    const MatchResult m = matchDescriptors(ka.descriptors, kb.descriptors, p.dRatio);
    std::vector<std::pair<int, int>> pairs;
    for (const auto& d : m.matches)
        pairs.emplace_back(d.index1, d.index2);
    const RepeatabilityScore s =
        scoreRepeatability(regionsOf(ka), regionsOf(kb), h, a.size(), b.size(), pairs);
    const RepeatabilityScore sift =
        scoreRepeatability(siftRegions(a), siftRegions(b), h, a.size(), b.size(), {});
    const RepeatabilityScore chance = scoreRepeatability(
        regionsOf(ka), shuffled(regionsOf(kb), b.size()), h, a.size(), b.size(), pairs);
    RecordProperty("repeatability", std::to_string(s.repeatability));
    RecordProperty("matching_score", std::to_string(s.matchingScore));
    RecordProperty("sift_repeatability", std::to_string(sift.repeatability));
    RecordProperty("chance_repeatability", std::to_string(chance.repeatability));
    EXPECT_GE(s.repeatability, sift.repeatability - 0.10);
    EXPECT_GE(s.repeatability, 3 * chance.repeatability);
    EXPECT_GE(s.matchingScore, 0.10);
    EXPECT_GE(s.matchingScore, 3 * chance.matchingScore);
}

}  // namespace
}  // namespace srs
