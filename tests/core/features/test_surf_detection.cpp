// SURF detection and description: re-detection under known homographies,
// matching consistency, determinism across thread counts, mask and cap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "features/synthetic_images.hpp"
#include "srs/error.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/surf.hpp"

namespace srs {
namespace {

FeatureParameters testParameters() {
    FeatureParameters p;
    p.surfHessianThreshold = 100;  // the textured images are high-contrast
    p.threads = 2;
    return p;
}

cv::Point2d mapPoint(const cv::Matx33d& h, double x, double y) {
    const double w = h(2, 0) * x + h(2, 1) * y + h(2, 2);
    return {(h(0, 0) * x + h(0, 1) * y + h(0, 2)) / w, (h(1, 0) * x + h(1, 1) * y + h(1, 2)) / w};
}

struct Redetection {
    int inside = 0;
    int found = 0;
    [[nodiscard]] double rate() const { return inside ? static_cast<double>(found) / inside : 0; }
};

// A keypoint of image 1 counts as re-detected when image 2 has a keypoint
// within max(1.5 px, 0.5 s') of its mapped position whose scale is within 25%
// of the mapped scale s' = s * zoom (zoom: the homography's linear scale).
Redetection redetection(const SurfResult& a, const SurfResult& b, const cv::Matx33d& h, double zoom,
                        cv::Size size2) {
    Redetection r;
    for (const SurfKeypoint& k : a.keypoints) {
        const cv::Point2d p = mapPoint(h, k.x, k.y);
        const double s = k.scale * zoom;
        const double margin = 10 * s;  // far enough from the border for the descriptor window
        if (p.x < margin || p.y < margin || p.x > size2.width - 1 - margin ||
            p.y > size2.height - 1 - margin) {
            continue;
        }
        ++r.inside;
        for (const SurfKeypoint& q : b.keypoints) {
            if (std::hypot(q.x - p.x, q.y - p.y) <= std::max(1.5, 0.5 * s) &&
                std::abs(q.scale / s - 1.0) <= 0.25) {
                ++r.found;
                break;
            }
        }
    }
    return r;
}

// Fraction of one-to-one matches whose image-2 keypoint is within 3 px of
// the mapped image-1 keypoint.
double consistentMatchFraction(const SurfResult& a, const SurfResult& b, const cv::Matx33d& h,
                               int* count) {
    const MatchResult m = matchDescriptors(a.descriptors, b.descriptors, 0.83);
    int good = 0;
    for (const DescriptorMatch& d : m.matches) {
        const SurfKeypoint& k = a.keypoints[d.index1];
        const SurfKeypoint& q = b.keypoints[d.index2];
        const cv::Point2d p = mapPoint(h, k.x, k.y);
        good += std::hypot(q.x - p.x, q.y - p.y) <= 3.0 ? 1 : 0;
    }
    *count = static_cast<int>(m.matches.size());
    return m.matches.empty() ? 0.0 : static_cast<double>(good) / m.matches.size();
}

class SurfUnderHomography : public ::testing::Test {
  protected:
    void SetUp() override { image = test::texturedImage(480, 480, 42); }
    /// Keypoints of `image` re-detected in `warped` (= image under h, scaled by
    /// `zoom`) at rate ≥ minRate, and > 30 one-to-one matches ≥ 80 % of them
    /// within 3 px of the mapped keypoint.
    void expectRepeatable(const cv::Mat& warped, const cv::Matx33d& h, double zoom,
                          double minRate) {
        const SurfResult a = detectAndDescribe(image, testParameters());
        const SurfResult b = detectAndDescribe(warped, testParameters());
        const Redetection r = redetection(a, b, h, zoom, warped.size());
        ASSERT_GT(r.inside, 50);
        EXPECT_GE(r.rate(), minRate) << r.found << "/" << r.inside;
        int matches = 0;
        const double consistent = consistentMatchFraction(a, b, h, &matches);
        EXPECT_GT(matches, 30);
        EXPECT_GE(consistent, 0.80) << matches << " matches";
        RecordProperty("redetection", std::to_string(r.rate()));
        RecordProperty("consistent_matches", std::to_string(consistent));
    }
    cv::Mat image;
};

TEST_F(SurfUnderHomography, ScaleOneAndAHalf) {
    const double zoom = 1.5;
    const cv::Point2d c(239.5, 239.5);
    const cv::Matx33d h(zoom, 0, c.x - zoom * c.x, 0, zoom, c.y - zoom * c.y, 0, 0, 1);
    cv::Mat warped;
    cv::warpPerspective(image, warped, cv::Mat(h), image.size(), cv::INTER_LINEAR);
    expectRepeatable(warped, h, zoom, 0.70);
}

TEST_F(SurfUnderHomography, RotationThirtyDegrees) {
    const cv::Mat rotation = cv::getRotationMatrix2D({239.5, 239.5}, 30.0, 1.0);
    const cv::Matx33d h(rotation.at<double>(0, 0), rotation.at<double>(0, 1),
                        rotation.at<double>(0, 2), rotation.at<double>(1, 0),
                        rotation.at<double>(1, 1), rotation.at<double>(1, 2), 0, 0, 1);
    cv::Mat warped;
    cv::warpAffine(image, warped, rotation, image.size(), cv::INTER_LINEAR);
    expectRepeatable(warped, h, 1.0, 0.60);
}

TEST_F(SurfUnderHomography, BrightnessChange) {
    cv::Mat brighter;
    image.convertTo(brighter, CV_8U, 0.8, 40);  // contrast x0.8, +40: det(H) scales by 0.64
    const cv::Matx33d identity = cv::Matx33d::eye();
    FeatureParameters p = testParameters();
    const SurfResult a = detectAndDescribe(image, p);
    p.surfHessianThreshold *= 0.64;  // the same contrast-relative threshold
    const SurfResult b = detectAndDescribe(brighter, p);
    const Redetection r = redetection(a, b, identity, 1.0, brighter.size());
    EXPECT_GE(r.rate(), 0.90) << r.found << "/" << r.inside;
    int matches = 0;
    const double consistent = consistentMatchFraction(a, b, identity, &matches);
    EXPECT_GE(consistent, 0.95) << matches << " matches";
}

TEST_F(SurfUnderHomography, OutputIsIdenticalForAnyThreadCount) {
    FeatureParameters p = testParameters();
    p.threads = 1;
    const SurfResult one = detectAndDescribe(image, p);
    ASSERT_GT(one.keypoints.size(), 100U);
    for (int threads : {2, 3, 7}) {
        p.threads = threads;
        const SurfResult many = detectAndDescribe(image, p);
        ASSERT_EQ(many.keypoints.size(), one.keypoints.size()) << threads;
        for (std::size_t i = 0; i < one.keypoints.size(); ++i) {
            const SurfKeypoint& x = one.keypoints[i];
            const SurfKeypoint& y = many.keypoints[i];
            ASSERT_TRUE(x.x == y.x && x.y == y.y && x.scale == y.scale &&
                        x.response == y.response && x.orientation == y.orientation &&
                        x.laplacian == y.laplacian)
                << "keypoint " << i << " with " << threads << " threads";
        }
        EXPECT_EQ(cv::norm(one.descriptors, many.descriptors, cv::NORM_INF), 0.0);
    }
}

TEST_F(SurfUnderHomography, KeypointPropertiesAreWellFormed) {
    const SurfResult r = detectAndDescribe(image, testParameters());
    ASSERT_EQ(r.descriptors.rows, static_cast<int>(r.keypoints.size()));
    ASSERT_EQ(r.descriptors.cols, 64);
    for (int i = 0; i < r.descriptors.rows; ++i) {
        const SurfKeypoint& k = r.keypoints[i];
        EXPECT_NEAR(cv::norm(r.descriptors.row(i)), 1.0, 1e-5);
        EXPECT_GT(k.response, 100.0F * 0.5F);
        EXPECT_GE(k.scale, 1.2F * 9.0F / 9.0F);
        EXPECT_GE(k.orientation, 0.0F);
        EXPECT_LT(k.orientation, static_cast<float>(2 * std::numbers::pi));
        EXPECT_TRUE(k.laplacian == 1 || k.laplacian == -1);
        EXPECT_GE(k.x, 0);
        EXPECT_LT(k.x, image.cols);
    }
}

cv::Mat blobImage(double cx, double cy, double sigma) {
    cv::Mat image(160, 160, CV_8U);
    for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < image.cols; ++x) {
            const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
            image.at<unsigned char>(y, x) =
                cv::saturate_cast<unsigned char>(30 + 200 * std::exp(-d2 / (2 * sigma * sigma)));
        }
    }
    return image;
}

