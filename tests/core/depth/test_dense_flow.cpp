// The dense flow of a sideways pair (issue 20, core/depth/dense_flow.hpp): DIS
// both ways with a forward-backward check, and LK tracking from a given match,
// on frames whose true flow is known because they were made by shifting.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "srs/depth/dense_flow.hpp"
#include "srs/error.hpp"

namespace {

using srs::DenseFlowParameters;

/// Smoothed uniform noise: texture at every scale DIS and LK look at.
cv::Mat texture(cv::Size size, std::uint64_t seed) {
    cv::RNG rng(seed);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
    cv::GaussianBlur(noise, noise, {0, 0}, 1.5);
    cv::normalize(noise, noise, 20, 235, cv::NORM_MINMAX);
    cv::Mat out;
    noise.convertTo(out, CV_8U);
    return out;
}

/// `image` moved by (dx, dy): the pixel at p in the result is image(p − d), so
/// the true flow from `image` to the result is d everywhere.
cv::Mat shifted(const cv::Mat& image, float dx, float dy) {
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat out;
    cv::warpAffine(image, out, m, image.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    return out;
}

TEST(DenseFlow, RecoversAKnownSubPixelShiftBothWays) {
    const cv::Mat f1 = texture({320, 240}, 1);
    const cv::Mat f2 = shifted(f1, -6.4f, 0.3f);  // the scene moves left: u = x1 − x2 = 6.4
    const srs::DenseFlowField field = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    ASSERT_EQ(field.forward.size(), f1.size());
    ASSERT_EQ(field.backward.type(), CV_32FC2);
    double worst = 0;
    int trusted = 0, samples = 0;
    for (int y = 40; y < 200; y += 13)
        for (int x = 40; x < 280; x += 17) {
            const auto s = srs::sampleDenseFlow(field, static_cast<float>(x) + 0.25f,
                                                static_cast<float>(y) + 0.5f, {});
            ++samples;
            trusted += s.trusted ? 1 : 0;
            worst = std::max(
                {worst, std::abs(s.x2 - (x + 0.25 - 6.4)), std::abs(s.y2 - (y + 0.5 + 0.3))});
        }
    EXPECT_LT(worst, 0.1) << "px from the true end point";
    EXPECT_EQ(trusted, samples) << "a pure shift comes back within 0.5 px everywhere";
}

TEST(DenseFlow, ForwardBackwardCheckFailsWhereTheBackgroundIsCovered) {
    // A textured square in front moves 12 px left, the background 2 px: the
    // background just left of the square is covered in f2, so its flow cannot
    // come back; the square and the open background do.
    const cv::Mat background = texture({320, 240}, 2), square = texture({320, 240}, 3);
    const cv::Rect box(140, 80, 80, 80);
    auto compose = [&](float front, float back) {
        cv::Mat out = shifted(background, back, 0);
        const cv::Mat moved = shifted(square, front, 0);
        const cv::Rect at(box.x + static_cast<int>(front), box.y, box.width, box.height);
        moved(at).copyTo(out(at));
        return out;
    };
    const cv::Mat f1 = compose(0, 0), f2 = compose(-12, -2);
    const srs::DenseFlowField field = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    auto trustedShare = [&](cv::Rect region, float expectedU) {
        int trusted = 0, right = 0, n = 0;
        for (int y = region.y; y < region.y + region.height; y += 4)
            for (int x = region.x; x < region.x + region.width; x += 4) {
                const auto s =
                    srs::sampleDenseFlow(field, static_cast<float>(x), static_cast<float>(y), {});
                ++n;
                if (s.trusted) {
                    ++trusted;
                    right += std::abs((static_cast<float>(x) - s.x2) - expectedU) < 0.5f ? 1 : 0;
                }
            }
        return std::pair{static_cast<double>(trusted) / n,
                         trusted ? static_cast<double>(right) / trusted : 0.0};
    };
    const auto [inside, insideRight] = trustedShare({160, 100, 40, 40}, 12.0f);
    const auto [open, openRight] = trustedShare({30, 60, 60, 120}, 2.0f);
    const auto [covered, coveredRight] = trustedShare({131, 100, 6, 40}, 2.0f);  // 10 px wide strip
    (void)coveredRight;
    EXPECT_GT(inside, 0.9);
    EXPECT_GT(insideRight, 0.95);
    EXPECT_GT(open, 0.9);
    EXPECT_GT(openRight, 0.95);
    EXPECT_LT(covered, 0.2) << "the covered background is not trusted";
}

// The error map the studio shows is the per-pixel round trip, computed by hand here on
// fields made by hand: forward (3, 0) and backward (-2, 0) give |3 - 2| = 1 wherever
// x + 3 stays inside the frame (+inf beyond), and it is what sampleDenseFlow reads.
TEST(DenseFlow, ForwardBackwardErrorMapIsTheRoundTripOfEveryPixel) {
    srs::DenseFlowField field;
    field.forward = cv::Mat(20, 30, CV_32FC2, cv::Scalar(3.0f, 0.0f));
    field.backward = cv::Mat(20, 30, CV_32FC2, cv::Scalar(-2.0f, 0.0f));
    field.backward(cv::Rect(10, 5, 1, 1)).setTo(cv::Scalar(-3.0f, 4.0f));  // (7, 5) -> (10, 5)
    const cv::Mat error = srs::forwardBackwardErrorMap(field);
    ASSERT_EQ(error.type(), CV_32F);
    ASSERT_EQ(error.size(), cv::Size(30, 20));
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 30; ++x) {
            const float e = error.at<float>(y, x);
            if (x + 3 > 29) {
                EXPECT_TRUE(std::isinf(e)) << x << "," << y;
            } else if (x == 7 && y == 5) {
                EXPECT_FLOAT_EQ(e, 4.0f);  // |(3, 0) + (-3, 4)|
            } else {                       // at whole pixels the bilinear read is the pixel itself
                EXPECT_FLOAT_EQ(e, 1.0f) << x << "," << y;
            }
            const auto sample =
                srs::sampleDenseFlow(field, static_cast<float>(x), static_cast<float>(y), {});
            EXPECT_EQ(sample.forwardBackwardError, e) << x << "," << y;
        }
    EXPECT_THROW((void)srs::forwardBackwardErrorMap({}), srs::Error);
}

TEST(DenseFlow, SameValuesForAnyThreadCountAndWhenReused) {
    const cv::Mat f1 = texture({200, 160}, 4);
    const cv::Mat f2 = shifted(f1, -3.7f, 0.0f);
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const srs::DenseFlowField one = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    cv::setNumThreads(std::max(2, threads));
    const srs::DenseFlowField two = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    const srs::DenseFlowField again = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    cv::setNumThreads(threads);
    for (const auto* f : {&two, &again}) {
        EXPECT_EQ(cv::norm(one.forward, f->forward, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(one.backward, f->backward, cv::NORM_INF), 0.0);
    }
    // another frame in between does not leak into the next result
    (void)srs::computeDenseFlow(texture({200, 160}, 5), f1, DenseFlowParameters{});
    const srs::DenseFlowField after = srs::computeDenseFlow(f1, f2, DenseFlowParameters{});
    EXPECT_EQ(cv::norm(one.forward, after.forward, cv::NORM_INF), 0.0);
}

// The default checks the full-size forward flow with a backward flow at half size
// (depth.dense_backward_finest_scale 1): the backward flow is what one DIS at that
// level computes, the forward one is unchanged by it, and a pure shift still comes
// back within the default's 1 px everywhere; alternating the two settings (and a
// third in between) reuses nothing across them.
TEST(DenseFlow, ABackwardFlowAtHalfSizeChecksTheFullSizeForwardFlow) {
    const cv::Mat f1 = texture({320, 240}, 7);
    const cv::Mat f2 = shifted(f1, -4.6f, 0.2f);
    DenseFlowParameters half;
    half.backwardFinestScale = 1;
    EXPECT_EQ(srs::backwardFlowParameters(half).finestScale, 1);
    EXPECT_EQ(srs::backwardFlowParameters(DenseFlowParameters{}).finestScale, 0);
    const srs::DenseFlowField field = srs::computeDenseFlow(f1, f2, half);
    EXPECT_EQ(field.parameters.backwardFinestScale, 1);
    DenseFlowParameters level1;
    level1.finestScale = 1;
    (void)srs::denseFlowOneWay(f1, f2, [] {  // a third setting in between
        DenseFlowParameters p;
        p.finestScale = 2;
        return p;
    }());
    const cv::Mat backward = srs::denseFlowOneWay(f2, f1, level1);
    const cv::Mat forward = srs::denseFlowOneWay(f1, f2, DenseFlowParameters{});
    EXPECT_EQ(cv::norm(field.backward, backward, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(field.forward, forward, cv::NORM_INF), 0.0);
    ASSERT_EQ(field.backward.size(), f1.size());  // upsampled by DIS itself
    DenseFlowParameters check = half;
    check.forwardBackwardTolerancePx = 1.0;
    int trusted = 0, samples = 0;
    double worst = 0;
    for (int y = 40; y < 200; y += 13)
        for (int x = 40; x < 280; x += 17) {
            const auto s =
                srs::sampleDenseFlow(field, static_cast<float>(x), static_cast<float>(y), check);
            ++samples;
            trusted += s.trusted ? 1 : 0;
            worst = std::max(worst, static_cast<double>(s.forwardBackwardError));
        }
    EXPECT_EQ(trusted, samples) << "worst round trip " << worst << " px";
}

TEST(DenseFlow, TrackingFromAMatchOnePixelOffFindsTheShift) {
    const cv::Mat f1 = texture({320, 240}, 6);
    const cv::Mat f2 = shifted(f1, -5.3f, 0.0f);
    std::vector<srs::FlowCorrespondence> matches;
    for (int i = 0; i < 20; ++i) {
        const float x = 60.0f + 10.0f * static_cast<float>(i),
                    y = 60.0f + 6.0f * static_cast<float>(i);
        matches.push_back({x, y, x - 5.3f + 1.0f, y - 0.8f, i});  // the guess is off
    }
    const auto tracked = srs::trackFlows(f1, f2, matches, {});
    ASSERT_EQ(tracked.size(), matches.size());
    for (std::size_t i = 0; i < matches.size(); ++i) {
        EXPECT_TRUE(tracked[i].trusted) << i;
        EXPECT_NEAR(tracked[i].x2, matches[i].x1 - 5.3f, 0.1) << i;  // LK: biased by ~0.05 px
        EXPECT_NEAR(tracked[i].y2, matches[i].y1, 0.1) << i;
    }
}

TEST(DenseFlow, BadInputIsRefusedByName) {
    const cv::Mat grey = texture({64, 48}, 7);
    cv::Mat colour;
    cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
    EXPECT_THROW((void)srs::computeDenseFlow(colour, colour, {}), srs::Error);
    EXPECT_THROW((void)srs::computeDenseFlow(grey, grey(cv::Rect(0, 0, 32, 32)), {}), srs::Error);
    DenseFlowParameters p;
    p.preset = 7;
    try {
        (void)srs::computeDenseFlow(grey, grey, p);
        FAIL() << "accepted preset 7";
    } catch (const srs::Error& e) {
        EXPECT_NE(std::string(e.what()).find("dense_flow_preset"), std::string::npos);
    }
    // outside the frame: not trusted, never a crash
    const auto field = srs::computeDenseFlow(grey, grey, {});
    EXPECT_FALSE(srs::sampleDenseFlow(field, -3, 10, {}).trusted);
    EXPECT_FALSE(srs::sampleDenseFlow(field, 10, 480, {}).trusted);
    EXPECT_FALSE(srs::sampleDenseFlow(field, NAN, 10, {}).trusted);
}

}  // namespace
