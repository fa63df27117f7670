// The encoder (srs::encodeScene) on one sideways pair of 640x480 frames:
// Debian's aloeL/aloeR (opencv-doc) resized to 640x480. Single-threaded
// (features.threads = 1) and with all threads; each stage's mean time per
// encoding and share of the total come from SceneEncoding::timingMs as
// counters; inside the concurrent stage (SURF of both frames and S_m) the
// thread time per task kind too. Single-threaded also turns off OpenCV's own
// parallel loops. A second family sweeps the whole-frame SURF settings
// (features.surf_hessian_threshold, features.surf_max_keypoints),
// single-threaded, to see where the time goes (docs/encoding.md).
// Issue 5 targets: <= 300 ms single-threaded, <= 150 ms with all threads
// (issue 20 keeps the first for the default depth; BM_EncodeDepthSource).
// SRS_BENCH_PROFILES=a.json:b.json adds BM_EncodeProfile/<file> for each
// parameters file (over the defaults), single-threaded with OpenCV serial, so
// profiles can be timed side by side in one run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "srs/features/surf.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace {

namespace fs = std::filesystem;

/// aloeL/aloeR at 640x480, or an empty capture when the samples are absent.
const srs::SceneCapture& aloe640() {
    static const srs::SceneCapture capture = [] {
        srs::SceneCapture c;
        const fs::path dir = SRS_OPENCV_SAMPLES;
        const fs::path left = dir / "aloeL.jpg", right = dir / "aloeR.jpg";
        if (!fs::exists(left) || !fs::exists(right))
            return c;
        const cv::Mat l = cv::imread(left.string(), cv::IMREAD_COLOR);
        const cv::Mat r = cv::imread(right.string(), cv::IMREAD_COLOR);
        if (l.empty() || r.empty())
            return c;
        cv::resize(l, c.f1, {640, 480}, 0, 0, cv::INTER_AREA);
        cv::resize(r, c.f2, {640, 480}, 0, 0, cv::INTER_AREA);
        c.f1Path = left;
        c.f2Path = right;
        return c;
    }();
    return capture;
}

void encode(benchmark::State& state, const srs::Parameters& parameters) {
    const srs::SceneCapture& capture = aloe640();
    if (capture.f1.empty()) {
        state.SkipWithError("aloeL.jpg/aloeR.jpg not found (opencv-doc samples)");
        return;
    }
    std::map<std::string, double> stageMs, taskMs;
    double totalMs = 0;
    std::size_t keypoints1 = 0, salient = 0;
    for (auto _ : state) {
        const srs::SceneEncoding e = srs::encodeScene(capture, parameters);
        for (const auto& [stage, ms] : e.timingMs) {
            stageMs[stage] += ms;
            totalMs += ms;
        }
        for (const auto& [task, ms] : e.taskMs)
            taskMs[task] += ms;
        keypoints1 = static_cast<std::size_t>(e.keypoints1.totalKeypoints());
        salient = e.cell.keypointCount();
        benchmark::DoNotOptimize(e.cell.channels.data());
    }
    const auto n = static_cast<double>(state.iterations());
    for (const auto& [stage, ms] : stageMs) {
        state.counters[stage + "_ms"] = ms / n;
        state.counters[stage + "_%"] = totalMs > 0 ? 100.0 * ms / totalMs : 0.0;
    }
    // inside the concurrent stage: thread time per task kind
    for (const auto& [task, ms] : taskMs)
        state.counters["task_" + task + "_ms"] = ms / n;
    state.counters["total_ms"] = totalMs / n;
    state.counters["keypoints_f1"] = static_cast<double>(keypoints1);
    state.counters["salient_surf"] = static_cast<double>(salient);
    state.counters["threads"] = srs::resolveThreadCount(parameters.features.threads);
}

/// The encoder on aloe640 with features.threads = state.range(0) (0: all
/// hardware threads); `serialOpenCv` turns OpenCV's own parallel loops
/// (resize, blur, cvtColor) off for the run, as cv::setNumThreads(0) does.
void encodePair(benchmark::State& state, bool serialOpenCv) {
    srs::Parameters p;
    p.features.threads = static_cast<int>(state.range(0));
    const int openCvThreads = cv::getNumThreads();
    if (serialOpenCv)
        cv::setNumThreads(0);
    encode(state, p);
    cv::setNumThreads(openCvThreads);
}

// Single-threaded means OpenCV's loops too.
void BM_EncodePair640x480(benchmark::State& state) {
    encodePair(state, state.range(0) == 1);
}
void BM_EncodePair640x480SerialOpenCv(benchmark::State& state) {
    encodePair(state, true);
}
BENCHMARK(BM_EncodePair640x480SerialOpenCv)
    ->ArgName("threads")
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_EncodePair640x480)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_EncodeSurfSettings(benchmark::State& state) {
    srs::Parameters p;
    p.features.threads = 1;
    p.features.surfHessianThreshold = static_cast<double>(state.range(0));
    p.features.surfMaxKeypoints = static_cast<int>(state.range(1));
    encode(state, p);
}
BENCHMARK(BM_EncodeSurfSettings)
    ->ArgNames({"threshold", "max_keypoints"})
    ->ArgsProduct({{10, 20, 40}, {0, 2000, 1000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Issue 20: the depth's flow source, single-threaded, side by side: 0 the SURF
// match (resources/params/surf_depth.json), 1 the default (DIS both ways,
// trusted where the SURF match agrees), 2 the precise-depth profile's ZNCC
// refinement of the SURF match.
void BM_EncodeDepthSource(benchmark::State& state) {
    srs::Parameters p;
    p.features.threads = 1;
    if (state.range(0) != 1) {
        p.depth.flowSource = srs::FlowSource::Surf;
        p.depth.keepUnreliableWithoutDepth = state.range(0) == 2;
    }
    if (state.range(0) == 2) {
        p.depth.refineRadius = 5;
        p.depth.refineIterations = 3;
        p.depth.refineRowNeighbours = 8;
        p.depth.consistencyNeighbours = 8;
        p.depth.consistencyGradient = 0.0;
    }
    const int openCvThreads = cv::getNumThreads();
    cv::setNumThreads(0);
    encode(state, p);
    cv::setNumThreads(openCvThreads);
}
BENCHMARK(BM_EncodeDepthSource)
    ->ArgName("source")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// One BM_EncodeProfile/<file> per entry of SRS_BENCH_PROFILES (':'-separated).
void registerProfiles() {
    const char* list = std::getenv("SRS_BENCH_PROFILES");
    if (list == nullptr)
        return;
    std::string rest = list;
    while (!rest.empty()) {
        const auto colon = rest.find(':');
        const std::string file = rest.substr(0, colon);
        rest = colon == std::string::npos ? std::string{} : rest.substr(colon + 1);
        if (file.empty())
            continue;
        srs::Parameters p = srs::loadParameters(file);
        p.features.threads = 1;
        benchmark::RegisterBenchmark(("BM_EncodeProfile/" + file).c_str(),
                                     [p](benchmark::State& state) {
                                         const int openCvThreads = cv::getNumThreads();
                                         cv::setNumThreads(0);
                                         encode(state, p);
                                         cv::setNumThreads(openCvThreads);
                                     })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

}  // namespace

int main(int argc, char** argv) {
    registerProfiles();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
