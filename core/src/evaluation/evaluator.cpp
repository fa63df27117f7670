#include "srs/evaluation/evaluator.hpp"
#include "srs/evaluation/recognition_rates.hpp"

#include "srs/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

#include "srs/database/shortlist_index.hpp"
#include "srs/database/vlad_vocabulary.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/bag_of_words.hpp"
#include "srs/features/surf.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/stage_timer.hpp"

namespace srs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    if (v.empty())
        return kNaN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct EncodedScene {
    SceneCell cell;
    cv::Mat bowDescriptors;  ///< whole-frame SURF descriptors of f1 (V channel)
    double ms = 0;
};

/// Runs f(i) for i in [0, n) on `threads` workers (0: all); exceptions are rethrown in order.
template <class F>
void parallelFor(std::size_t n, int threads, F f) {
    detail::parallelFor(n, resolveThreadCount(threads), f);
}

/// Throws the Error of a stopped evaluation when `stop` says so.
void throwIfStopped(const std::function<bool()>& stop, const std::string& stage,
                    const std::atomic<std::size_t>& done, std::size_t total) {
    if (stop && stop())
        throwBadInput("the evaluation was stopped while " + stage + ", after " +
                      std::to_string(done.load()) + " of " + std::to_string(total) + "; no result");
}

std::vector<EncodedScene> encodeAll(const std::vector<const ManifestScene*>& scenes,
                                    const Parameters& parameters, const EncodingOptions& options,
                                    int threads, const std::function<void(std::size_t)>& done,
                                    const std::function<bool()>& stop) {
    std::vector<EncodedScene> out(scenes.size());
    Parameters single = parameters;
    single.features.threads = 1;         // parallel over scenes instead
    EncodingOptions cellOnly = options;  // the cell and f1's V descriptors are kept
    cellOnly.frameResolutionMaps = false;
    std::atomic<std::size_t> finished{0};
    const auto caller = std::this_thread::get_id();  // progress is told from here only
    parallelFor(scenes.size(), threads, [&](std::size_t i) {
        throwIfStopped(stop, "encoding", finished, scenes.size());
        const auto& s = *scenes[i];
        const auto start = std::chrono::steady_clock::now();
        SceneCapture capture;
        try {
            capture = loadSceneCapture(s.frames[0],
                                       s.frames.size() > 1 ? s.frames[1] : std::filesystem::path(),
                                       ImageLimits::from(parameters.image));
        } catch (const Error& e) {
            throwBadInput("scene \"" + s.id + "\": " + e.what());
        }
        auto e = encodeScene(capture, single, cellOnly);
        out[i].cell = std::move(e.cell);
        out[i].bowDescriptors =
            e.keypoints1.channels[static_cast<std::size_t>(Channel::V)].descriptors;
        out[i].ms = millisecondsSince(start);
        const std::size_t now = ++finished;
        if (done && std::this_thread::get_id() == caller && now < scenes.size())
            done(now);
    });
    if (done)
        done(finished);
    return out;
}

/// Each variant's parameters (the run's, with its overlay laid over them: srs_cal & co)
/// and the encoding it needs (its encoding setting under those parameters' encoding hash).
struct VariantSettings {
    std::vector<Parameters> parameters;
    std::vector<std::string> encodingKey;
};

VariantSettings variantSettingsOf(const std::vector<Variant>& variants,
                                  const Parameters& parameters) {
    VariantSettings out{std::vector<Parameters>(variants.size(), parameters),
                        std::vector<std::string>(variants.size())};
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
        const Variant& v = variants[vi];
        Parameters& p = out.parameters[vi];
        if (!v.parametersOverlay.empty()) {
            p = parametersFromJson(v.parametersOverlay, "variant " + v.name, parameters);
            validate(p);
        }
        if (v.rule == DecisionRule::BagOfWords)
            out.encodingKey[vi] = "srs";
        else if (encodingHash(p) == encodingHash(parameters))
            out.encodingKey[vi] = v.encodingKey();
        else
            out.encodingKey[vi] = v.encodingKey() + "@" + encodingHashHex(p);
    }
    return out;
}

/// One decided (test, run).
struct EvaluatedRun {
    bool accepted = false;
    std::string matchId, candidatePlace;
    double score = kNaN, dT = kNaN, msPerRef = kNaN;
    std::string cause;  ///< run 0's first finding of severity cause
};

