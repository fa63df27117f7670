// Issue 15's speed targets, the thesis pipeline and the real-photo profile
// (resources/params/real_photos.json, srs_cal) side by side in one run:
//  - BM_EncodePair/<size>/<profile>: one sideways pair (Debian's aloeL/aloeR
//    resized to 640x480 or 1600x1200), single-threaded (OpenCV's loops too), as a
//    database or an evaluation encodes it (the inspection maps left at the working
//    size: encodeSceneCell); target <= 300 ms at any input size. The counters are the
//    encoder's stages and tasks (ms);
//  - BM_QueryPerReference/<size>/<profile>: a test scene against 8 references
//    (opencv-doc photos and aloe, each resized to that size, single frames),
//    single-threaded; the counter per_reference_ms; target <= 2 ms.
// Profile 0 = the thesis's defaults, 1 = the real-photo profile. The
// calibration is not timed: it is stored with the database.
// Run: build/release/tests/bench/bench_real_photos --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/variant.hpp"

namespace {

namespace fs = std::filesystem;

cv::Size sizeOf(int index) {
    return index == 0 ? cv::Size(640, 480) : cv::Size(1600, 1200);
}

srs::Parameters profile(int index) {
    srs::Parameters p;
    if (index == 1)
        p = srs::parametersFromJson(srs::realPhotoProfileJson(), "real_photos");
    p.features.threads = 1;
    return p;
}

cv::Mat sample(const char* name, cv::Size size) {
    const cv::Mat m = cv::imread((fs::path(SRS_OPENCV_SAMPLES) / name).string(), cv::IMREAD_COLOR);
    if (m.empty())
        return m;
    cv::Mat out;
    cv::resize(m, out, size, 0, 0,
               size.area() < m.size().area() ? cv::INTER_AREA : cv::INTER_CUBIC);
    return out;
}

void BM_EncodePair(benchmark::State& state) {
    const cv::Size size = sizeOf(static_cast<int>(state.range(0)));
    srs::SceneCapture c;
    c.f1 = sample("aloeL.jpg", size);
    c.f2 = sample("aloeR.jpg", size);
    if (c.f1.empty() || c.f2.empty()) {
        state.SkipWithError("aloeL.jpg/aloeR.jpg not found (opencv-doc samples)");
        return;
    }
    const srs::Parameters p = profile(static_cast<int>(state.range(1)));
    const int openCvThreads = cv::getNumThreads();
    cv::setNumThreads(0);
    std::size_t salient = 0;
    std::map<std::string, double> ms;  // the encoder's stages and tasks, where the time goes
    srs::EncodingOptions cellOnly;     // what encodeSceneCell does, with the stage times
    cellOnly.frameResolutionMaps = false;
    for (auto _ : state) {
        const auto e = srs::encodeScene(c, p, cellOnly);
        salient = e.cell.keypointCount();
        for (const auto* times : {&e.timingMs, &e.taskMs})
            for (const auto& [name, t] : *times)
                ms[name] += t;
        benchmark::DoNotOptimize(e.cell.channels.data());
    }
    cv::setNumThreads(openCvThreads);
    state.counters["salient_surf"] = static_cast<double>(salient);
    for (const auto& [name, t] : ms)
        state.counters[name + "_ms"] = t / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EncodePair)
    ->ArgNames({"size", "profile"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_QueryPerReference(benchmark::State& state) {
    const cv::Size size = sizeOf(static_cast<int>(state.range(0)));
    const srs::Parameters p = profile(static_cast<int>(state.range(1)));
    std::vector<srs::ReferenceScene> refs;
    for (const char* name : {"graf1.png", "home.jpg", "building.jpg", "fruits.jpg", "baboon.jpg",
                             "aloeL.jpg", "left.jpg", "right.jpg"}) {
        srs::SceneCapture c;
        c.f1 = sample(name, size);
        if (c.f1.empty()) {
            state.SkipWithError("opencv-doc samples not found");
            return;
        }
        refs.push_back({name, name, srs::encodeScene(c, p).cell});
    }
    srs::SceneCapture test;
    test.f1 = sample("graf3.png", size);
    if (test.f1.empty()) {
        state.SkipWithError("graf3.png not found");
        return;
    }
    const srs::SceneCell cell = srs::encodeScene(test, p).cell;
    double ms = 0;
    for (auto _ : state) {
        const auto q = srs::queryScene(cell, refs, p, srs::Variant{}, 0, 1);
        ms += q.milliseconds;
        benchmark::DoNotOptimize(q.trace.gCand);
    }
    std::size_t keypoints = 0;
    for (const auto& r : refs)
        keypoints += r.cell.keypointCount();
    state.counters["per_reference_ms"] =
        ms / static_cast<double>(state.iterations()) / static_cast<double>(refs.size());
    state.counters["test_keypoints"] = static_cast<double>(cell.keypointCount());
    state.counters["ref_keypoints_mean"] =
        static_cast<double>(keypoints) / static_cast<double>(refs.size());
}
BENCHMARK(BM_QueryPerReference)
    ->ArgNames({"size", "profile"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