// The strongest keypoint of a single bright Gaussian blob.
SurfKeypoint strongest(const SurfResult& r) {
    return *std::max_element(
        r.keypoints.begin(), r.keypoints.end(),
        [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.response < b.response; });
}

TEST(Surf, FindsASingleBlobAtItsPositionWithCovariantScale) {
    FeatureParameters p;
    p.surfHessianThreshold = 50;
    const SurfResult small = detectAndDescribe(blobImage(80.3, 70.7, 3.0), p);
    const SurfResult large = detectAndDescribe(blobImage(80.3, 70.7, 6.0), p);
    for (const SurfResult* r : {&small, &large}) {
        // Octaves overlap in scale, so one blob may be a maximum in two octaves:
        // every detection must sit on the blob, bright-on-dark.
        ASSERT_GE(r->keypoints.size(), 1U);
        ASSERT_LE(r->keypoints.size(), 2U);
        for (const SurfKeypoint& k : r->keypoints) {
            EXPECT_NEAR(k.x, 80.3, 0.5);
            EXPECT_NEAR(k.y, 70.7, 0.5);
            EXPECT_EQ(k.laplacian, -1);  // bright blob: Dxx + Dyy < 0
        }
    }
    // The selected scale is proportional to the blob's σ (Lindeberg 1998).
    EXPECT_NEAR(strongest(large).scale / strongest(small).scale, 2.0, 0.3);
}

