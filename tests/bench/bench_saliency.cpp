// Saliency (thesis chapter 4) timings at the working size 512x384, single-threaded:
// S_m for one frame (target <= 25 ms) and the ROI extraction (target <= 10 ms), with the
// share of every stage of S_m as counters.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "srs/saliency/saliency_map.hpp"
#include "srs/saliency/salient_rois.hpp"

namespace {

/// opencv-doc's home.jpg (a 512x384 photo) when installed, else a generated scene.
cv::Mat benchmarkFrame() {
    const std::filesystem::path file = std::filesystem::path(SRS_OPENCV_SAMPLES) / "home.jpg";
    cv::Mat img;
    if (std::filesystem::exists(file))
        img = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (img.empty()) {
        img.create(384, 512, CV_8UC3);
        cv::RNG rng(1);
        rng.fill(img, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(img, img, cv::Size(0, 0), 2.0);
        cv::circle(img, cv::Point(300, 200), 30, cv::Scalar(0, 0, 255), cv::FILLED);
    }
    if (img.size() != cv::Size(512, 384))
        cv::resize(img, img, cv::Size(512, 384));
    return img;
}

/// Keeps freed memory in the process heap instead of returning it to the kernel. On this
/// platform (a VM) glibc's default (mmap for blocks > 128 kB, trimmed on free) makes every
/// fresh 512x384 float map pay page faults, which dominates the run time; the "retained heap"
/// variants measure the algorithm with the heap kept. Called once, after the default variants.
void retainHeap() {
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

void BM_SaliencyMap(benchmark::State& state) {
    if (state.range(0) == 1)
        retainHeap();
    cv::setNumThreads(0);  // single-threaded
    const cv::Mat frame = benchmarkFrame();
    const srs::SaliencyParameters p;
    std::map<std::string, double> stages;
    double total = 0.0;
    for (auto _ : state) {
        srs::SaliencyResult r = srs::computeSaliency(frame, p);
        for (const auto& [k, v] : r.timingMs) {
            stages[k] += v;
            total += v;
        }
        benchmark::DoNotOptimize(r.saliency.data);
    }
    for (const auto& [k, v] : stages)
        state.counters["share_" + k] = total > 0 ? v / total : 0.0;
    state.counters["ms"] = benchmark::Counter(total / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_SaliencyMap)->ArgName("retained_heap")->Arg(0)->Unit(benchmark::kMillisecond);

void BM_SalientRois(benchmark::State& state) {
    if (state.range(0) == 1)
        retainHeap();
    cv::setNumThreads(0);
    const cv::Mat frame = benchmarkFrame();
    const srs::SaliencyParameters p;
    const srs::SaliencyResult s = srs::computeSaliency(frame, p);
    int passes = 0;
    std::map<std::string, double> steps;
    double total = 0.0;
    for (auto _ : state) {
        srs::RoiResult r = srs::extractSalientRois(s.depthWeighted, s.frameSize, p);
        passes = static_cast<int>(r.iterations.size());
        for (const auto& [k, v] : r.timingMs) {
            steps[k] += v;
            total += v;
        }
        benchmark::DoNotOptimize(r.labels.data);
    }
    for (const auto& [k, v] : steps)
        state.counters["share_" + k] = total > 0 ? v / total : 0.0;
    state.counters["passes"] = passes;
}
BENCHMARK(BM_SalientRois)->ArgName("retained_heap")->Arg(0)->Unit(benchmark::kMillisecond);
// After every default-allocator run: the heap-retaining variants.
BENCHMARK(BM_SaliencyMap)->ArgName("retained_heap")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SalientRois)->ArgName("retained_heap")->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
