// Adaptive non-maximal suppression (keypoint_cap.hpp): the suppression radii of five
// keypoints by hand, and on a real photo the cap that covers the frame reaching more of
// it than the cap of the strongest.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "srs/features/keypoint_cap.hpp"
#include "srs/features/surf.hpp"

namespace {

srs::SurfKeypoint at(float x, float y, float response) {
    srs::SurfKeypoint k;
    k.x = x;
    k.y = y;
    k.response = response;
    return k;
}

}  // namespace

// A (0,0) 100, B (2,0) 80, C (100,0) 50, D (0,100) 40, E (3,3) 60, with c_robust 0.9.
// Squared radii: A ∞; B 4 (A); E 10 (B); C 9418 (E: 97² + 3²); D 9418 (E: 3² + 97²).
// Three kept: A, C, D (C before D: the tie goes to the larger response); the three
// strongest would be A, B, E, all within 4.3 px of each other.
TEST(KeypointCoverage, SuppressionRadiiByHand) {
    std::vector<srs::SurfKeypoint> k{at(0, 0, 100), at(2, 0, 80), at(100, 0, 50), at(0, 100, 40),
                                     at(3, 3, 60)};
    auto three = k;
    srs::keepCoveringKeypoints(three, 3);
    ASSERT_EQ(three.size(), 3u);
    EXPECT_EQ(three[0].response, 100);  // in detection order
    EXPECT_EQ(three[1].response, 50);
    EXPECT_EQ(three[2].response, 40);
    auto two = k;
    srs::keepCoveringKeypoints(two, 2);  // A and C: the tie of C and D broken by response
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[1].response, 50);
    auto all = k;
    srs::keepCoveringKeypoints(all, 9);  // fewer than asked: all kept, as they were
    EXPECT_EQ(all.size(), 5u);
    EXPECT_EQ(all[4].response, 60);
}

// graf1 (800×640) capped at 200 keypoints: the covering cap reaches more of the cells of an
// 8×8 grid than the strongest 200.
TEST(KeypointCoverage, TheCoveringCapReachesMoreOfAPhoto) {
    const auto file = std::filesystem::path(SRS_OPENCV_SAMPLES) / "graf1.png";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << "opencv-doc samples absent";
    const cv::Mat grey = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty());
    auto cellsReached = [&](srs::CapSelection selection) {
        srs::FeatureParameters p;
        p.surfMaxKeypoints = 200;
        p.surfCapSelection = selection;
        p.threads = 1;
        const auto r = srs::detectAndDescribe(grey, p);
        EXPECT_EQ(r.keypoints.size(), 200u);
        std::set<int> cells;
        for (const auto& k : r.keypoints)
            cells.insert(static_cast<int>(k.y * 8 / grey.rows) * 8 +
                         static_cast<int>(k.x * 8 / grey.cols));
        return cells.size();
    };
    const std::size_t strongest = cellsReached(srs::CapSelection::Strongest);
    const std::size_t covering = cellsReached(srs::CapSelection::Covering);
    std::printf("graf1, 200 keypoints: %zu of 64 cells (strongest), %zu (covering)\n", strongest,
                covering);
    EXPECT_GT(covering, strongest);
}