TEST(Surf, CoarserInitialSamplingStillFindsTheBlob) {
    FeatureParameters p;
    p.surfHessianThreshold = 50;
    p.surfInitialSampling = 2;  // every octave's grid twice as coarse
    const SurfResult r = detectAndDescribe(blobImage(80.3, 70.7, 4.0), p);
    ASSERT_FALSE(r.keypoints.empty());
    const SurfKeypoint k = strongest(r);
    EXPECT_NEAR(k.x, 80.3, 1.0);  // interpolation on a grid of step 2
    EXPECT_NEAR(k.y, 70.7, 1.0);
}

TEST_F(SurfUnderHomography, MaskRestrictsKeypoints) {
    cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
    mask(cv::Rect(0, 0, 240, 480)).setTo(255);
    const SurfResult all = detectAndDescribe(image, testParameters());
    const SurfResult masked = detectAndDescribe(image, testParameters(), mask);
    ASSERT_GT(masked.keypoints.size(), 20U);
    int expected = 0;
    for (const SurfKeypoint& k : all.keypoints) {
        expected += std::lround(k.x) < 240 ? 1 : 0;
    }
    EXPECT_EQ(static_cast<int>(masked.keypoints.size()), expected);
    for (const SurfKeypoint& k : masked.keypoints) {
        EXPECT_LT(std::lround(k.x), 240);
    }
    EXPECT_EQ(masked.rejectedByMask, static_cast<int>(all.keypoints.size()) - expected);
}

TEST_F(SurfUnderHomography, CapKeepsTheStrongest) {
    FeatureParameters p = testParameters();
    const SurfResult all = detectAndDescribe(image, p);
    ASSERT_GT(all.keypoints.size(), 50U);
    p.surfMaxKeypoints = 50;
    const SurfResult capped = detectAndDescribe(image, p);
    ASSERT_EQ(capped.keypoints.size(), 50U);
    EXPECT_EQ(capped.droppedByCap, static_cast<int>(all.keypoints.size()) - 50);
    std::vector<float> responses;
    for (const SurfKeypoint& k : all.keypoints) {
        responses.push_back(k.response);
    }
    std::sort(responses.begin(), responses.end(), std::greater<>());
    for (const SurfKeypoint& k : capped.keypoints) {
        EXPECT_GE(k.response, responses[49]);
    }
}

TEST_F(SurfUnderHomography, UprightHasZeroOrientation) {
    FeatureParameters p = testParameters();
    p.surfUpright = true;
    const SurfResult r = detectAndDescribe(image, p);
    ASSERT_FALSE(r.keypoints.empty());
    for (const SurfKeypoint& k : r.keypoints) {
        EXPECT_EQ(k.orientation, 0.0F);
    }
}

TEST(Surf, BadInputThrowsAndEmptyInputsGiveNoKeypoints) {
    const FeatureParameters p;
    EXPECT_THROW((void)detectAndDescribe(cv::Mat(10, 10, CV_8UC3), p), Error);
    EXPECT_THROW((void)detectAndDescribe(cv::Mat(10, 10, CV_8U), p, cv::Mat(5, 5, CV_8U)), Error);
    EXPECT_TRUE(detectAndDescribe(cv::Mat(), p).keypoints.empty());
    // Smaller than the smallest filter, and a flat image.
    EXPECT_TRUE(detectAndDescribe(cv::Mat(5, 5, CV_8U, cv::Scalar(3)), p).keypoints.empty());
    const SurfResult flat = detectAndDescribe(cv::Mat(200, 200, CV_8U, cv::Scalar(90)), p);
    EXPECT_TRUE(flat.keypoints.empty());
    EXPECT_EQ(flat.descriptors.cols, 64);
}

}  // namespace
}  // namespace srs
