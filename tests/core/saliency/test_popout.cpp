// Pop-out: one odd item among many must win its channel and the saliency map (Itti 1998's
// classic demonstrations), and lie inside a salient ROI.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "srs/error.hpp"
#include "srs/saliency/saliency_map.hpp"
#include "srs/saliency/salient_rois.hpp"

namespace {

cv::Point argmax(const cv::Mat& m) {
    cv::Point p;
    cv::minMaxLoc(m, nullptr, nullptr, nullptr, &p);
    return p;
}

/// Green noise (every pixel a random green of random brightness), one red disc.
cv::Mat redDiscAmongGreenNoise(cv::Point centre, int radius) {
    cv::Mat img(384, 512, CV_8UC3);
    cv::RNG rng(20240601);
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
            img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(rng.uniform(0, 60)),
                                                static_cast<uchar>(rng.uniform(110, 256)),
                                                static_cast<uchar>(rng.uniform(0, 60)));
        }
    }
    // Pure red: intensity 240/765 = 0.31, the green noise's mean (30+183+30)/765 = 0.32, so
    // the disc differs from its surround in colour, hardly in intensity.
    cv::circle(img, centre, radius, cv::Scalar(0, 0, 240), cv::FILLED, cv::LINE_AA);
    return img;
}

TEST(PopOut, RedDiscAmongGreenNoise) {
    const cv::Point centre(352, 150);
    const int radius = 26;
    const cv::Mat img = redDiscAmongGreenNoise(centre, radius);
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    // The global maximum of S_m lies on the disc (the map is 8x coarser: one cell of slack).
    const cv::Point peak = argmax(s.saliency);
    EXPECT_LE(cv::norm(peak - centre), radius + 8.0) << "peak at " << peak;
    // The colour conspicuity map carries the largest weight in S_m where S_m peaks: of the
    // five terms H(C^j) C^j of eq 4.4 at the peak, the colour term is the largest. (The
    // entropy weights H alone do not single colour out: the noise gives the intensity and
    // orientation maps histograms as spread as the colour map's; docs/saliency.md.)
    const cv::Size mapSize = s.mapSize;
    const cv::Point peakMap(std::min(mapSize.width - 1, peak.x * mapSize.width / img.cols),
                            std::min(mapSize.height - 1, peak.y * mapSize.height / img.rows));
    std::string bestKey, all;
    double best = -1.0;
    for (const auto& f : s.features) {
        // the strongest term within one map cell of the peak
        double term = 0.0;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const cv::Point q = peakMap + cv::Point(dx, dy);
                if (q.x < 0 || q.y < 0 || q.x >= mapSize.width || q.y >= mapSize.height)
                    continue;
                term = std::max(term, f.entropy * f.conspicuity.at<float>(q));
            }
        }
        all += f.key + ": H=" + std::to_string(f.entropy) + " term=" + std::to_string(term) + "; ";
        if (term > best)
            best = term, bestKey = f.key;
    }
    EXPECT_EQ(bestKey, "col") << all;
    EXPECT_GT(s.feature("col").entropy, 0.0);
    const srs::RoiResult rois = srs::extractSalientRois(s.depthWeighted, s.frameSize, p);
    ASSERT_FALSE(rois.rois.empty());
    EXPECT_NE(rois.labels.at<unsigned short>(centre), 0) << "the disc is in no ROI";
    EXPECT_EQ(rois.labels.type(), CV_16UC1);
    EXPECT_EQ(rois.labels.size(), img.size());
}

