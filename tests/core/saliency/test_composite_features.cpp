// Composite features (def 4.6): opponent colour on hand-computed pixels, the separable Gabor
// bank against a brute-force 2-D convolution, long edges on a drawn scene, the pyramid sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "srs/saliency/composite_features.hpp"
#include "srs/saliency/pyramid.hpp"

namespace {

TEST(OpponentColour, HandComputedPixels) {
    // BGR pixels: pure red, pure yellow, pure blue, grey, and black (below the threshold).
    cv::Mat img(1, 5, CV_8UC3);
    img.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 255);
    img.at<cv::Vec3b>(0, 1) = cv::Vec3b(0, 255, 255);
    img.at<cv::Vec3b>(0, 2) = cv::Vec3b(255, 0, 0);
    img.at<cv::Vec3b>(0, 3) = cv::Vec3b(100, 100, 100);
    img.at<cv::Vec3b>(0, 4) = cv::Vec3b(3, 0, 0);
    const cv::Mat i = srs::intensityFeature(img);
    EXPECT_NEAR(i.at<float>(0, 1), 510.0 / 765.0, 1e-6);
    const srs::OpponentColour c = srs::opponentColourFeature(img, i, 0.1);
    // red: r=1 g=b=0 -> R'=1, G'=0 (clamped), B'=0, Y'=(1/2 - 1/2 - 0)=0: RG=1, BY=0
    EXPECT_NEAR(c.redGreen.at<float>(0, 0), 1.0f, 1e-6);
    EXPECT_NEAR(c.blueYellow.at<float>(0, 0), 0.0f, 1e-6);
    // yellow: r=g=1/2 -> R'=G'=1/4, B'=0, Y'=1/2: RG=0, BY=-1/2
    EXPECT_NEAR(c.redGreen.at<float>(0, 1), 0.0f, 1e-6);
    EXPECT_NEAR(c.yellow.at<float>(0, 1), 0.5f, 1e-6);
    EXPECT_NEAR(c.blueYellow.at<float>(0, 1), -0.5f, 1e-6);
    // blue: b=1 -> B'=1, Y'=0: BY=1
    EXPECT_NEAR(c.blueYellow.at<float>(0, 2), 1.0f, 1e-6);
    // grey: r=g=b=1/3 -> every opponent channel 0 (Y' = 1/3 - 0 - 1/3)
    EXPECT_NEAR(c.redGreen.at<float>(0, 3), 0.0f, 1e-6);
    EXPECT_NEAR(c.blueYellow.at<float>(0, 3), 0.0f, 1e-6);
    // nearly black: intensity 1/255 < 10% of the maximum -> chromaticity 0
    EXPECT_EQ(c.b.at<float>(0, 4), 0.0f);
    EXPECT_EQ(c.blueYellow.at<float>(0, 4), 0.0f);
}

TEST(Orientation, SeparableGaborEqualsBruteForceConvolution) {
    cv::Mat img(64, 80, CV_32F);
    cv::RNG rng(3);
    rng.fill(img, cv::RNG::UNIFORM, 0.0, 1.0);
    srs::SaliencyParameters p;
    const srs::OrientationFeature o = srs::orientationFeature(img, p);
    const double sigma = p.gaborSigma, k = 2.0 * CV_PI / p.gaborWavelength;
    const int r = static_cast<int>(std::ceil(3.0 * sigma));
    for (size_t t = 0; t < 4; ++t) {
        const double theta = srs::OrientationFeature::kDegrees[t] * CV_PI / 180.0;
        // the 2-D kernel from its definition, made zero-mean with a multiple of the envelope
        cv::Mat g(2 * r + 1, 2 * r + 1, CV_64F), e(2 * r + 1, 2 * r + 1, CV_64F);
        for (int y = -r; y <= r; ++y) {
            for (int x = -r; x <= r; ++x) {
                const double env = std::exp(-(x * x + y * y) / (2.0 * sigma * sigma));
                e.at<double>(y + r, x + r) = env;
                g.at<double>(y + r, x + r) =
                    env * std::cos(k * (x * std::cos(theta) + y * std::sin(theta)));
            }
        }
        g -= (cv::sum(g)[0] / cv::sum(e)[0]) * e;
        g /= cv::norm(g, cv::NORM_L1);
        // brute force at interior pixels
        double worst = 0.0;
        for (int y = r; y < img.rows - r; y += 3) {
            for (int x = r; x < img.cols - r; x += 3) {
                double acc = 0.0;
                for (int v = -r; v <= r; ++v) {
                    for (int u = -r; u <= r; ++u) {
                        acc += g.at<double>(v + r, u + r) * img.at<float>(y + v, x + u);
                    }
                }
                worst = std::max(worst, std::abs(std::abs(acc) - o.responses[t].at<float>(y, x)));
            }
        }
        EXPECT_LT(worst, 1e-5) << "theta " << srs::OrientationFeature::kDegrees[t];
    }
}

