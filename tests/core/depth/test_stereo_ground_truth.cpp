// Real stereo pairs with true disparity: Debian's aloeL/aloeR/aloeGT (opencv-doc)
// and the Middlebury 2005/2006 manifest in the shared data. Correspondences come
// from an OpenCV-only sparse matcher (depth_test_support.hpp): our own SURF is
// another stage. Disparity is proportional to 1 / Z, so d_prox must rank like it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "depth/depth_test_support.hpp"
#include "srs/depth/ordinal_depth.hpp"

namespace srs {
namespace {

namespace fs = std::filesystem;

struct PairScore {
    std::size_t correspondences = 0, scored = 0;
    double rhoBefore = 0, rhoAfter = 0;
};

// d_prox of each kept correspondence against the true disparity at its
// frame-1 pixel (invalid pixels skipped).
PairScore scorePair(const cv::Mat& left, const cv::Mat& right, const cv::Mat& disparity,
                    int invalidValue, int maxCorners, int half,
                    const DepthParameters& parameters = DepthParameters{}) {
    const int maxDisparity = static_cast<int>(parameters.maxFlowFraction * left.cols);
    const auto matches = test::matchRectifiedPair(left, right, maxDisparity, maxCorners, half);
    const OrdinalDepthResult r = estimateOrdinalDepth(matches, left.size(), parameters);
    std::vector<double> before, after, truth;
    for (std::size_t i : r.kept) {
        const int x = cvRound(matches[i].x1), y = cvRound(matches[i].y1);
        const int value = disparity.at<std::uint8_t>(y, x);
        if (value == invalidValue)
            continue;
        before.push_back(r.proximity[i]);
        after.push_back(r.proximityAfterAhc[i]);
        truth.push_back(value);
    }
    PairScore score;
    score.correspondences = matches.size();
    score.scored = truth.size();
    if (truth.size() >= 3) {
        score.rhoBefore = test::spearmanRho(before, truth);
        score.rhoAfter = test::spearmanRho(after, truth);
    }
    return score;
}

TEST(StereoGroundTruth, DebianAloe) {
    const fs::path dir = SRS_OPENCV_SAMPLES;
    if (!fs::exists(dir / "aloeL.jpg") || !fs::exists(dir / "aloeR.jpg") ||
        !fs::exists(dir / "aloeGT.png"))
        GTEST_SKIP() << "aloeL/aloeR/aloeGT not installed (opencv-doc)";
    const cv::Mat left = cv::imread((dir / "aloeL.jpg").string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat right = cv::imread((dir / "aloeR.jpg").string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat truth = cv::imread((dir / "aloeGT.png").string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(left.empty() || right.empty() || truth.empty());
    ASSERT_EQ(left.size(), truth.size());
    const PairScore s = scorePair(left, right, truth, 0, 2000, 7);
    std::printf("aloe: %zu correspondences, %zu scored, Spearman rho %.4f before AHC, %.4f after\n",
                s.correspondences, s.scored, s.rhoBefore, s.rhoAfter);
    ASSERT_GE(s.scored, 200u);
    EXPECT_GE(s.rhoBefore, 0.85);
    RecordProperty("aloe_rho_before_ahc", std::to_string(s.rhoBefore));
    RecordProperty("aloe_rho_after_ahc", std::to_string(s.rhoAfter));
}

TEST(StereoGroundTruth, Middlebury2005And2006) {
    const fs::path root = fs::path(SRS_SHARED_DATA) / "depth" / "middlebury-2005-2006";
    if (!fs::exists(root / "manifest.json"))
        GTEST_SKIP() << "no " << root / "manifest.json";
    std::ifstream in(root / "manifest.json");
    const nlohmann::json manifest = nlohmann::json::parse(in);
    double sumBefore = 0, sumAfter = 0;
    int pairs = 0;
    for (const auto& pair : manifest.at("pairs")) {
        const std::string id = pair.at("id");
        const cv::Mat left = cv::imread((root / pair.at("frames")[0].get<std::string>()).string(),
                                        cv::IMREAD_GRAYSCALE);
        const cv::Mat right = cv::imread((root / pair.at("frames")[1].get<std::string>()).string(),
                                         cv::IMREAD_GRAYSCALE);
        const cv::Mat truth = cv::imread((root / pair.at("disparity").get<std::string>()).string(),
                                         cv::IMREAD_GRAYSCALE);
        ASSERT_FALSE(left.empty() || right.empty() || truth.empty()) << id;
        const PairScore s = scorePair(left, right, truth, pair.value("invalid_value", 0), 1500, 5);
        std::printf("%-10s %5zu correspondences %5zu scored  rho %.4f  after AHC %.4f\n",
                    id.c_str(), s.correspondences, s.scored, s.rhoBefore, s.rhoAfter);
        EXPECT_GE(s.scored, 50u) << id;
        sumBefore += s.rhoBefore;
        sumAfter += s.rhoAfter;
        ++pairs;
    }
    ASSERT_GT(pairs, 0);
    std::printf("mean over %d pairs: rho %.4f before AHC, %.4f after\n", pairs, sumBefore / pairs,
                sumAfter / pairs);
    EXPECT_GE(sumBefore / pairs, 0.9);
    RecordProperty("middlebury_mean_rho_before_ahc", std::to_string(sumBefore / pairs));
    RecordProperty("middlebury_mean_rho_after_ahc", std::to_string(sumAfter / pairs));
}

// Not a check: mean rho after AHC on the Middlebury pairs for other N_clust
// fractions and linkages (the table of docs/depth.md).
TEST(StereoGroundTruth, DISABLED_MiddleburyAhcSweep) {
    const fs::path root = fs::path(SRS_SHARED_DATA) / "depth" / "middlebury-2005-2006";
    if (!fs::exists(root / "manifest.json"))
        GTEST_SKIP() << "no " << root / "manifest.json";
    std::ifstream in(root / "manifest.json");
    const nlohmann::json manifest = nlohmann::json::parse(in);
    struct Pair {
        cv::Mat left, right, truth;
    };
    std::vector<Pair> pairs;
    for (const auto& pair : manifest.at("pairs"))
        pairs.push_back({cv::imread((root / pair.at("frames")[0].get<std::string>()).string(),
                                    cv::IMREAD_GRAYSCALE),
                         cv::imread((root / pair.at("frames")[1].get<std::string>()).string(),
                                    cv::IMREAD_GRAYSCALE),
                         cv::imread((root / pair.at("disparity").get<std::string>()).string(),
                                    cv::IMREAD_GRAYSCALE)});
    const char* names[] = {"single", "average", "ward"};
    for (double fraction : {0.25, 0.2, 0.1, 0.05, 0.02, 0.01})
        for (AhcLinkage linkage : {AhcLinkage::Single, AhcLinkage::Average, AhcLinkage::Ward}) {
            DepthParameters parameters;
            parameters.clusterFraction = fraction;
            parameters.linkage = linkage;
            double before = 0, after = 0;
            int undefined = 0;  // one layer only: d_prox constant, rho undefined
            for (const Pair& p : pairs) {
                const PairScore s = scorePair(p.left, p.right, p.truth, 0, 1500, 5, parameters);
                before += s.rhoBefore;
                if (std::isnan(s.rhoAfter))
                    ++undefined;
                else
                    after += s.rhoAfter;
            }
            std::printf(
                "cluster_fraction %.2f linkage %-7s mean rho %.4f before AHC, %.4f after "
                "(%d pairs with a single layer left out)\n",
                fraction, names[static_cast<int>(linkage)], before / pairs.size(),
                after / (pairs.size() - undefined), undefined);
        }
}

// Not a check: writes the figures of docs/depth.md into $SRS_DEPTH_FIGURES.
TEST(StereoGroundTruth, DISABLED_WriteAloeFigures) {
    const char* out = std::getenv("SRS_DEPTH_FIGURES");
    const fs::path dir = SRS_OPENCV_SAMPLES;
    if (out == nullptr || !fs::exists(dir / "aloeL.jpg"))
        GTEST_SKIP() << "set SRS_DEPTH_FIGURES";
    const fs::path target = out;
    fs::create_directories(target);
    const cv::Mat colour = cv::imread((dir / "aloeL.jpg").string(), cv::IMREAD_COLOR);
    cv::Mat left, right;
    cv::cvtColor(colour, left, cv::COLOR_BGR2GRAY);
    right = cv::imread((dir / "aloeR.jpg").string(), cv::IMREAD_GRAYSCALE);
    const cv::Mat truth = cv::imread((dir / "aloeGT.png").string(), cv::IMREAD_GRAYSCALE);
    const DepthParameters parameters;
    const auto matches = test::matchRectifiedPair(
        left, right, static_cast<int>(parameters.maxFlowFraction * left.cols), 2000, 7);
    const OrdinalDepthResult r = estimateOrdinalDepth(matches, left.size(), parameters);
    const double scale = 0.5;
    auto save = [&](const std::string& name, const cv::Mat& image) {
        cv::Mat small;
        cv::resize(image, small, cv::Size(), scale, scale, cv::INTER_AREA);
        cv::imwrite((target / name).string(), small, {cv::IMWRITE_PNG_COMPRESSION, 9});
    };
    auto jet = [](double value) {  // value in [0, 1] -> BGR of the jet colour map
        cv::Mat one(1, 1, CV_8U, cv::Scalar(cvRound(255 * std::clamp(value, 0.0, 1.0))));
        cv::Mat mapped;
        cv::applyColorMap(one, mapped, cv::COLORMAP_JET);
        const cv::Vec3b c = mapped.at<cv::Vec3b>(0, 0);
        return cv::Scalar(c[0], c[1], c[2]);
    };
    // Flow arrows from frame-1 keypoints to their frame-2 positions, coloured by d_prox.
    cv::Mat flow = colour.clone();
    for (std::size_t i : r.kept)
        cv::arrowedLine(flow, cv::Point(cvRound(matches[i].x1), cvRound(matches[i].y1)),
                        cv::Point(cvRound(matches[i].x2), cvRound(matches[i].y2)),
                        jet(r.proximity[i]), 2, cv::LINE_AA, 0, 0.15);
    save("aloe_flow.png", flow);
    // AHC layers: each keypoint as a disc coloured by its adjusted d_prox.
    cv::Mat layers = colour / 3;
    for (std::size_t i : r.kept)
        cv::circle(layers, cv::Point(cvRound(matches[i].x1), cvRound(matches[i].y1)), 6,
                   jet(r.proximityAfterAhc[i]), cv::FILLED, cv::LINE_AA);
    save("aloe_layers.png", layers);
    cv::Mat dense8, denseColour;
    r.denseProximity.convertTo(dense8, CV_8U, 255.0);
    cv::applyColorMap(dense8, denseColour, cv::COLORMAP_JET);
    save("aloe_dense_proximity.png", denseColour);
    cv::Mat truthColour;
    double high = 0;
    cv::minMaxLoc(truth, nullptr, &high);
    cv::Mat truth8;
    truth.convertTo(truth8, CV_8U, 255.0 / high);
    cv::applyColorMap(truth8, truthColour, cv::COLORMAP_JET);
    truthColour.setTo(cv::Scalar(0, 0, 0), truth == 0);
    save("aloe_true_disparity.png", truthColour);
    std::printf("%zu matches, %zu kept, %d layers; figures in %s\n", matches.size(), r.kept.size(),
                r.clusterCount, target.string().c_str());
}

}  // namespace
}  // namespace srs
