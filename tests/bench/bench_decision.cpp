// Rank correlations and the whole scene decision (issue: foundation, §5).
// Run: build/release/tests/bench/bench_decision --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "srs/decision/rank_correlation.hpp"
#include "srs/decision/scene_decision.hpp"

namespace {

std::vector<double> randomColumn(std::size_t n, std::uint64_t seed, bool ties) {
    std::mt19937_64 rng(seed);
    std::vector<double> v(n);
    std::uniform_real_distribution<double> real(0.0, 1.0);
    for (auto& x : v)
        x = ties ? std::floor(real(rng) * 50.0) : real(rng);
    return v;
}

void BM_KendallTauB(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto x = randomColumn(n, 1, false), y = randomColumn(n, 2, false);
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::kendallTauB(x, y));
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_KendallTauB)->RangeMultiplier(10)->Range(1000, 100000)->Complexity(benchmark::oNLogN);

void BM_KendallTauBWithTies(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto x = randomColumn(n, 3, true), y = randomColumn(n, 4, true);
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::kendallTauB(x, y));
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_KendallTauBWithTies)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Complexity(benchmark::oNLogN);

// The O(n²) pair count, side by side, to show what Knight's algorithm saves.
void BM_KendallBruteForce(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto x = randomColumn(n, 1, false), y = randomColumn(n, 2, false);
    for (auto _ : state) {
        long long s = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const double p = (x[i] - x[j]) * (y[i] - y[j]);
                s += (p > 0) - (p < 0);
            }
        benchmark::DoNotOptimize(s);
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_KendallBruteForce)
    ->RangeMultiplier(10)
    ->Range(1000, 10000)
    ->Complexity(benchmark::oNSquared);

void BM_SpearmanRho(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto x = randomColumn(n, 5, false), y = randomColumn(n, 6, false);
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::spearmanRho(x, y));
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SpearmanRho)->RangeMultiplier(10)->Range(1000, 100000)->Complexity(benchmark::oNLogN);

std::vector<srs::MatchStatisticRow> randomPi(std::size_t nRef) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> percent(0.0, 40.0), corr(-0.3, 1.0);
    std::vector<srs::MatchStatisticRow> pi(nRef);
    for (std::size_t i = 0; i < nRef; ++i) {
        pi[i].referenceId = "ref" + std::to_string(i);
        pi[i].nPercent = percent(rng);
        for (int d = 0; d < 3; ++d) {
            pi[i].rho[d] = corr(rng);
            pi[i].tau[d] = corr(rng);
        }
    }
    return pi;
}

void BM_SceneDecision(benchmark::State& state) {
    const auto pi = randomPi(static_cast<std::size_t>(state.range(0)));
    const srs::DecisionParameters parameters;
    for (auto _ : state)
        benchmark::DoNotOptimize(srs::decideScene(pi, parameters));
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SceneDecision)->Arg(20)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
