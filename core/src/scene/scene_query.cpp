#include "srs/scene/scene_query.hpp"

#include "fnv1a.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "srs/decision/global_configuration_coefficient.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/features/surf.hpp"
#include "srs/parallel_for.hpp"

namespace srs {

namespace {
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
    std::uint64_t h = seed * 0x9E3779B97F4A7C15ULL ^ (a + 0x632BE59BD9B4E019ULL);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= b + 0x94D049BB133111EBULL;
    h ^= h >> 32;
    return h;
}
/// What a reference is, not where it sits: FNV-1a over its Scene cell's keypoint
/// positions and strengths (a few KB; renaming, reordering, adding or removing
/// other references leave it unchanged, re-encoding changes it).
std::uint64_t contentKey(const SceneCell& cell) {
    detail::Fnv1a h;
    for (const auto& m : cell.channels) {
        h.value(static_cast<std::uint64_t>(m.keypoints.size()));
        for (const auto& k : m.keypoints) {
            h.value(k.x);
            h.value(k.y);
            h.value(k.strength);
        }
    }
    return h.get();
}
}  // namespace

SceneComparison compareScenes(const SceneCell& test, const ReferenceScene& reference,
                              const Parameters& parameters, const Variant& variant,
                              std::uint64_t seed) {
    SceneComparison out;
    const auto& fp = parameters.features;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (!variant.channels[cu])
            continue;
        const auto& a = test.channels[cu];
        const auto& b = reference.cell.channels[cu];
        if (a.size() == 0 || b.size() == 0)
            continue;
        out.matches[cu] = matchDescriptors(a.descriptors, b.descriptors, fp.dRatio);
        std::vector<cv::Point2f> p1, p2;
        std::vector<float> turn, zoom;
        for (const auto& m : out.matches[cu].matches) {
            const auto& k1 = a.keypoints[static_cast<std::size_t>(m.index1)];
            const auto& k2 = b.keypoints[static_cast<std::size_t>(m.index2)];
            p1.emplace_back(k1.x, k1.y);
            p2.emplace_back(k2.x, k2.y);
            turn.push_back(k2.orientation - k1.orientation);
            zoom.push_back(k1.scale > 0 && k2.scale > 0 ? std::log2(k2.scale / k1.scale) : 0.0F);
        }
        // every match is kept when features.consistency_* are 0 (the thesis)
        out.similarity[cu] =
            similarityConsistentMatches(turn, zoom, fp.consistencyAngleBin, fp.consistencyScaleBin);
        out.epipolar[cu] = verifyEpipolar(p1, p2, out.similarity[cu].kept, fp,
                                          mixSeed(seed, static_cast<std::uint64_t>(c), 0));
        for (std::size_t i = 0; i < out.matches[cu].matches.size(); ++i) {
            if (!out.epipolar[cu].inliers[i])
                continue;
            const auto& m = out.matches[cu].matches[i];
            const auto& k1 = a.keypoints[static_cast<std::size_t>(m.index1)];
            const auto& k2 = b.keypoints[static_cast<std::size_t>(m.index2)];
            out.matching.rows.push_back(
                {k1.x, k1.y, k1.dProx, k2.x, k2.y, k2.dProx, static_cast<Channel>(c)});
        }
    }
    out.row = statisticRow(out.matching, test, reference, parameters, variant.channels);
    return out;
}

MatchStatisticRow statisticRow(const MatchingMatrix& matching, const SceneCell& test,
                               const ReferenceScene& reference, const Parameters& parameters,
                               const ChannelMask& channels) {
    // The rows of the other channels are left out: each channel is matched and
    // verified on its own (its own RANSAC seed), so what remains is exactly what
    // matching these channels alone gives.
    MatchingMatrix kept;
    kept.rows.reserve(matching.rows.size());
    for (const auto& r : matching.rows)
        if (channels[static_cast<std::size_t>(r.channel)])
            kept.rows.push_back(r);
    const DimensionMask available{true, true, test.hasDepth && reference.cell.hasDepth};
    MatchStatisticRow row = globalConfigurationCoefficient(
        kept, test.keypointCount(channels), available, parameters.decision, reference.id);
    row.place = reference.place.empty() ? reference.id : reference.place;
    return row;
}

std::vector<SceneComparison> compareWithReferences(const SceneCell& test,
                                                   const std::vector<ReferenceScene>& references,
                                                   const Parameters& parameters,
                                                   const Variant& variant, std::uint64_t seed,
                                                   int threads) {
    std::vector<SceneComparison> comparisons(references.size());
    // The shared worker pool; an error is rethrown here (the lowest
    // reference's), naming the reference.
    detail::parallelFor(references.size(), resolveThreadCount(threads), [&](std::size_t k) {
        try {
            comparisons[k] = compareScenes(test, references[k], parameters, variant,
                                           mixSeed(seed, contentKey(references[k].cell), 1));
        } catch (const Error& e) {
            throw Error(e.kind(), "reference \"" + references[k].id + "\": " + e.what());
        }
    });
    return comparisons;
}

QueryResult queryScene(const SceneCell& test, const std::vector<ReferenceScene>& references,
                       const Parameters& parameters, const Variant& variant, std::uint64_t seed,
                       int threads) {
    return queryScene(test, references, parameters, variant, seed, threads, parameters.decision);
}

QueryResult queryScene(const SceneCell& test, const std::vector<ReferenceScene>& references,
                       const Parameters& parameters, const Variant& variant, std::uint64_t seed,
                       int threads, const DecisionParameters& decision) {
    const auto start = std::chrono::steady_clock::now();
    QueryResult result;
    result.comparisons =
        compareWithReferences(test, references, parameters, variant, seed, threads);
    const auto compared = std::chrono::steady_clock::now();
    std::vector<MatchStatisticRow> pi;
    pi.reserve(references.size());
    for (const auto& c : result.comparisons)
        pi.push_back(c.row);
    Variant decisionVariant = variant;
    if (decisionVariant.rule == DecisionRule::BagOfWords)
        decisionVariant.rule = DecisionRule::Srs;
    result.trace = decideScene(std::move(pi), decision, decisionVariant);
    const auto end = std::chrono::steady_clock::now();
    result.compareMilliseconds =
        std::chrono::duration<double, std::milli>(compared - start).count();
    result.decideMilliseconds = std::chrono::duration<double, std::milli>(end - compared).count();
    result.milliseconds = std::chrono::duration<double, std::milli>(end - start).count();
    return result;
}

}  // namespace srs
