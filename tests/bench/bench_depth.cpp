// Ordinal depth stage (thesis 5.2): the whole estimateOrdinalDepth for 500 and
// 5,000 epipolar-verified correspondences on a 640x480 frame, and its parts
// alone (AHC with the half-sample modes, the dense map, the sparse map).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "srs/depth/half_sample_mode.hpp"
#include "srs/depth/hierarchical_clustering.hpp"
#include "srs/depth/ordinal_depth.hpp"
#include "srs/depth/proximity_map.hpp"

namespace {

const cv::Size kFrame(640, 480);

// Four slanted layers, 0.3 px noise, 2% mismatches (as in the layered-scene test).
std::vector<srs::FlowCorrespondence> layeredCorrespondences(int count) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> x(0, 639), y(0, 479), wrong(1, 40);
    std::normal_distribution<float> noise(0, 0.3f);
    std::uniform_real_distribution<double> chance(0, 1);
    const double depths[] = {2, 3, 4.5, 7};
    std::vector<srs::FlowCorrespondence> c;
    for (int i = 0; i < count; ++i) {
        const float x1 = x(rng), y1 = y(rng);
        float u = static_cast<float>(60.0 / depths[i % 4] * (1.0 - 0.15 * x1 / 640.0));
        if (chance(rng) < 0.02)
            u = wrong(rng);
        c.push_back({x1, y1, x1 - u + noise(rng), y1 + noise(rng), i});
    }
    return c;
}

void BM_EstimateOrdinalDepth(benchmark::State& state) {
    const auto c = layeredCorrespondences(static_cast<int>(state.range(0)));
    const srs::DepthParameters parameters;
    for (auto _ : state) {
        srs::OrdinalDepthResult r = srs::estimateOrdinalDepth(c, kFrame, parameters);
        benchmark::DoNotOptimize(r.denseProximity.data);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EstimateOrdinalDepth)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_AhcAndModes(benchmark::State& state) {
    const auto c = layeredCorrespondences(static_cast<int>(state.range(0)));
    const srs::OrdinalDepthResult r = srs::estimateOrdinalDepth(c, kFrame, {});
    std::vector<double> values;
    for (std::size_t i : r.kept)
        values.push_back(r.proximity[i]);
    for (auto _ : state) {
        const srs::Clustering1d clustering =
            srs::clusterHierarchically1d(values, r.clusterCount, srs::AhcLinkage::Average);
        std::vector<std::vector<double>> members(clustering.sizes.size());
        for (std::size_t j = 0; j < values.size(); ++j)
            members[clustering.labels[j]].push_back(values[j]);
        double sum = 0;
        for (const auto& m : members)
            sum += srs::halfSampleMode(m);
        benchmark::DoNotOptimize(sum);
    }
}
BENCHMARK(BM_AhcAndModes)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_DenseProximityMap(benchmark::State& state) {
    const auto c = layeredCorrespondences(static_cast<int>(state.range(0)));
    const srs::OrdinalDepthResult r = srs::estimateOrdinalDepth(c, kFrame, {});
    std::vector<srs::ProximitySample> samples;
    for (std::size_t i : r.kept)
        samples.push_back({c[i].x1, c[i].y1, r.proximityAfterAhc[i]});
    for (auto _ : state) {
        cv::Mat map = srs::denseProximityMap(samples, kFrame, 0.08, 3.0);
        benchmark::DoNotOptimize(map.data);
    }
}
BENCHMARK(BM_DenseProximityMap)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_SparseProximityMap(benchmark::State& state) {
    const auto c = layeredCorrespondences(static_cast<int>(state.range(0)));
    const srs::OrdinalDepthResult r = srs::estimateOrdinalDepth(c, kFrame, {});
    std::vector<srs::ProximitySample> samples;
    for (std::size_t i : r.kept)
        samples.push_back({c[i].x1, c[i].y1, r.proximityAfterAhc[i]});
    for (auto _ : state) {
        cv::Mat map = srs::sparseProximityMap(samples, kFrame);
        benchmark::DoNotOptimize(map.data);
    }
}
BENCHMARK(BM_SparseProximityMap)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
