// The cost curve of issue 18 (docs/scale.md): a query against 1k, 10k and 100k
// references through the shortlist index, split by stage, with the resident
// memory per scene; the exact index against OpenCV's FLANN k-d forest on the same
// vectors (time and recall of the exact top K).
//
// Real descriptors: the references are encoded generated sideways pairs (as in
// bench_query). The index holds N unit vectors: real VLAD vectors of those scenes
// for the first ones, random unit vectors for the rest (a search's cost does not
// depend on what the vectors hold). The K compared references are real encodings.
// Run: build/release/tests/bench/bench_scale --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/flann.hpp>
#include <random>

#include "../support/synthetic_world.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/database/shortlist_index.hpp"
#include "srs/database/vlad_vocabulary.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace {

constexpr std::size_t kShortlist = 32;  // shortlist.k

srs::SceneCell encode(const cv::Mat& w, int x) {
    srs::SceneCapture capture;
    capture.f1 = w(cv::Rect(x, 20, 640, 480)).clone();
    capture.f2 = w(cv::Rect(x + 8, 20, 640, 480)).clone();
    return srs::encodeScene(capture, srs::Parameters{}).cell;
}

struct Scenes {
    srs::SceneCell test;
    std::vector<srs::ReferenceScene> references;  ///< kShortlist real encodings
    srs::VladVocabulary vocabulary;
    Scenes() {
        std::vector<cv::Mat> worlds;
        for (int k = 0; k < 8; ++k)
            worlds.push_back(
                srs::testing::syntheticWorld(static_cast<std::uint64_t>(k + 1), 1400, 520, 200));
        test = encode(worlds[0], 100);
        std::vector<srs::SceneCell> distinct;
        for (int i = 0; i < 16; ++i)
            distinct.push_back(encode(worlds[static_cast<std::size_t>(i % 8)], 40 + 300 * (i / 8)));
        for (std::size_t i = 0; i < kShortlist; ++i)
            references.push_back({"ref" + std::to_string(i), "", distinct[i % distinct.size()]});
        std::vector<const srs::SceneCell*> cells;
        for (const auto& c : distinct)
            cells.push_back(&c);
        vocabulary = srs::VladVocabulary::train(cells, srs::ShortlistParameters{});
    }
};

const Scenes& scenes() {
    static const Scenes s;
    return s;
}

/// N unit vectors: the real references' first, random unit vectors after.
std::vector<float> indexVectors(std::size_t n) {
    const auto& s = scenes();
    const std::size_t d = s.vocabulary.dimension();
    std::vector<float> out(n * d);
    std::mt19937 rng(static_cast<std::uint32_t>(n));
    std::uniform_real_distribution<float> g(-1.0f, 1.0f);  // random directions (cost only)
    for (std::size_t i = 0; i < n; ++i) {
        float* v = out.data() + i * d;
        if (i < s.references.size()) {
            const auto real = s.vocabulary.describe(s.references[i].cell);
            std::copy(real.begin(), real.end(), v);
            continue;
        }
        double n2 = 0;
        for (std::size_t j = 0; j < d; ++j) {
            v[j] = g(rng);
            n2 += static_cast<double>(v[j]) * v[j];
        }
        const auto inv = static_cast<float>(1.0 / std::sqrt(n2));
        for (std::size_t j = 0; j < d; ++j)
            v[j] *= inv;
    }
    return out;
}

std::unique_ptr<srs::ExactInnerProductIndex> exactIndex(const std::vector<float>& vectors) {
    const std::size_t d = scenes().vocabulary.dimension();
    auto index = std::make_unique<srs::ExactInnerProductIndex>(d);
    for (std::size_t i = 0; i < vectors.size() / d; ++i)
        index->add(static_cast<std::int64_t>(i + 1),
                   std::span<const float>(vectors.data() + i * d, d));
    return index;
}

const srs::ExactInnerProductIndex& indexOf(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<srs::ExactInnerProductIndex>> cache;
    auto& slot = cache[n];
    if (!slot)
        slot = exactIndex(indexVectors(n));
    return *slot;
}

/// Building: one VLAD vector per scene (the cost times N is the index's build time)
/// and the vocabulary (trained once on at most 200,000 descriptors).
void BM_DescribeScene(benchmark::State& state) {
    const auto& s = scenes();
    for (auto _ : state)
        benchmark::DoNotOptimize(s.vocabulary.describe(s.test));
    state.counters["keypoints"] = static_cast<double>(s.test.keypointCount());
}
BENCHMARK(BM_DescribeScene)->Unit(benchmark::kMillisecond);