TEST(PopOut, VerticalBarAmongHorizontalBarsWinsOrientation) {
    cv::Mat img(384, 512, CV_8UC3, cv::Scalar(150, 150, 150));
    const cv::Point odd(5, 3);  // grid cell of the vertical bar
    cv::Point oddCentre;
    for (int gy = 0; gy < 8; ++gy) {
        for (int gx = 0; gx < 10; ++gx) {
            const cv::Point c(32 + gx * 50, 24 + gy * 48);
            const bool vertical = gx == odd.x && gy == odd.y;
            if (vertical)
                oddCentre = c;
            const cv::Size half = vertical ? cv::Size(2, 12) : cv::Size(12, 2);
            cv::rectangle(img, c - cv::Point(half.width, half.height),
                          c + cv::Point(half.width, half.height), cv::Scalar(20, 20, 20),
                          cv::FILLED);
        }
    }
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    const cv::Mat& ort = s.feature("ort").conspicuity;
    const double scale = static_cast<double>(img.cols) / ort.cols;
    const cv::Point peak = argmax(ort);
    const cv::Point2d peakWorking((peak.x + 0.5) * scale, (peak.y + 0.5) * scale);
    EXPECT_LE(cv::norm(peakWorking - cv::Point2d(oddCentre)), 20.0)
        << "orientation peak at " << peakWorking << ", bar at " << oddCentre;
}

TEST(Saliency, GreyscaleFrameHasNoColourAndDoesNotThrow) {
    cv::Mat grey(300, 400, CV_8UC1);
    cv::RNG rng(7);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(grey, p);
    EXPECT_EQ(s.feature("col").entropy, 0.0);
    EXPECT_EQ(s.saliencyFrame.size(), grey.size());
    EXPECT_EQ(s.saliency.size(), cv::Size(512, 384));
}

TEST(Saliency, BadInputThrowsSrsError) {
    const srs::SaliencyParameters p;
    EXPECT_THROW((void)srs::computeSaliency(cv::Mat(), p), srs::Error);
    EXPECT_THROW((void)srs::computeSaliency(cv::Mat(10, 10, CV_16UC3), p), srs::Error);
    const cv::Mat img(100, 120, CV_8UC3, cv::Scalar(1, 2, 3));
    EXPECT_THROW((void)srs::computeSaliency(img, p, cv::Mat(10, 10, CV_8UC3)), srs::Error);
    EXPECT_THROW((void)srs::computeSaliency(img, p, cv::Mat::zeros(10, 10, CV_8UC1)), srs::Error);
    srs::SaliencyParameters bad;
    bad.centreMax = 5;  // 5 + 4 > 8 scales
    EXPECT_THROW((void)srs::computeSaliency(img, bad), srs::Error);
    EXPECT_THROW((void)srs::extractSalientRois(cv::Mat(), cv::Size(10, 10), p), srs::Error);
}

TEST(Saliency, FlatFrameGivesZeroMapsAndNoRoi) {
    const cv::Mat img(200, 300, CV_8UC3, cv::Scalar(90, 120, 150));
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    EXPECT_EQ(cv::countNonZero(s.saliency), 0);
    const srs::RoiResult r = srs::extractSalientRois(s.depthWeighted, s.frameSize, p);
    EXPECT_TRUE(r.rois.empty());
    EXPECT_EQ(cv::countNonZero(r.labels), 0);
}

