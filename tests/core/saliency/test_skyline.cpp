// The skyline composite feature (sec 4.3) on generated scenes with a known horizon, on an
// all-texture image, and on a real photo with sky.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "srs/saliency/saliency_map.hpp"

namespace {

/// The true horizon: piecewise linear through these points (x, y) at 512x384.
double horizonAt(double x) {
    static const std::vector<cv::Point2d> knots{{0, 140},   {120, 110}, {200, 170},
                                                {330, 150}, {420, 95},  {511, 130}};
    for (size_t i = 0; i + 1 < knots.size(); ++i) {
        if (x <= knots[i + 1].x) {
            const double t = (x - knots[i].x) / (knots[i + 1].x - knots[i].x);
            return knots[i].y + t * (knots[i + 1].y - knots[i].y);
        }
    }
    return knots.back().y;
}

/// Textured green ground: 3x3 blocks of random greens of random brightness.
void paintGround(cv::Mat& img, int x, int y, cv::RNG& rng) {
    const int bx = x / 3, by = y / 3;
    cv::RNG block(static_cast<uint64_t>(bx) * 7919u + static_cast<uint64_t>(by) * 104729u + 17u);
    const int g = block.uniform(60, 170);
    img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(block.uniform(10, 50)),
                                        static_cast<uchar>(g + rng.uniform(-5, 6)),
                                        static_cast<uchar>(block.uniform(20, 70)));
}

cv::Mat generatedScene() {
    cv::Mat img(384, 512, CV_8UC3);
    cv::RNG rng(99);
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
            if (y < horizonAt(x)) {
                // Bright blue sky, lighter towards the horizon, slightly noisy.
                const int lift = y / 6;
                img.at<cv::Vec3b>(y, x) =
                    cv::Vec3b(static_cast<uchar>(235 + rng.uniform(-2, 3)),
                              static_cast<uchar>(std::min(255, 170 + lift + rng.uniform(-2, 3))),
                              static_cast<uchar>(std::min(255, 110 + lift + rng.uniform(-2, 3))));
            } else {
                paintGround(img, x, y, rng);
            }
        }
    }
    return img;
}

TEST(Skyline, GeneratedSceneMedianColumnErrorAtMostThreePixels) {
    const cv::Mat img = generatedScene();
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    ASSERT_TRUE(s.skyline.found) << s.skyline.reason;
    std::vector<double> errors;
    for (int x = 0; x < img.cols; ++x) {
        const int row = s.skyline.rowPerColumn[static_cast<size_t>(x)];
        if (row < 0)
            continue;
        // the first ground row of column x
        errors.push_back(std::abs(row - std::ceil(horizonAt(x))));
    }
    ASSERT_GE(errors.size(), 0.9 * img.cols) << "too few columns with a skyline";
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    EXPECT_LE(errors[errors.size() / 2], 3.0);
    // The map C_sky holds the line; the skyline weight is then non-zero.
    EXPECT_GT(cv::countNonZero(s.skyline.composite), img.cols);
    EXPECT_GT(s.feature("sky").entropy, 0.0);
    EXPECT_EQ(s.skyline.polyline.size(), errors.size());
}

TEST(Skyline, AllTextureImageHasNoSkyline) {
    cv::Mat img(384, 512, CV_8UC3);
    cv::RNG rng(5);
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x)
            paintGround(img, x, y, rng);
    }
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    EXPECT_FALSE(s.skyline.found);
    EXPECT_FALSE(s.skyline.reason.empty());
    EXPECT_TRUE(s.skyline.polyline.empty());
    EXPECT_EQ(cv::countNonZero(s.skyline.composite), 0);
    EXPECT_EQ(s.feature("sky").entropy, 0.0);  // its conspicuity weight is 0
}

TEST(Skyline, DarkSkyAboveBrightGroundIsRejected) {
    // Geometry of a skyline but the "sky" is darker and less blue than the ground.
    cv::Mat img = generatedScene();
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
            if (y < horizonAt(x))
                img.at<cv::Vec3b>(y, x) = cv::Vec3b(10, 20, 30);
        }
    }
    const srs::SaliencyParameters p;
    EXPECT_FALSE(srs::computeSaliency(img, p).skyline.found);
}

TEST(Skyline, RealPhotoWithSky) {
    // Gardens Point / SFU Mountain trail photo p5/i0 (gardens-sfu set): sky above tree tops on
    // the left (x < 130 of 512) and right (x 380-480), trees reaching the top edge in between.
    // Rows read by eye off the 512x384 picture (docs/saliency.md shows the overlay): the left
    // tree line lies at y 25-95, the right one at y 50-105; no sky at x 200-300.
    const std::filesystem::path file =
        std::filesystem::path(SRS_SHARED_DATA) / "recognition/gardens-sfu/p5/i0.jpg";
    if (!std::filesystem::exists(file))
        GTEST_SKIP() << file << " absent";
    const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    ASSERT_TRUE(s.skyline.found) << s.skyline.reason;
    auto medianRow = [&](int x0, int x1, int* count) {
        std::vector<int> rows;
        for (int x = x0; x < x1; ++x) {
            const int r = s.skyline.rowPerColumn[static_cast<size_t>(x)];
            if (r >= 0)
                rows.push_back(r);
        }
        *count = static_cast<int>(rows.size());
        if (rows.empty())
            return -1;
        std::nth_element(rows.begin(), rows.begin() + rows.size() / 2, rows.end());
        return rows[rows.size() / 2];
    };
    int n = 0;
    const int left = medianRow(10, 130, &n);
    EXPECT_GE(n, 60);
    EXPECT_GE(left, 25);
    EXPECT_LE(left, 95);
    const int right = medianRow(380, 480, &n);
    EXPECT_GE(n, 50);
    EXPECT_GE(right, 50);
    EXPECT_LE(right, 105);
    (void)medianRow(200, 300, &n);
    EXPECT_LE(n, 10);
    EXPECT_GT(s.skyline.skyIntensity, s.skyline.groundIntensity);
    EXPECT_GT(s.skyline.skyBlueness, s.skyline.groundBlueness);
}

}  // namespace