void BM_TrainVocabulary(benchmark::State& state) {
    const auto& s = scenes();
    std::vector<const srs::SceneCell*> cells;
    for (const auto& r : s.references)
        cells.push_back(&r.cell);
    std::size_t descriptors = 0;
    for (const auto* c : cells)
        descriptors += c->keypointCount();
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::VladVocabulary::train(cells, srs::ShortlistParameters{}));
    state.counters["descriptors"] = static_cast<double>(descriptors);
}
BENCHMARK(BM_TrainVocabulary)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_IndexBuild(benchmark::State& state) {
    const auto vectors = indexVectors(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(exactIndex(vectors));
}
BENCHMARK(BM_IndexBuild)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

/// The shortlist stage: the test's VLAD vector and the exact top-K search.
void BM_Shortlist(benchmark::State& state) {
    const auto& s = scenes();
    const auto& index = indexOf(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(index.search(s.vocabulary.describe(s.test), kShortlist));
    state.counters["scenes"] = static_cast<double>(index.size());
    state.counters["index_bytes_per_scene"] =
        static_cast<double>(index.memoryBytes()) / static_cast<double>(index.size());
}
BENCHMARK(BM_Shortlist)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

/// The thesis's comparison and decision on the K shortlisted references
/// (2 threads, as srs query on this machine).
void BM_CompareAndDecide(benchmark::State& state) {
    const auto& s = scenes();
    const srs::Parameters p;
    double compare = 0, decide = 0;
    for (auto _ : state) {
        const auto q = srs::queryScene(s.test, s.references, p, srs::Variant{}, 0, 2);
        compare += q.compareMilliseconds;
        decide += q.decideMilliseconds;
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["compare_ms"] = compare / n;
    state.counters["decide_ms"] = decide / n;
    state.counters["K"] = static_cast<double>(s.references.size());
    std::size_t keypoints = 0;
    for (const auto& r : s.references)
        keypoints += r.cell.keypointCount();
    state.counters["ref_keypoints_mean"] =
        static_cast<double>(keypoints) / static_cast<double>(s.references.size());
}
BENCHMARK(BM_CompareAndDecide)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The whole query at N references, the test's encoding and the reading of the K
/// cells from SQLite excluded (srs query --json reports that as load_ms).
void BM_QueryAtScale(benchmark::State& state) {
    const auto& s = scenes();
    const auto& index = indexOf(static_cast<std::size_t>(state.range(0)));
    const srs::Parameters p;
    for (auto _ : state) {
        const auto hits = index.search(s.vocabulary.describe(s.test), kShortlist);
        benchmark::DoNotOptimize(hits);
        benchmark::DoNotOptimize(srs::queryScene(s.test, s.references, p, srs::Variant{}, 0, 2));
    }
    state.counters["scenes"] = static_cast<double>(index.size());
}
BENCHMARK(BM_QueryAtScale)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The alternative measured: OpenCV's FLANN randomised k-d forest (4 trees, 64
/// checks) on the same vectors; recall = the share of the exact top K it returns.
void BM_FlannKdForest(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::size_t d = scenes().vocabulary.dimension();
    auto vectors = indexVectors(n);
    const cv::Mat data(static_cast<int>(n), static_cast<int>(d), CV_32F, vectors.data());
    cv::flann::Index flann(data, cv::flann::KDTreeIndexParams(4), cvflann::FLANN_DIST_L2);
    // queries: the first 20 stored vectors, perturbed (a revisit is near, not equal)
    std::mt19937_64 rng(1);
    std::normal_distribution<float> g(0.0f, 0.02f);
    cv::Mat queries(20, static_cast<int>(d), CV_32F);
    for (int q = 0; q < queries.rows; ++q)
        for (int j = 0; j < queries.cols; ++j)
            queries.at<float>(q, j) = data.at<float>(q, j) + g(rng);
    const auto& exact = indexOf(n);
    double recall = 0;
    int q = 0;
    for (auto _ : state) {
        cv::Mat indices, dists;
        flann.knnSearch(queries.row(q % queries.rows), indices, dists, kShortlist,
                        cv::flann::SearchParams(64));
        state.PauseTiming();
        const auto truth = exact.search(
            std::span<const float>(queries.ptr<float>(q % queries.rows), d), kShortlist);
        std::size_t found = 0;
        for (const auto& hit : truth)
            for (int j = 0; j < indices.cols; ++j)
                found += indices.at<int>(0, j) + 1 == hit.sceneId;
        recall += static_cast<double>(found) / static_cast<double>(truth.size());
        ++q;
        state.ResumeTiming();
    }
    state.counters["recall_at_K"] = recall / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FlannKdForest)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

/// The exact index on the same perturbed queries, for the side-by-side.
void BM_ExactSearch(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::size_t d = scenes().vocabulary.dimension();
    const auto& index = indexOf(n);
    std::vector<float> query(d);
    std::mt19937_64 rng(1);
    std::normal_distribution<float> g(0.0f, 0.02f);
    const auto vectors = indexVectors(1);
    for (std::size_t j = 0; j < d; ++j)
        query[j] = vectors[j] + g(rng);
    for (auto _ : state)
        benchmark::DoNotOptimize(index.search(query, kShortlist));
}
BENCHMARK(BM_ExactSearch)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
