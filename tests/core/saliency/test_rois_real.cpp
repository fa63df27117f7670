// Salient ROIs (sec 4.5): step images, t_edge sequence and L_m, on generated maps and on every
// image of the recognition sets in ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "srs/saliency/saliency_map.hpp"
#include "srs/saliency/salient_rois.hpp"

namespace {

namespace fs = std::filesystem;

TEST(Rois, ThreeBlobsGiveThreeLabelledRoisAtFrameResolution) {
    // Three Gaussian blobs on a working-size map; the frame is twice as large.
    cv::Mat sdm = cv::Mat::zeros(384, 512, CV_32F);
    const std::vector<cv::Point> centres{{100, 100}, {300, 250}, {430, 90}};
    for (const auto& c : centres) {
        for (int y = 0; y < sdm.rows; ++y) {
            for (int x = 0; x < sdm.cols; ++x) {
                const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
                sdm.at<float>(y, x) += static_cast<float>(std::exp(-d2 / (2 * 20.0 * 20.0)));
            }
        }
    }
    srs::SaliencyParameters p;
    p.roiMin = 2;
    p.roiMax = 5;
    const cv::Size frame(1024, 768);
    const srs::RoiResult r = srs::extractSalientRois(sdm, frame, p);
    ASSERT_TRUE(r.converged);
    ASSERT_EQ(r.rois.size(), 3u);
    EXPECT_EQ(r.labels.type(), CV_16UC1);
    EXPECT_EQ(r.labels.size(), frame);
    EXPECT_EQ(r.tEdgeSequence().front(), p.tEdgeInitial);
    EXPECT_FALSE(r.iterations.front().edges.empty());
    std::set<int> labelsAtCentres;
    for (const auto& c : centres) {
        const int label = r.labels.at<unsigned short>(c * 2);
        EXPECT_NE(label, 0);
        labelsAtCentres.insert(label);
        // the ROI box holds the centre
        const auto& roi = r.rois[static_cast<size_t>(label - 1)];
        EXPECT_TRUE(roi.box.contains(c * 2));
        EXPECT_EQ(roi.area, cv::countNonZero(r.labels == label));
    }
    EXPECT_EQ(labelsAtCentres.size(), 3u);
    EXPECT_EQ(r.labels.at<unsigned short>(700, 20), 0);  // background
}

TEST(Rois, TEdgeMovesUpWhenThereAreTooManyAndKeepsTheMostSalient) {
    // Twelve blobs of decreasing height; at most 4 ROIs wanted.
    cv::Mat sdm = cv::Mat::zeros(384, 512, CV_32F);
    for (int i = 0; i < 12; ++i) {
        const cv::Point c(50 + (i % 4) * 130, 70 + (i / 4) * 120);
        cv::circle(sdm, c, 22, cv::Scalar(1.0 - 0.06 * i), cv::FILLED);
    }
    cv::GaussianBlur(sdm, sdm, cv::Size(0, 0), 6.0);
    srs::SaliencyParameters p;
    p.roiMin = 2;
    p.roiMax = 4;
    p.tEdgeInitial = 0.05;
    const srs::RoiResult r = srs::extractSalientRois(sdm, sdm.size(), p);
    ASSERT_GE(r.iterations.size(), 2u);
    EXPECT_GT(r.iterations[1].tEdge, r.iterations[0].tEdge);
    EXPECT_GE(static_cast<int>(r.rois.size()), p.roiMin);
    EXPECT_LE(static_cast<int>(r.rois.size()), p.roiMax);
    // the brightest blob (i = 0) is kept
    EXPECT_NE(r.labels.at<unsigned short>(70, 50), 0);
}

/// t_edge values of the one-pass sweep that justifies the defaults (docs/saliency.md).
const std::vector<double> kSweep{0.2, 0.3, 0.4, 0.6};

struct Counted {
    int images = 0;
    int converged = 0;
    int onePass = 0;
    std::map<size_t, int> histogram;
    std::vector<std::vector<int>> sweep = std::vector<std::vector<int>>(kSweep.size());
    std::vector<double> cover;  ///< fraction of the frame inside ROIs
};

int median(std::vector<int> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

TEST(Rois, CountWithinRangeOnEveryRecognitionImage) {
    const fs::path root = fs::path(SRS_SHARED_DATA) / "recognition";
    if (!fs::exists(root))
        GTEST_SKIP() << root << " absent";
    const srs::SaliencyParameters p;
    std::map<std::string, Counted> perSet;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& entry : fs::directory_iterator(root)) {
        const fs::path manifest = entry.path() / "manifest.json";
        if (!fs::exists(manifest))
            continue;
        std::ifstream in(manifest);
        const nlohmann::json j = nlohmann::json::parse(in);
        std::set<std::string> frames;
        for (const char* key : {"references", "tests"}) {
            if (!j.contains(key))
                continue;
            for (const auto& e : j[key]) {
                for (const auto& f : e["frames"])
                    frames.insert(f.get<std::string>());
            }
        }
        Counted& c = perSet[entry.path().filename().string()];
        for (const auto& f : frames) {
            const fs::path file = fs::path(f).is_absolute() ? fs::path(f) : entry.path() / f;
            const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
            ASSERT_FALSE(img.empty()) << file;
            const srs::SaliencyResult s = srs::computeSaliency(img, p);
            const srs::RoiResult r = srs::extractSalientRois(s.depthWeighted, s.frameSize, p);
            EXPECT_GE(static_cast<int>(r.rois.size()), p.roiMin) << file;
            EXPECT_LE(static_cast<int>(r.rois.size()), p.roiMax) << file;
            ++c.images;
            c.converged += r.converged ? 1 : 0;
            c.onePass += r.iterations.size() == 1 ? 1 : 0;
            ++c.histogram[r.rois.size()];
            c.cover.push_back(static_cast<double>(cv::countNonZero(r.labels)) /
                              static_cast<double>(r.labels.total()));
            // One pass at each t_edge of the sweep, no adjustment: the raw ROI count.
            for (size_t k = 0; k < kSweep.size(); ++k) {
                srs::SaliencyParameters one = p;
                one.tEdgeInitial = kSweep[k];
                one.roiMaxIterations = 1;
                one.roiMin = 1;
                one.roiMax = 1000;
                c.sweep[k].push_back(
                    srs::extractSalientRois(s.depthWeighted, s.frameSize, one).iterations[0].count);
            }
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& [set, c] : perSet) {
        std::string h;
        for (const auto& [n, k] : c.histogram)
            h += " " + std::to_string(n) + ":" + std::to_string(k);
        std::printf("[ rois ] %-22s %3d images, %3d converged, %3d in one pass, ROI counts%s\n",
                    set.c_str(), c.images, c.converged, c.onePass, h.c_str());
        std::string sweep;
        for (size_t k = 0; k < kSweep.size(); ++k) {
            const auto& v = c.sweep[k];
            const long below =
                std::count_if(v.begin(), v.end(), [&](int n) { return n < p.roiMin; });
            const long above =
                std::count_if(v.begin(), v.end(), [&](int n) { return n > p.roiMax; });
            sweep += " t=" + std::to_string(kSweep[k]).substr(0, 3) + ": median " +
                     std::to_string(median(v)) + " (<min " + std::to_string(below) + ", >max " +
                     std::to_string(above) + ")";
        }
        std::vector<double> cover = c.cover;
        std::sort(cover.begin(), cover.end());
        std::printf("[ rois ] %-22s one-pass counts:%s; ROI cover median %.3f max %.3f\n", "",
                    sweep.c_str(), cover[cover.size() / 2], cover.back());
    }
    std::printf("[ rois ] %.1f s\n", seconds);
}

}  // namespace
