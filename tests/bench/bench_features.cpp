// SURF detect+describe on graf img1 (800x640) against cv::SIFT in the same run,
// and the thesis matcher on 1000 x 1000 descriptors.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include <eigen3/Eigen/Dense>  // Debian: /usr/include/eigen3 (bench has no Eigen target)

#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/surf.hpp"

namespace {

namespace fs = std::filesystem;

const cv::Mat& grafImage() {
    static const cv::Mat image = [] {
        for (const fs::path& p : {fs::path(SRS_SHARED_DATA) / "repeatability/graf/img1.png",
                                  fs::path(SRS_OPENCV_SAMPLES) / "graf1.png"}) {
            if (fs::exists(p)) {
                return cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
            }
        }
        return cv::Mat();
    }();
    return image;
}

// Thresholds: 40 gives about as many keypoints on graf img1 as SIFT's
// defaults (about 3000 against 2700), 400 a few hundred, 10 (the thesis's
// value inside ROIs, here over the whole frame) about 5000. Counts are reported.
void surf(benchmark::State& state, int threads, double threshold) {
    const cv::Mat& image = grafImage();
    if (image.empty()) {
        state.SkipWithError("graf img1 not found (shared data / opencv-doc samples)");
        return;
    }
    srs::FeatureParameters p;
    p.surfHessianThreshold = threshold;
    p.threads = threads;
    std::size_t count = 0;
    for (auto _ : state) {
        const srs::SurfResult r = srs::detectAndDescribe(image, p);
        count = r.keypoints.size();
        benchmark::DoNotOptimize(r.descriptors.data);
    }
    state.counters["keypoints"] = static_cast<double>(count);
    state.counters["threads"] = srs::resolveThreadCount(threads);
}

void sift(benchmark::State& state, int threads) {
    const cv::Mat& image = grafImage();
    if (image.empty()) {
        state.SkipWithError("graf img1 not found (shared data / opencv-doc samples)");
        return;
    }
    const int previous = cv::getNumThreads();
    cv::setNumThreads(threads);
    const cv::Ptr<cv::SIFT> detector = cv::SIFT::create();
    std::size_t count = 0;
    for (auto _ : state) {
        std::vector<cv::KeyPoint> keypoints;
        cv::Mat descriptors;
        detector->detectAndCompute(image, cv::noArray(), keypoints, descriptors);
        count = keypoints.size();
        benchmark::DoNotOptimize(descriptors.data);
    }
    cv::setNumThreads(previous);
    state.counters["keypoints"] = static_cast<double>(count);
}

void BM_SurfGraf1SingleThread(benchmark::State& state) {
    surf(state, 1, 40);
}
void BM_SurfGraf1AllThreads(benchmark::State& state) {
    surf(state, 0, 40);
}
void BM_SurfGraf1SingleThreadThreshold400(benchmark::State& state) {
    surf(state, 1, 400);
}
void BM_SurfGraf1SingleThreadThreshold10(benchmark::State& state) {
    surf(state, 1, 10);
}
void BM_SurfGraf1AllThreadsThreshold10(benchmark::State& state) {
    surf(state, 0, 10);
}
void BM_SiftGraf1SingleThread(benchmark::State& state) {
    sift(state, 1);
}
void BM_SiftGraf1AllThreads(benchmark::State& state) {
    sift(state, -1);
}

cv::Mat randomUnitRows(int rows, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> normal(0.0F, 1.0F);
    cv::Mat m(rows, 64, CV_32F);
    for (int i = 0; i < rows; ++i) {
        for (int k = 0; k < 64; ++k)
            m.at<float>(i, k) = normal(rng);
        m.row(i) /= cv::norm(m.row(i));
    }
    return m;
}

void BM_Match1000x1000(benchmark::State& state) {
    const cv::Mat a = randomUnitRows(1000, 1);
    const cv::Mat b = randomUnitRows(1000, 2);
    std::size_t matches = 0;
    for (auto _ : state) {
        const srs::MatchResult r = srs::matchDescriptors(a, b, 0.83);
        matches = r.matches.size();
        benchmark::DoNotOptimize(r.matches.data());
    }
    state.counters["matches"] = static_cast<double>(matches);
}

// The floor of the matcher: the float GEMM m_dotp = Desc1 Desc2ᵀ alone.
void BM_EigenGemm1000x1000x64(benchmark::State& state) {
    const cv::Mat a = randomUnitRows(1000, 1);
    const cv::Mat b = randomUnitRows(1000, 2);
    using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMatrix> ma(a.ptr<float>(), 1000, 64);
    const Eigen::Map<const RowMatrix> mb(b.ptr<float>(), 1000, 64);
    RowMatrix c(1000, 1000);
    for (auto _ : state) {
        c.noalias() = ma * mb.transpose();
        benchmark::DoNotOptimize(c.data());
    }
}

}  // namespace

BENCHMARK(BM_SurfGraf1SingleThread)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfGraf1AllThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfGraf1SingleThreadThreshold400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfGraf1SingleThreadThreshold10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfGraf1AllThreadsThreshold10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SiftGraf1SingleThread)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SiftGraf1AllThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Match1000x1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenGemm1000x1000x64)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