/// The references of a variant: the manifest's, encoded with its setting, then the
/// distractors, which must have been encoded as the run's own encoding.
std::vector<ReferenceScene> referencesOf(const RecognitionManifest& manifest,
                                         const std::vector<EncodedScene>& enc,
                                         const std::vector<ReferenceScene>& distractors,
                                         const std::string& encodingKey, const Variant& variant,
                                         const Parameters& variantParameters) {
    std::vector<ReferenceScene> refs;
    for (std::size_t r = 0; r < manifest.references.size(); ++r)
        refs.push_back({manifest.references[r].id, manifest.references[r].place, enc[r].cell});
    if (distractors.empty())
        return refs;
    if (encodingKey != "srs" || variant.rule == DecisionRule::BagOfWords)
        throwBadInput("variant " + variant.name +
                      " encodes or decides otherwise than the distractors were encoded; "
                      "evaluate it without distractors");
    for (const auto& d : distractors) {
        if (d.cell.parametersHash != enc[0].cell.parametersHash)
            throwBadInput("distractor " + d.id +
                          " was encoded with other parameters than the evaluation's "
                          "(encoding hash " +
                          encodingHashHex(variantParameters) +
                          "); add the distractors again with these parameters");
        refs.push_back(d);
    }
    return refs;
}

/// The bag-of-words peer: every test scored against the references' words once (the
/// same for every run: it is deterministic).
std::vector<EvaluatedRun> bagOfWordsRuns(const std::vector<EncodedScene>& enc, std::size_t nRef,
                                         std::size_t nTests, int nIter,
                                         const std::vector<ReferenceScene>& refs,
                                         const EvaluationParameters& evaluation) {
    std::vector<EvaluatedRun> runs(nTests * static_cast<std::size_t>(nIter));
    std::vector<cv::Mat> refDescriptors;
    for (std::size_t r = 0; r < nRef; ++r)
        refDescriptors.push_back(enc[r].bowDescriptors);
    const BagOfWords bow(refDescriptors, evaluation.bowVocabularySize,
                         evaluation.bowKmeansIterations, 0);
    for (std::size_t t = 0; t < nTests; ++t) {
        const auto s = bow.scores(enc[nRef + t].bowDescriptors);
        const auto best =
            static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin());
        EvaluatedRun run;
        run.score = s[best];
        run.candidatePlace = refs[best].place;
        run.accepted = s[best] > evaluation.bowScoreThreshold;
        if (run.accepted)
            run.matchId = refs[best].id;
        for (int k = 0; k < nIter; ++k)
            runs[t * static_cast<std::size_t>(nIter) + static_cast<std::size_t>(k)] = run;
    }
    return runs;
}

/// Each test's shortlist: the shortlist.k references whose VLAD vectors (a vocabulary
/// trained on the references) are nearest its own, as indices into `refs`.
std::vector<std::vector<std::size_t>> shortlistsOf(const std::vector<EncodedScene>& enc,
                                                   std::size_t nRef, std::size_t nTests,
                                                   const std::vector<ReferenceScene>& refs,
                                                   const ShortlistParameters& shortlist,
                                                   int threads) {
    const auto k = static_cast<std::size_t>(shortlist.k);
    std::vector<const SceneCell*> cells;
    cells.reserve(refs.size());
    for (const auto& r : refs)
        cells.push_back(&r.cell);
    const VladVocabulary vocabulary = VladVocabulary::train(cells, shortlist);
    std::vector<std::vector<float>> vectors(refs.size());
    parallelFor(refs.size(), threads,
                [&](std::size_t r) { vectors[r] = vocabulary.describe(refs[r].cell); });
    ExactInnerProductIndex index(vocabulary.dimension());
    for (std::size_t r = 0; r < refs.size(); ++r)
        index.add(static_cast<std::int64_t>(r), vectors[r]);
    std::vector<std::vector<std::size_t>> compared(nTests);
    parallelFor(nTests, threads, [&](std::size_t t) {
        for (const auto& hit : index.search(vocabulary.describe(enc[nRef + t].cell), k))
            compared[t].push_back(static_cast<std::size_t>(hit.sceneId));
    });
    return compared;
}

