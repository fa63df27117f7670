// The query of issue 6: a test scene against N_ref encoded references,
// single-threaded; the cost per reference. Scenes are generated sideways
// pairs (as in tests/core/evaluation), encoded once before timing.
// Run: build/release/tests/bench/bench_query --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "../support/synthetic_world.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace {

cv::Mat world(std::uint64_t seed) {
    return srs::testing::syntheticWorld(seed, 1400, 520, 200);
}

srs::SceneCell encode(const cv::Mat& w, int x) {
    srs::SceneCapture capture;
    capture.f1 = w(cv::Rect(x, 20, 640, 480)).clone();
    capture.f2 = w(cv::Rect(x + 8, 20, 640, 480)).clone();
    srs::Parameters p;
    return srs::encodeScene(capture, p).cell;
}

struct Fixture {
    srs::SceneCell test;
    /// 80 references: 10 distinct encodings (5 worlds x 2 positions) repeated; the
    /// cost of a comparison depends on the keypoint counts, not on which scene it is.
    std::vector<srs::ReferenceScene> references;
    Fixture() {
        std::vector<cv::Mat> worlds;
        for (int k = 0; k < 5; ++k)
            worlds.push_back(world(static_cast<std::uint64_t>(k + 1)));
        test = encode(worlds[0], 100);
        std::vector<srs::SceneCell> distinct;
        for (int i = 0; i < 10; ++i)
            distinct.push_back(encode(worlds[static_cast<std::size_t>(i % 5)], 40 + 300 * (i / 5)));
        for (int i = 0; i < 80; ++i)
            references.push_back(
                {"ref" + std::to_string(i), "", distinct[static_cast<std::size_t>(i % 10)]});
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

void BM_QuerySingleThreaded(benchmark::State& state) {
    const auto& f = fixture();
    const std::vector<srs::ReferenceScene> refs(f.references.begin(),
                                                f.references.begin() + state.range(0));
    const srs::Parameters p;
    std::size_t keypoints = 0;
    for (const auto& r : refs)
        keypoints += r.cell.keypointCount();
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::queryScene(f.test, refs, p, srs::Variant{}, 0, 1));
    state.counters["N_ref"] = static_cast<double>(state.range(0));
    state.counters["test_keypoints"] = static_cast<double>(f.test.keypointCount());
    state.counters["ref_keypoints_mean"] =
        static_cast<double>(keypoints) / static_cast<double>(refs.size());
    state.counters["per_reference"] = benchmark::Counter(
        static_cast<double>(state.range(0)),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_QuerySingleThreaded)
    ->Arg(5)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void BM_QueryAllThreads(benchmark::State& state) {
    const auto& f = fixture();
    const std::vector<srs::ReferenceScene> refs(f.references.begin(),
                                                f.references.begin() + state.range(0));
    const srs::Parameters p;
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::queryScene(f.test, refs, p, srs::Variant{}, 0, 0));
}
BENCHMARK(BM_QueryAllThreads)->Arg(20)->Arg(80)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
