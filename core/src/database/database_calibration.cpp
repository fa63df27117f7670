#include "srs/database/database_calibration.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "srs/error.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs {
namespace {

/// The references that get synthetic views: all of them, or past `limit` the first
/// `limit` by fingerprint (a sample that keeps a reference in or out as others change).
std::vector<std::size_t> syntheticSample(const std::vector<std::uint64_t>& fingerprints,
                                         std::size_t limit) {
    std::vector<std::size_t> order(fingerprints.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    if (order.size() > limit) {
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return fingerprints[a] < fingerprints[b];
        });
        order.resize(limit);
        std::sort(order.begin(), order.end());
    }
    return order;
}

/// Adds the synthetic same-place views to `c`: the stored ones of `previous` whose
/// reference is unchanged, and (`make`) new ones for the others.
void addSyntheticViews(DecisionCalibration& c, const DecisionCalibration* previous,
                       const ReferenceDatabase& db, const std::vector<ReferenceScene>& references,
                       const Parameters& parameters, bool make, int threads,
                       std::vector<std::string>* notes,
                       const std::function<void(std::size_t, std::size_t)>& progress) {
    const auto views = static_cast<std::size_t>(parameters.decision.calibrationSyntheticViews);
    std::vector<std::uint64_t> fingerprints;
    fingerprints.reserve(references.size());
    for (const auto& r : references)
        fingerprints.push_back(sceneFingerprint(r));
    const std::size_t limit = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::max(1, parameters.decision.calibrationMaxPairs)) / views);
    std::map<std::pair<std::uint64_t, std::uint64_t>, const CalibrationComparison*> stored;
    if (previous && previous->parametersHash == c.parametersHash)
        for (const auto& x : previous->comparisons)
            if (x.synthetic)
                stored[{x.testFingerprint, x.referenceFingerprint}] = &x;
    std::vector<ReferenceScene> missing;  // references with a view not stored
    const std::vector<std::size_t> sample = syntheticSample(fingerprints, limit);
    for (const std::size_t r : sample) {
        std::vector<const CalibrationComparison*> found;
        for (std::size_t v = 0; v < views; ++v) {
            const auto it =
                stored.find({syntheticViewFingerprint(fingerprints[r], v), fingerprints[r]});
            if (it != stored.end())
                found.push_back(it->second);
        }
        if (found.size() == views) {
            for (const auto* x : found)
                c.comparisons.push_back(*x);
            c.reused += views;
        } else {
            missing.push_back(references[r]);
        }
    }
    if (missing.empty())
        return;
    if (!make) {
        if (notes)
            notes->push_back(std::to_string(missing.size()) + " of " +
                             std::to_string(sample.size()) +
                             " sampled references have no synthetic same-place views yet "
                             "(srs db calibrate makes them)");
        return;
    }
    // Their frames, as the database names them; a scene whose frames are gone gets none.
    std::map<std::string, std::vector<std::string>> framesOf;
    for (const auto& s : db.listScenes())
        framesOf[s.name] = s.framePaths;
    std::vector<SceneCapture> frames(missing.size());
    for (std::size_t i = 0; i < missing.size(); ++i) {
        const auto named = framesOf.find(missing[i].id);
        std::vector<std::filesystem::path> files;
        if (named != framesOf.end())
            files.assign(named->second.begin(), named->second.end());
        try {
            if (files.empty())
                throwBadInput("the database names no frames for it");
            frames[i] = loadSceneCapture(files, missing[i].id, ImageLimits::from(parameters.image));
        } catch (const Error& e) {
            if (notes)
                notes->push_back("no synthetic views of \"" + missing[i].id + "\": " + e.what());
        }
    }
    const auto made = syntheticSamePlaceComparisons(missing, frames, parameters,
                                                    static_cast<int>(views), threads, progress);
    c.comparisons.insert(c.comparisons.end(), made.begin(), made.end());
}

}  // namespace

DecisionCalibration databaseCalibration(
    ReferenceDatabase& db, const std::vector<ReferenceScene>& references,
    const Parameters& parameters, bool store, int threads, std::vector<std::string>* notes,
    bool makeSyntheticViews, const std::function<void(std::size_t, std::size_t)>& progress,
    const std::function<void(std::size_t, std::size_t)>& comparisonProgress) {
    const std::uint64_t hash = calibrationHash(parameters);
    std::optional<DecisionCalibration> previous;
    if (const auto json = db.calibration(hash)) {
        try {
            previous = calibrationFromJson(*json, db.path().string());
        } catch (const Error& e) {
            if (notes)
                notes->push_back(std::string("the stored calibration was unreadable and is "
                                             "recomputed: ") +
                                 e.what());
        }
    }
    const DecisionCalibration* before = previous ? &*previous : nullptr;
    DecisionCalibration c =
        calibrateDecision(references, parameters, threads, before, comparisonProgress);
    if (parameters.decision.calibrationSyntheticViews > 0) {
        addSyntheticViews(c, before, db, references, parameters, makeSyntheticViews, threads, notes,
                          progress);
        setCalibratedFloors(
            c, parameters.decision.calibrationFalseAcceptRate,
            static_cast<std::size_t>(std::max(1, parameters.decision.calibrationMinPairs)),
            parameters.decision.calibrationMinFloor);
    }
    const bool changed = !previous || c.reused != c.comparisons.size() ||
                         previous->comparisons.size() != c.comparisons.size();
    if (store && changed)
        db.storeCalibration(hash, calibrationToJson(c));
    if (notes && previous && changed)
        notes->push_back("the calibration was brought up to date: " +
                         std::to_string(c.comparisons.size() - c.reused) + " new comparisons, " +
                         std::to_string(c.reused) + " reused");
    return c;
}

}  // namespace srs