TEST(Orientation, FlatImageGivesNoResponseAndStripesPickTheirAngle) {
    const cv::Mat flat(40, 40, CV_32F, cv::Scalar(0.7));
    srs::SaliencyParameters p;
    const srs::OrientationFeature f = srs::orientationFeature(flat, p);
    for (const auto& m : f.responses)
        EXPECT_LT(cv::norm(m, cv::NORM_INF), 1e-5);
    // Vertical stripes (intensity varies along x) at the Gabor wavelength: theta = 0 wins.
    cv::Mat stripes(60, 60, CV_32F);
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 60; ++x) {
            stripes.at<float>(y, x) =
                static_cast<float>(0.5 + 0.5 * std::cos(2 * CV_PI * x / p.gaborWavelength));
        }
    }
    const srs::OrientationFeature s = srs::orientationFeature(stripes, p);
    const cv::Rect inner(15, 15, 30, 30);
    const double r0 = cv::mean(s.responses[0](inner))[0];
    for (size_t t = 1; t < 4; ++t)
        EXPECT_GT(r0, 2.0 * cv::mean(s.responses[t](inner))[0]);
}

TEST(LongEdges, OnlyLongConnectedEdgesSurvive) {
    cv::Mat img(200, 300, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::rectangle(img, cv::Rect(30, 50, 200, 60), cv::Scalar(220, 220, 220), cv::FILLED);
    cv::rectangle(img, cv::Rect(260, 160, 5, 5), cv::Scalar(220, 220, 220), cv::FILLED);
    const cv::Mat i = srs::intensityFeature(img);
    srs::SaliencyParameters p;
    p.longEdgeMinLength = 40;
    const srs::LongEdgeFeature e = srs::longEdgeFeature(i, p);
    EXPECT_GE(e.edgeCount, 2);
    EXPECT_EQ(e.longEdgeCount, 1);  // the big rectangle's outline; the 5x5 square is short
    EXPECT_GT(cv::countNonZero(e.longEdges(cv::Rect(25, 45, 210, 70))), 400);
    EXPECT_EQ(cv::countNonZero(e.longEdges(cv::Rect(250, 150, 25, 25))), 0);
    EXPECT_GT(cv::countNonZero(e.canny(cv::Rect(250, 150, 25, 25))), 0);
}

TEST(Pyramid, EightScalesHalveFrom512x384) {
    const cv::Mat img(384, 512, CV_32F, cv::Scalar(0.25));
    const auto pyr = srs::gaussianPyramid(img, 8);
    ASSERT_EQ(pyr.size(), 8u);
    for (size_t k = 0; k < pyr.size(); ++k) {
        EXPECT_EQ(pyr[k].size(), cv::Size(512 >> k, 384 >> k));
        EXPECT_NEAR(cv::mean(pyr[k])[0], 0.25, 1e-6);  // the Gaussian keeps a constant
    }
}

}  // namespace