/// The per-test outcomes and the rates of eq 7.1 and 7.2 from a variant's runs.
void summariseRuns(const RecognitionManifest& manifest, const std::vector<EncodedScene>& enc,
                   const Variant& variant, const std::vector<EvaluatedRun>& runs, int nIter,
                   VariantSummary& summary) {
    const std::size_t nRef = manifest.references.size();
    std::vector<Retrieval> retrievals;
    std::vector<double> msPerRef, keypoints;
    double correctPos = 0, correctNeg = 0;
    for (std::size_t t = 0; t < manifest.tests.size(); ++t) {
        const auto& test = manifest.tests[t];
        const auto places = manifest.expectedPlaces(test);
        SceneOutcome o;
        o.id = test.id;
        o.positive = !test.expect.empty();
        o.expect = test.expect;
        o.keypoints = enc[nRef + t].cell.keypointCount(variant.channels);
        o.warnings = enc[nRef + t].cell.warnings;
        o.cause = runs[t * static_cast<std::size_t>(nIter)].cause;
        keypoints.push_back(static_cast<double>(o.keypoints));
        std::vector<double> scores, dts;
        for (int k = 0; k < nIter; ++k) {
            const auto& run =
                runs[t * static_cast<std::size_t>(nIter) + static_cast<std::size_t>(k)];
            const bool placeOk =
                std::find(places.begin(), places.end(), run.candidatePlace) != places.end();
            const bool correct = runIsCorrect(o.positive, run.accepted, run.matchId,
                                              run.candidatePlace, test.expect, places);
            o.accepted += run.accepted ? 1 : 0;
            o.correct += correct ? 1 : 0;
            if (run.accepted)
                ++o.matched[run.matchId];
            scores.push_back(run.score);
            dts.push_back(run.dT);
            msPerRef.push_back(run.msPerRef);
            retrievals.push_back(
                {std::isnan(run.score) ? -1.0 : run.score, o.positive, o.positive && placeOk});
        }
        o.gCandMedian = median(scores);
        o.dTMedian = median(dts);
        (o.positive ? correctPos : correctNeg) += o.correct;
        (o.positive ? summary.nPos : summary.nNeg) += 1;
        summary.scenes.push_back(std::move(o));
    }
    const RecognitionRates rates =
        recognitionRates(correctPos, summary.nPos, correctNeg, summary.nNeg, nIter);
    summary.pAcc = rates.pAcc;  // eq 7.1
    summary.pRej = rates.pRej;
    summary.pOverall = rates.pOverall;  // eq 7.2
    summary.pr = precisionRecall(std::move(retrievals));
    summary.keypointsMedian = median(keypoints);
    summary.queryMsPerReferenceMedian = median(msPerRef);
}

}  // namespace

namespace {

/// One (test, run)'s matching against its compared references, all channels.
struct Matched {
    std::vector<MatchingMatrix> perReference;  ///< per compared reference
    double msPerRef = kNaN;                    ///< the matching's time per reference
};

/// evaluateRecognition's state and stages: every scene encoded once per encoding
/// setting; each (test, run) matched once per encoding with every channel; then
/// each variant decided from that matching (the SRS rules) or by the bag of
/// words, and summarised.
class RecognitionEvaluation {
  public:
    RecognitionEvaluation(const RecognitionManifest& manifest, const Parameters& base,
                          const EvaluationOptions& options)
        : manifest_(manifest),
          options_(options),
          parameters_(encodingParametersOf(manifest, base)),
          settings_(variantSettingsOf(options.variants, parameters_)),
          nRef_(manifest.references.size()),
          nTests_(manifest.tests.size()),
          nIter_(options.iterations),
          nRuns_(nTests_ * static_cast<std::size_t>(nIter_)) {
        for (const auto& r : manifest.references)
            scenes_.push_back(&r);
        for (const auto& t : manifest.tests)
            scenes_.push_back(&t);
    }

    EvaluationResult run() {
        EvaluationResult result;
        result.dataset = manifest_.name;
        result.iterations = options_.iterations;
        result.parametersJson = toJson(parameters_, -1);
        result.distractors = options_.distractors.size();
        result.shortlist = options_.shortlist;
        if (manifest_.tests.empty())
            throwBadInput(manifest_.file.string() + ": the manifest has no tests");
        result.encodeMsMedian = encodeEverySetting();
        for (std::size_t vi = 0; vi < options_.variants.size(); ++vi)
            result.variants.push_back(evaluateVariant(vi));
        aggregate(result);
        return result;
    }