TEST(Saliency, DepthWeightingMovesTheWinnerToTheNearSide) {
    // Two equal red discs; D̂_prox says the left half is near (1) and the right far (0.1).
    cv::Mat img = redDiscAmongGreenNoise(cv::Point(128, 192), 24);
    cv::circle(img, cv::Point(384, 192), 24, cv::Scalar(0, 0, 240), cv::FILLED, cv::LINE_AA);
    cv::Mat prox(384, 512, CV_32F, cv::Scalar(0.1));
    prox.colRange(0, 256).setTo(1.0);
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(img, p, prox);
    ASSERT_FALSE(s.proximity.empty());
    EXPECT_LT(argmax(s.depthWeighted).x, 256);
    // S_dm = D̂_prox x S_m (eq 4.5) pixel by pixel, up to the common scale.
    const cv::Point q = argmax(s.saliency);
    const double ratio =
        s.depthWeighted.at<float>(q) / (s.proximity.at<float>(q) * s.saliency.at<float>(q));
    const cv::Point r(argmax(s.depthWeighted));
    EXPECT_NEAR(s.depthWeighted.at<float>(r),
                ratio * s.proximity.at<float>(r) * s.saliency.at<float>(r), 1e-5);
    // Without proximity S_dm is S_m.
    const srs::SaliencyResult plain = srs::computeSaliency(img, p);
    EXPECT_EQ(cv::norm(plain.depthWeighted, plain.saliency, cv::NORM_INF), 0.0);
    // In two steps (as the encoder runs it: S_m while SURF works, then eq 4.5)
    // the same maps, exactly; weighting again with no proximity undoes it.
    srs::SaliencyResult split = srs::computeSaliencyMap(img, p);
    EXPECT_EQ(cv::norm(split.depthWeighted, plain.saliency, cv::NORM_INF), 0.0);
    srs::weightByProximity(split, prox, p);
    EXPECT_EQ(cv::norm(split.depthWeighted, s.depthWeighted, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(split.depthWeightedFrame, s.depthWeightedFrame, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(split.proximity, s.proximity, cv::NORM_INF), 0.0);
    srs::weightByProximity(split, cv::Mat(), p);
    EXPECT_TRUE(split.proximity.empty());
    EXPECT_EQ(cv::norm(split.depthWeighted, plain.saliency, cv::NORM_INF), 0.0);
    EXPECT_THROW(srs::weightByProximity(split, cv::Mat(384, 512, CV_32FC3, cv::Scalar::all(1)), p),
                 srs::Error);
}

TEST(Saliency, DeterministicAndKeepsEveryIntermediate) {
    const cv::Mat img = redDiscAmongGreenNoise(cv::Point(100, 100), 20);
    const srs::SaliencyParameters p;
    // OpenCV's default thread count first (TBB ignores later increases), then one thread.
    const int threads = cv::getNumThreads();
    const srs::SaliencyResult b = srs::computeSaliency(img, p);
    const srs::RoiResult rb = srs::extractSalientRois(b.depthWeighted, b.frameSize, p);
    cv::setNumThreads(1);
    const srs::SaliencyResult a = srs::computeSaliency(img, p);
    const srs::RoiResult ra = srs::extractSalientRois(a.depthWeighted, a.frameSize, p);
    cv::setNumThreads(threads);
    // bit-identical whatever the thread count
    EXPECT_EQ(cv::norm(a.saliency, b.saliency, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a.depthWeightedFrame, b.depthWeightedFrame, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(ra.labels, rb.labels, cv::NORM_INF), 0.0);
    EXPECT_EQ(ra.tEdgeSequence(), rb.tEdgeSequence());
    ASSERT_EQ(a.features.size(), 5u);
    for (const auto& f : a.features) {
        EXPECT_EQ(f.differences.size(), 6u) << f.key;
        for (const auto& ch : f.channels)
            EXPECT_EQ(ch.pyramid.size(), 8u) << ch.name;
        EXPECT_EQ(f.channels.front().pyramid.back().size(), cv::Size(4, 3));
        EXPECT_EQ(f.conspicuity.size(), cv::Size(64, 48));
    }
    // c in {2,3,4}, s = c + {3,4} (eq 4.2)
    const auto& d = a.feature("int").differences;
    EXPECT_EQ(d[0].centre, 2);
    EXPECT_EQ(d[0].surround, 5);
    EXPECT_EQ(d[5].centre, 4);
    EXPECT_EQ(d[5].surround, 8);
    EXPECT_EQ(d[0].map.size(), cv::Size(256, 192));
}

TEST(Saliency, OtherWorkingSizeAndMapScale) {
    srs::SaliencyParameters p;
    p.workingWidth = 321;  // odd sizes: the pyramid rounds up, like cv::pyrDown
    p.workingHeight = 239;
    p.mapScale = 3;
    const cv::Mat img = redDiscAmongGreenNoise(cv::Point(352, 150), 26);
    const srs::SaliencyResult s = srs::computeSaliency(img, p);
    EXPECT_EQ(s.workingSize, cv::Size(321, 239));
    EXPECT_EQ(s.mapSize, cv::Size(81, 60));
    EXPECT_EQ(s.feature("int").conspicuity.size(), s.mapSize);
    EXPECT_EQ(s.saliencyFrame.size(), img.size());
    const cv::Point peak = argmax(s.saliencyFrame);
    EXPECT_LE(cv::norm(peak - cv::Point(352, 150)), 26 + 16.0);
}

}  // namespace
