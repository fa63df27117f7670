#include "srs/scene/decision_calibration.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "fnv1a.hpp"
#include "srs/error.hpp"
#include "srs/features/surf.hpp"
#include "srs/parallel_for.hpp"
#include "srs/scene/synthetic_view.hpp"
#include "srs/seed_mixing.hpp"

namespace srs {

namespace {

std::uint64_t pairKey(std::uint64_t a, std::uint64_t b) {
    std::uint64_t h = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
    return h;
}

std::string hex16(std::uint64_t v) {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
    return b;
}

std::string fixed(double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string percentOf(std::size_t k, std::size_t n) {
    return n ? fixed(100.0 * static_cast<double>(k) / static_cast<double>(n), 1) + " %" : "n/a";
}

}  // namespace

std::uint64_t calibrationHash(const Parameters& parameters) {
    detail::Fnv1a h;
    h.value(encodingHash(parameters));
    h.value(parameters.decision.minMatchesForCorrelation);
    return h.get();
}

std::uint64_t sceneFingerprint(const ReferenceScene& reference) {
    detail::Fnv1a h;
    h.text(reference.id);
    h.text(reference.place.empty() ? reference.id : reference.place);
    const SceneCell& cell = reference.cell;
    h.value(cell.hasDepth);
    h.value(cell.parametersHash);
    for (const auto& m : cell.channels) {
        h.value(static_cast<std::uint64_t>(m.keypoints.size()));
        for (const auto& k : m.keypoints) {
            h.value(k.x);
            h.value(k.y);
            h.value(k.dProx);
        }
        if (!m.descriptors.empty())
            h.bytes(m.descriptors.data, m.descriptors.total() * m.descriptors.elemSize());
    }
    return h.get();
}

void setCalibratedFloors(DecisionCalibration& c, double rate, std::size_t minimumPairs,
                         double minimumFloor) {
    c.falseAcceptRate = rate;
    c.minimumFloor = minimumFloor;
    c.atMinimumFloor = false;
    // cross-place G_c and N%, same-place G_c of snapshots and of synthetic views
    std::vector<double> gc, np, same, synthetic;
    for (const auto& x : c.comparisons) {
        (x.synthetic ? synthetic : x.samePlace ? same : gc).push_back(x.gc);
        if (!x.samePlace)
            np.push_back(x.nPercent);
    }
    c.crossPlace = gc.size();
    c.samePlace = same.size();
    c.synthetic = synthetic.size();
    c.usable = false;
    c.crossAtOrAboveDMin = c.crossAboveTPercent = c.sameAtOrAboveDMin = 0;
    c.syntheticAtOrAboveDMin = 0;
    if (c.places < 2) {
        c.fallbackReason = "the database holds " + std::to_string(c.places) +
                           " place(s): no cross-place comparison is possible";
        return;
    }
    if (gc.size() < minimumPairs) {
        c.fallbackReason =
            std::to_string(gc.size()) +
            " cross-place comparisons, fewer than decision.calibration_min_pairs = " +
            std::to_string(minimumPairs);
        return;
    }
    c.usable = true;
    c.fallbackReason.clear();
    std::sort(gc.begin(), gc.end(), std::greater<>());
    std::sort(np.begin(), np.end(), std::greater<>());
    // The conformal quantile: the floor lies above the ⌈(n + 1)(1 − rate)⌉-th
    // smallest of the n scores, so a new cross-place comparison, exchangeable with
    // these, reaches it with probability at most `rate`; k = n − that rank of them
    // lie above it (0 when n is too small for the rate: the floor is above the largest).
    const double n = static_cast<double>(gc.size());
    const double rank = std::ceil((n + 1.0) * (1.0 - rate) - 1e-9);
    const auto k = rank >= n ? std::size_t{0} : static_cast<std::size_t>(n - rank);
    const double gK = gc[std::min(k, gc.size() - 1)];
    c.dMinAbove = gK;
    c.dMin = c.dMinAmbiguous = std::nextafter(gK, 1.0);  // G_cand >= floor accepts
    // With every cross-place G_c at 0 (or nearly), "just above" it would accept a
    // test on a single chance correlation: the floor stays at G_c's noise level.
    if (c.dMin < minimumFloor) {
        c.dMin = c.dMinAmbiguous = minimumFloor;
        c.atMinimumFloor = true;
    }
    c.tPercent = np[std::min(k, np.size() - 1)];  // N% > t_% enters Δ_s
    for (const double g : gc)
        c.crossAtOrAboveDMin += g >= c.dMin ? 1 : 0;
    for (const double percent : np)
        c.crossAboveTPercent += percent > c.tPercent ? 1 : 0;
    for (const double g : same)
        c.sameAtOrAboveDMin += g >= c.dMin ? 1 : 0;
    for (const double g : synthetic)
        c.syntheticAtOrAboveDMin += g >= c.dMin ? 1 : 0;
}

std::uint64_t syntheticViewFingerprint(std::uint64_t referenceFingerprint, std::size_t index) {
    return splitMix64(referenceFingerprint ^ splitMix64(index + 1));
}

std::vector<CalibrationComparison> syntheticSamePlaceComparisons(
    const std::vector<ReferenceScene>& references, const std::vector<SceneCapture>& frames,
    const Parameters& parameters, int views, int threads,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    struct Job {
        std::size_t reference;
        int view;
    };
    std::vector<Job> jobs;
    for (std::size_t r = 0; r < references.size() && r < frames.size(); ++r)
        if (!frames[r].f1.empty())
            for (int v = 0; v < views; ++v)
                jobs.push_back({r, v});
    std::vector<std::uint64_t> fingerprints(references.size(), 0);
    for (const auto& job : jobs)
        if (job.view == 0)
            fingerprints[job.reference] = sceneFingerprint(references[job.reference]);
    std::vector<CalibrationComparison> out(jobs.size());
    Parameters single = parameters;
    single.features.threads = 1;  // one view per worker
    const Variant everyChannel;
    std::atomic<std::size_t> finished{0};
    const auto caller = std::this_thread::get_id();  // progress is told from here only
    detail::parallelFor(jobs.size(), resolveThreadCount(threads), [&](std::size_t j) {
        const ReferenceScene& reference = references[jobs[j].reference];
        const std::uint64_t fingerprint = fingerprints[jobs[j].reference];
        const auto index = static_cast<std::size_t>(jobs[j].view);
        // the view's own fingerprint: its id in the comparisons and its RANSAC seed
        const std::uint64_t viewFingerprint = syntheticViewFingerprint(fingerprint, index);
        try {
            const SyntheticView view = syntheticView(frames[jobs[j].reference], fingerprint, index);
            const SceneCell cell = encodeSceneCell(view.capture, single);
            const SceneComparison cmp =
                compareScenes(cell, reference, parameters, everyChannel, viewFingerprint);
            auto& x = out[j];
            x.test = reference.id + " (synthetic view " + std::to_string(index) + ": " +
                     view.recipe + ")";
            x.reference = reference.id;
            x.testFingerprint = viewFingerprint;
            x.referenceFingerprint = fingerprint;
            x.samePlace = x.synthetic = true;
            x.gc = cmp.row.gc;
            x.nPercent = cmp.row.nPercent;
        } catch (const Error& e) {
            throw Error(e.kind(), "calibration: synthetic view " + std::to_string(index) +
                                      " of \"" + reference.id + "\": " + e.what());
        }
        const std::size_t now = ++finished;
        if (progress && std::this_thread::get_id() == caller)
            progress(now, jobs.size());
    });
    if (progress && !jobs.empty())
        progress(jobs.size(), jobs.size());
    return out;
}

DecisionCalibration calibrateDecision(
    const std::vector<ReferenceScene>& references, const Parameters& parameters, int threads,
    const DecisionCalibration* previous,
    const std::function<void(std::size_t, std::size_t)>& progress) {
    DecisionCalibration c;
    c.parametersHash = calibrationHash(parameters);
    c.references = references.size();
    c.neighbourGap = static_cast<std::size_t>(parameters.decision.calibrationNeighbourGap);
    std::vector<std::uint64_t> fingerprints;
    std::set<std::string> places;
    for (const auto& r : references) {
        fingerprints.push_back(sceneFingerprint(r));
        places.insert(r.place.empty() ? r.id : r.place);
    }
    c.places = places.size();
    auto placeOf = [&](std::size_t i) {
        return references[i].place.empty() ? references[i].id : references[i].place;
    };
    // Every ordered pair, cross-place ones sampled by a hash of their fingerprints.
    struct Pair {
        std::size_t a, b;
        std::uint64_t key;
        bool same;
    };
    std::vector<Pair> cross, same;
    for (std::size_t a = 0; a < references.size(); ++a)
        for (std::size_t b = 0; b < references.size(); ++b) {
            if (a == b)
                continue;
            const bool s = placeOf(a) == placeOf(b);
            const std::size_t apart = a > b ? a - b : b - a;
            if (!s && apart <= c.neighbourGap)
                continue;  // neighbours along a route overlap: not "a different place"

            (s ? same : cross).push_back({a, b, pairKey(fingerprints[a], fingerprints[b]), s});
        }
    const auto limit =
        static_cast<std::size_t>(std::max(1, parameters.decision.calibrationMaxPairs));
    for (auto* list : {&cross, &same})
        if (list->size() > limit) {
            std::stable_sort(list->begin(), list->end(),
                             [](const Pair& x, const Pair& y) { return x.key < y.key; });
            list->resize(limit);
        }
    std::vector<Pair> pairs = cross;
    pairs.insert(pairs.end(), same.begin(), same.end());

    std::map<std::pair<std::uint64_t, std::uint64_t>, const CalibrationComparison*> known;
    if (previous && previous->parametersHash == c.parametersHash)
        for (const auto& x : previous->comparisons)
            known[{x.testFingerprint, x.referenceFingerprint}] = &x;
    c.comparisons.resize(pairs.size());
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const auto& p = pairs[i];
        auto& x = c.comparisons[i];
        x.test = references[p.a].id;
        x.reference = references[p.b].id;
        x.testFingerprint = fingerprints[p.a];
        x.referenceFingerprint = fingerprints[p.b];
        x.samePlace = p.same;
        if (const auto it = known.find({x.testFingerprint, x.referenceFingerprint});
            it != known.end()) {
            x.gc = it->second->gc;
            x.nPercent = it->second->nPercent;
            ++c.reused;
        } else {
            todo.push_back(i);
        }
    }
    const Variant everyChannel;
    std::atomic<std::size_t> finished{0};
    std::atomic<bool> stopped{false};  // progress threw (a cancel): the rest is skipped
    const auto caller = std::this_thread::get_id();  // progress is told from here only
    detail::parallelFor(todo.size(), resolveThreadCount(threads), [&](std::size_t t) {
        if (stopped)
            return;
        const std::size_t i = todo[t];
        const auto& p = pairs[i];
        try {
            const SceneComparison cmp = compareScenes(references[p.a].cell, references[p.b],
                                                      parameters, everyChannel, pairs[i].key);
            c.comparisons[i].gc = cmp.row.gc;
            c.comparisons[i].nPercent = cmp.row.nPercent;
        } catch (const Error& e) {
            throw Error(e.kind(), "calibration: \"" + references[p.a].id + "\" against \"" +
                                      references[p.b].id + "\": " + e.what());
        }
        const std::size_t now = ++finished;
        if (progress && std::this_thread::get_id() == caller) {
            try {
                progress(now, todo.size());
            } catch (...) {
                stopped = true;
                throw;
            }
        }
    });
    if (progress)
        progress(todo.size(), todo.size());
    setCalibratedFloors(
        c, parameters.decision.calibrationFalseAcceptRate,
        static_cast<std::size_t>(std::max(1, parameters.decision.calibrationMinPairs)),
        parameters.decision.calibrationMinFloor);
    return c;
}

CalibratedDecision calibratedDecision(const DecisionParameters& base,
                                      DecisionCalibration calibration) {
    setCalibratedFloors(calibration, base.calibrationFalseAcceptRate,
                        static_cast<std::size_t>(std::max(1, base.calibrationMinPairs)),
                        base.calibrationMinFloor);
    CalibratedDecision out;
    out.parameters = calibratedDecisionParameters(base, calibration);
    out.notes =
        calibrationNotes(calibration, base.calibrationFloors ==
                                          DecisionParameters::CalibratedFloors::DMinAndTPercent);
    out.calibration = std::move(calibration);
    return out;
}

DecisionParameters calibratedDecisionParameters(const DecisionParameters& base,
                                                const DecisionCalibration& c) {
    DecisionParameters p = base;
    if (!c.usable)
        return p;
    if (base.calibrationFloors == DecisionParameters::CalibratedFloors::DMinAndTPercent)
        p.tPercent = c.tPercent;
    p.dMin = c.dMin;
    p.dMinAmbiguous = c.dMinAmbiguous;
    return p;
}

std::vector<std::string> calibrationNotes(const DecisionCalibration& c, bool tPercentToo) {
    std::vector<std::string> notes;
    if (!c.usable) {
        notes.push_back("Calibration unavailable (" + c.fallbackReason +
                        "): the fixed floors t_%, D_min and D*_min are used.");
        return notes;
    }
    const std::string of =
        " of " + std::to_string(c.crossPlace) + " cross-place comparisons of this database (" +
        std::to_string(c.references) + " references, " + std::to_string(c.places) + " places" +
        (c.neighbourGap ? "; references at most " + std::to_string(c.neighbourGap) +
                              " apart in its order left out as neighbours"
                        : std::string()) +
        ")";
    const std::string floor =
        c.atMinimumFloor ? fixed(c.dMin, 4) + " (decision.calibration_min_floor; the calibrated " +
                               "floor, just above " + fixed(c.dMinAbove, 4) + ", is below it)"
                         : "just above " + fixed(c.dMinAbove, 4) + " (calibrated)";
    notes.push_back("D_min = D*_min = " + floor + ": " + std::to_string(c.crossAtOrAboveDMin) + of +
                    " reach it (" + percentOf(c.crossAtOrAboveDMin, c.crossPlace) + ", target " +
                    fixed(100.0 * c.falseAcceptRate, 1) + " %)" +
                    (c.samePlace
                         ? "; " + std::to_string(c.sameAtOrAboveDMin) + " of " +
                               std::to_string(c.samePlace) + " same-place comparisons reach it"
                         : std::string("; the database has no two snapshots of a place")) +
                    (c.synthetic ? "; " + std::to_string(c.syntheticAtOrAboveDMin) + " of " +
                                       std::to_string(c.synthetic) +
                                       " synthetic same-place views of its references (crop, "
                                       "zoom, rotation, homography, light, blur, noise) reach it"
                                 : std::string()) +
                    ".");
    if (tPercentToo)
        notes.push_back("t_% = " + fixed(c.tPercent, 2) + " (calibrated): " +
                        std::to_string(c.crossAboveTPercent) + of + " have N% above it.");
    else
        notes.push_back("t_% keeps its fixed value (decision.calibration_floors = d_min); " +
                        std::to_string(c.crossAboveTPercent) + of + " have N% above " +
                        fixed(c.tPercent, 2) + ".");
    return notes;
}

std::string calibrationToJson(const DecisionCalibration& c) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["version"] = 1;
    j["parameters_hash"] = hex16(c.parametersHash);
    j["false_accept_rate"] = c.falseAcceptRate;
    j["references"] = c.references;
    j["places"] = c.places;
    j["usable"] = c.usable;
    if (!c.usable)
        j["fallback_reason"] = c.fallbackReason;
    j["t_percent"] = c.tPercent;
    j["d_min"] = c.dMin;
    j["d_min_ambiguous"] = c.dMinAmbiguous;
    j["min_floor"] = c.minimumFloor;
    j["at_min_floor"] = c.atMinimumFloor;
    j["cross_place"] = c.crossPlace;
    j["same_place"] = c.samePlace;
    j["cross_at_or_above_d_min"] = c.crossAtOrAboveDMin;
    j["same_at_or_above_d_min"] = c.sameAtOrAboveDMin;
    j["synthetic"] = c.synthetic;
    j["synthetic_at_or_above_d_min"] = c.syntheticAtOrAboveDMin;
    j["reused"] = c.reused;
    ordered_json rows = ordered_json::array();
    for (const auto& x : c.comparisons)
        rows.push_back(
            x.synthetic  // an 8th element marks a synthetic view
                ? ordered_json{x.test, x.reference, hex16(x.testFingerprint),
                               hex16(x.referenceFingerprint), x.samePlace, x.gc, x.nPercent, true}
                : ordered_json{x.test, x.reference, hex16(x.testFingerprint),
                               hex16(x.referenceFingerprint), x.samePlace, x.gc, x.nPercent});
    j["comparisons"] = rows;
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

DecisionCalibration calibrationFromJson(std::string_view json, std::string_view source) {
    auto fail = [&](const std::string& what) -> DecisionCalibration {
        throw Error(ErrorKind::Corrupt, std::string(source) + ": calibration: " + what);
    };
    const auto j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded() || !j.is_object())
        return fail("not a JSON object");
    auto hex = [&](const nlohmann::json& v, const char* what) -> std::uint64_t {
        if (!v.is_string() || v.get<std::string>().size() != 16)
            fail(std::string(what) + " is not 16 hex digits");
        const std::string s = v.get<std::string>();
        if (s.find_first_not_of("0123456789abcdef") != std::string::npos)
            fail(std::string(what) + " is not 16 hex digits");
        return std::stoull(s, nullptr, 16);
    };
    try {
        if (j.value("version", 0) != 1)
            return fail("unknown version");
        DecisionCalibration c;
        c.parametersHash = hex(j.at("parameters_hash"), "parameters_hash");
        c.falseAcceptRate = j.at("false_accept_rate").get<double>();
        c.references = j.at("references").get<std::size_t>();
        c.places = j.at("places").get<std::size_t>();
        c.reused = j.value("reused", std::size_t{0});
        for (const auto& r : j.at("comparisons")) {
            if (!r.is_array() || (r.size() != 7 && r.size() != 8))
                return fail(
                    "a comparison is not [test, reference, fp, fp, same, G_c, N%(, synthetic)]");
            CalibrationComparison x;
            x.test = r[0].get<std::string>();
            x.reference = r[1].get<std::string>();
            x.testFingerprint = hex(r[2], "a fingerprint");
            x.referenceFingerprint = hex(r[3], "a fingerprint");
            x.samePlace = r[4].get<bool>();
            x.gc = r[5].get<double>();
            x.nPercent = r[6].get<double>();
            x.synthetic = r.size() == 8 && r[7].get<bool>();
            if (!std::isfinite(x.gc) || !std::isfinite(x.nPercent))
                return fail("a comparison's score is not finite");
            c.comparisons.push_back(std::move(x));
        }
        // the floors follow from the comparisons: recomputed, not read
        setCalibratedFloors(c, c.falseAcceptRate, 1);
        return c;
    } catch (const nlohmann::json::exception& e) {
        return fail(std::string("malformed (") + e.what() + ")");
    }
}

QueryResult queryCalibrated(const SceneCell& test, const std::vector<ReferenceScene>& references,
                            const Parameters& parameters, const Variant& variant,
                            std::uint64_t seed, const DecisionCalibration& calibration,
                            int threads) {
    if (!parameters.decision.calibrated)
        return queryScene(test, references, parameters, variant, seed, threads);
    if (calibration.parametersHash != calibrationHash(parameters))
        throwBadInput(
            "the decision calibration was made with other parameters than the query's; "
            "recompute it (srs db calibrate) or query without decision.calibrated");
    const CalibratedDecision decision = calibratedDecision(parameters.decision, calibration);
    QueryResult result =
        queryScene(test, references, parameters, variant, seed, threads, decision.parameters);
    result.trace.notes = decision.notes;
    return result;
}

}  // namespace srs