  private:
    void progress(const std::string& stage, std::size_t done, std::size_t total) const {
        if (options_.progress)
            options_.progress(stage, done, total);
    }

    /// One encoding per encoding setting, reused across iterations and variants; the
    /// median encoding time of the srs setting (or the first).
    double encodeEverySetting() {
        std::vector<double> encodeMs;
        for (std::size_t vi = 0; vi < options_.variants.size(); ++vi) {
            const Variant& v = options_.variants[vi];
            const std::string& key = settings_.encodingKey[vi];
            if (encodings_.count(key))
                continue;
            progress("encoding (" + key + ")", 0, scenes_.size());
            EncodingOptions eo;
            eo.useRoi = v.rule == DecisionRule::BagOfWords || v.useRoi;
            eo.useDepthWeight = v.rule == DecisionRule::BagOfWords || v.useDepthWeight;
            encodings_[key] = encodeAll(
                scenes_,
                v.rule == DecisionRule::BagOfWords ? parameters_ : settings_.parameters[vi], eo,
                options_.threads,
                [&](std::size_t d) { progress("encoding (" + key + ")", d, scenes_.size()); },
                options_.stopRequested);
            std::vector<double> ms;
            for (const auto& e : encodings_[key])
                ms.push_back(e.ms);
            encodeMsByKey_[key] = median(ms);
            if (key == "srs" || encodeMs.empty())
                encodeMs = ms;
        }
        return median(encodeMs);
    }

    /// The references each test is compared with: all of them, or its shortlist (the
    /// same for every run of a test), per encoding.
    const std::vector<std::vector<std::size_t>>& comparedFor(
        const std::string& key, const std::vector<EncodedScene>& enc,
        const std::vector<ReferenceScene>& refs) {
        if (const auto it = comparedOf_.find(key); it != comparedOf_.end())
            return it->second;
        std::vector<std::vector<std::size_t>> compared(nTests_);
        const std::size_t k = static_cast<std::size_t>(parameters_.shortlist.k);
        if (!options_.shortlist || k == 0 || k >= refs.size()) {
            for (auto& c : compared) {
                c.resize(refs.size());
                std::iota(c.begin(), c.end(), std::size_t{0});
            }
        } else {
            progress("shortlist index (" + key + ")", 0, refs.size());
            compared =
                shortlistsOf(enc, nRef_, nTests_, refs, parameters_.shortlist, options_.threads);
        }
        return comparedOf_.emplace(key, std::move(compared)).first->second;
    }

    /// Each (test, run) matched against every compared reference once per encoding, all
    /// channels; every variant of that encoding is decided from it (statisticRow keeps
    /// its channels' rows: the same Π_s as matching those channels alone, since each
    /// channel has its own RANSAC seed).
    const std::vector<Matched>& matchingFor(const std::string& key,
                                            const std::vector<EncodedScene>& enc,
                                            const std::vector<ReferenceScene>& refs,
                                            const Parameters& matchParameters) {
        if (const auto it = matchings_.find(key); it != matchings_.end())
            return it->second;
        std::vector<Matched> matched(nRuns_);
        const auto& compared = comparedFor(key, enc, refs);  // before the workers start
        const Variant everyChannel;  // its rule does not matter for the matching
        std::atomic<std::size_t> done{0};
        const auto caller = std::this_thread::get_id();  // progress is told from here only
        parallelFor(nRuns_, options_.threads, [&](std::size_t i) {
            throwIfStopped(options_.stopRequested, "matching (" + key + ")", done, nRuns_);
            const std::size_t t = i / static_cast<std::size_t>(nIter_);
            const auto k = static_cast<std::uint64_t>(i % static_cast<std::size_t>(nIter_));
            const auto start = std::chrono::steady_clock::now();
            const auto& which = compared[t];
            std::vector<ReferenceScene> subset;
            const bool all = which.size() == refs.size();
            if (!all)
                for (const std::size_t r : which)
                    subset.push_back(refs[r]);
            auto comparisons = compareWithReferences(enc[nRef_ + t].cell, all ? refs : subset,
                                                     matchParameters, everyChannel, k, 1);
            const double ms = millisecondsSince(start);
            for (auto& c : comparisons)
                matched[i].perReference.push_back(std::move(c.matching));
            matched[i].msPerRef = which.empty() ? kNaN : ms / static_cast<double>(which.size());
            const std::size_t now = ++done;
            if (std::this_thread::get_id() == caller && now < nRuns_)
                progress("matching (" + key + ")", now, nRuns_);
        });
        progress("matching (" + key + ")", done, nRuns_);
        return matchings_.emplace(key, std::move(matched)).first->second;
    }

    /// The variant's decision parameters: its own, or at the floors of a calibration on
    /// the references (never the tests), made once per encoding; its notes go to `summary`.
    DecisionParameters decisionParametersOf(std::size_t vi, const std::vector<ReferenceScene>& refs,
                                            VariantSummary& summary) {
        const Parameters& variantParameters = settings_.parameters[vi];
        if (!variantParameters.decision.calibrated)
            return variantParameters.decision;
        const std::string& key = settings_.encodingKey[vi];
        auto it = calibrations_.find(key);
        if (it == calibrations_.end()) {
            progress("calibrating (" + key + ")", 0, 1);
            DecisionCalibration calibration =
                calibrateDecision(refs, variantParameters, options_.threads);
            if (const int views = variantParameters.decision.calibrationSyntheticViews; views > 0) {
                progress("synthetic same-place views (" + key + ")", 0, 1);
                std::vector<SceneCapture>
                    frames;  // the manifest's references; none for distractors
                for (const auto& r : manifest_.references)
                    frames.push_back(loadSceneCapture(r.frames, r.id,
                                                      ImageLimits::from(variantParameters.image)));
                auto synthetic = syntheticSamePlaceComparisons(refs, frames, variantParameters,
                                                               views, options_.threads);
                calibration.comparisons.insert(calibration.comparisons.end(), synthetic.begin(),
                                               synthetic.end());
            }
            it = calibrations_.emplace(key, std::move(calibration)).first;
        }
        const CalibratedDecision calibrated =
            calibratedDecision(variantParameters.decision, it->second);
        summary.notes = calibrated.notes;
        return calibrated.parameters;
    }

    /// Every (test, run) of an SRS variant decided from its encoding's matching.
    std::vector<EvaluatedRun> srsRuns(std::size_t vi, const std::vector<EncodedScene>& enc,
                                      const std::vector<ReferenceScene>& refs,
                                      VariantSummary& summary) {
        const Variant& variant = options_.variants[vi];
        const std::string& key = settings_.encodingKey[vi];
        const Parameters& variantParameters = settings_.parameters[vi];
        const std::vector<Matched>& matched = matchingFor(key, enc, refs, variantParameters);
        const DecisionParameters decisionParameters = decisionParametersOf(vi, refs, summary);
        const auto& compared = comparedOf_.at(key);
        std::vector<EvaluatedRun> runs(nRuns_);
        std::atomic<std::size_t> done{0};
        parallelFor(nRuns_, options_.threads, [&](std::size_t i) {
            throwIfStopped(options_.stopRequested, "deciding (" + variant.name + ")", done, nRuns_);
            const std::size_t t = i / static_cast<std::size_t>(nIter_);
            const SceneCell& test = enc[nRef_ + t].cell;
            const auto& which = compared[t];
            std::vector<MatchStatisticRow> pi;
            pi.reserve(which.size());
            for (std::size_t j = 0; j < which.size(); ++j)
                pi.push_back(statisticRow(matched[i].perReference[j], test, refs[which[j]],
                                          variantParameters, variant.channels));
            const DecisionTrace trace = decideScene(std::move(pi), decisionParameters, variant);
            EvaluatedRun run;
            run.accepted = trace.accepted();
            if (const auto* m = trace.match())
                run.matchId = m->referenceId;
            if (trace.candidate) {
                const auto& c = trace.pi[*trace.candidate];
                run.candidatePlace = c.place;
                run.score = variant.rule == DecisionRule::Simple ? c.nPercent : trace.gCand;
            }
            run.dT = trace.dT;
            run.msPerRef = matched[i].msPerRef;
            if (i % static_cast<std::size_t>(nIter_) == 0) {  // run 0's root cause
                std::vector<ReferenceScene> subset;
                const bool all = which.size() == refs.size();
                if (!all)
                    for (const std::size_t r : which)
                        subset.push_back(refs[r]);
                const Explanation why = explainQuery(test, nullptr, all ? refs : subset, nullptr,
                                                     trace, variantParameters, false);
                if (const auto* c = why.cause())
                    run.cause = c->code;
            }
            runs[i] = run;
            ++done;
        });
        progress("deciding (" + variant.name + ")", done, nRuns_);
        return runs;
    }

    VariantSummary evaluateVariant(std::size_t vi) {
        const Variant& variant = options_.variants[vi];
        VariantSummary summary;
        summary.name = variant.name;
        const std::string& key = settings_.encodingKey[vi];
        const auto& enc = encodings_[key];
        summary.encodeMsMedian = encodeMsByKey_[key];
        const std::vector<ReferenceScene> refs = referencesOf(
            manifest_, enc, options_.distractors, key, variant, settings_.parameters[vi]);
        const std::vector<EvaluatedRun> runs =
            variant.rule == DecisionRule::BagOfWords
                ? bagOfWordsRuns(enc, nRef_, nTests_, nIter_, refs, parameters_.evaluation)
                : srsRuns(vi, enc, refs, summary);
        summariseRuns(manifest_, enc, variant, runs, nIter_, summary);
        return summary;
    }

    /// The encoders' warnings, and the result's query time: the srs variant's (or the first's).
    void aggregate(EvaluationResult& result) const {
        for (const auto& [key, enc] : encodings_)
            for (std::size_t i = 0; i < enc.size(); ++i)
                for (const auto& w : enc[i].cell.warnings)
                    result.warnings.push_back((i < nRef_ ? "reference \"" : "test \"") +
                                              scenes_[i]->id + "\" (" + key + "): " + w);
        for (const auto& v : result.variants)
            if (v.name == "srs")
                result.queryMsPerReferenceMedian = v.queryMsPerReferenceMedian;
        if (std::isnan(result.queryMsPerReferenceMedian) || result.queryMsPerReferenceMedian == 0)
            result.queryMsPerReferenceMedian =
                result.variants.empty() ? kNaN : result.variants[0].queryMsPerReferenceMedian;
    }

    const RecognitionManifest& manifest_;
    const EvaluationOptions& options_;
    const Parameters parameters_;
    const VariantSettings settings_;
    const std::size_t nRef_, nTests_;
    const int nIter_;
    const std::size_t nRuns_;
    std::vector<const ManifestScene*> scenes_;  ///< the references, then the tests
    std::map<std::string, std::vector<EncodedScene>> encodings_;
    std::map<std::string, double> encodeMsByKey_;
    std::map<std::string, DecisionCalibration> calibrations_;
    std::map<std::string, std::vector<std::vector<std::size_t>>> comparedOf_;
    std::map<std::string, std::vector<Matched>> matchings_;
};

}  // namespace

EvaluationResult evaluateRecognition(const RecognitionManifest& manifest, const Parameters& base,
                                     const EvaluationOptions& options) {
    return RecognitionEvaluation(manifest, base, options).run();
}

std::string evaluationToJson(const EvaluationResult& r) {
    using nlohmann::ordered_json;
    auto num = [](double x) { return std::isnan(x) ? ordered_json(nullptr) : ordered_json(x); };
    ordered_json j;
    j["dataset"] = r.dataset;
    j["iterations"] = r.iterations;
    j["distractors"] = r.distractors;
    j["shortlist"] = r.shortlist;
    ordered_json variants = ordered_json::object();
    ordered_json scenes = ordered_json::array();
    for (const auto& v : r.variants) {
        ordered_json x;
        x["P_acc"] = num(v.pAcc);
        x["P_rej"] = num(v.pRej);
        x["P_overall"] = num(v.pOverall);
        x["N_pos"] = v.nPos;
        x["N_neg"] = v.nNeg;
        x["auc"] = v.pr.averagePrecision;
        x["recall_at_100_precision"] = v.pr.recallAt100Precision;
        x["keypoints_median"] = num(v.keypointsMedian);
        x["query_ms_per_reference_median"] = num(v.queryMsPerReferenceMedian);
        x["encode_ms_median"] = num(v.encodeMsMedian);
        if (!v.notes.empty())
            x["notes"] = v.notes;
        ordered_json pr = ordered_json::array();
        for (const auto& p : v.pr.points)
            pr.push_back({p.threshold, p.precision, p.recall});
        x["pr_curve"] = pr;
        variants[v.name] = x;
        for (const auto& s : v.scenes) {
            ordered_json o;
            o["variant"] = v.name;
            o["id"] = s.id;
            o["expect"] = s.expect;
            o["positive"] = s.positive;
            o["accepted"] = s.accepted;
            o["correct"] = s.correct;
            o["matched"] = s.matched;
            o["G_cand_median"] = num(s.gCandMedian);
            o["D_t_median"] = num(s.dTMedian);
            o["keypoints"] = s.keypoints;
            o["cause"] = s.cause.empty() ? ordered_json(nullptr) : ordered_json(s.cause);
            o["warnings"] = s.warnings;
            scenes.push_back(o);
        }
    }
    j["variants"] = variants;
    j["scenes"] = scenes;
    j["timing"] = {{"encode_ms_median", num(r.encodeMsMedian)},
                   {"query_ms_per_reference_median", num(r.queryMsPerReferenceMedian)}};
    j["warnings"] = r.warnings;
    j["parameters"] = ordered_json::parse(r.parametersJson);
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string evaluationToMarkdown(const EvaluationResult& r) {
    std::ostringstream out;
    auto f = [](double x, int d) {
        if (std::isnan(x))
            return std::string("n/a");
        char b[32];
        std::snprintf(b, sizeof b, "%.*f", d, x);
        return std::string(b);
    };
    out << "### " << r.dataset << " (N_iter = " << r.iterations;
    if (r.distractors > 0)
        out << ", " << r.distractors << " distractors";
    if (r.shortlist)
        out << ", shortlist";
    out << ")\n\n";
    out << "| variant | P_acc (%) | P_rej (%) | P_overall (%) | N_pos | N_neg | AUC (AP) | recall "
           "@ 100 % precision | keypoints (median) | query ms / reference |\n";
    out << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& v : r.variants)
        out << "| " << v.name << " | " << f(v.pAcc, 2) << " | " << f(v.pRej, 2) << " | "
            << f(v.pOverall, 2) << " | " << v.nPos << " | " << v.nNeg << " | "
            << f(v.pr.averagePrecision, 3) << " | " << f(v.pr.recallAt100Precision, 3) << " | "
            << f(v.keypointsMedian, 0) << " | " << f(v.queryMsPerReferenceMedian, 3) << " |\n";
    out << "\nEncoding: median " << f(r.encodeMsMedian, 0) << " ms per scene.\n\n";
    for (const auto& v : r.variants)
        for (const auto& n : v.notes)
            out << "* " << v.name << ": " << n << "\n";
    out << "\n";
    for (const auto& v : r.variants) {
        if (v.name != "srs")
            continue;
        out << "Per-scene outcomes (srs): accepted runs / " << r.iterations
            << ", correct runs, matched reference, median G_cand, median D_t\n\n";
        out << "| test | expect | accepted | correct | matched | G_cand | D_t | keypoints | cause "
               "(run 0) "
               "|\n|---|---|---|---|---|---|---|---|---|\n";
        for (const auto& s : v.scenes) {
            std::string expect = s.expect.empty() ? "— (negative)" : "";
            for (std::size_t i = 0; i < s.expect.size() && i < 3; ++i)
                expect += (i ? ", " : "") + s.expect[i];
            if (s.expect.size() > 3)
                expect += ", …";
            std::string matched;
            for (const auto& [id, n] : s.matched)
                matched += (matched.empty() ? "" : ", ") + id + " ×" + std::to_string(n);
            out << "| " << s.id << " | " << expect << " | " << s.accepted << " | " << s.correct
                << " | " << (matched.empty() ? "—" : matched) << " | " << f(s.gCandMedian, 3)
                << " | " << f(s.dTMedian, 3) << " | " << s.keypoints << " | "
                << (s.cause.empty() ? "—" : s.cause) << " |\n";
        }
    }
    return out.str();
}

}  // namespace srs
