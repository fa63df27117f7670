#pragma once
// The thesis's evaluation (chapter 7): a reference database from a manifest,
// every test decided N_iter times (run k uses seed k), P_acc, P_rej, P_overall
// (eq 7.1, 7.2) per variant (sec 7.3), plus precision-recall and the
// bag-of-words peer.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "srs/evaluation/manifest.hpp"
#include "srs/evaluation/precision_recall.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/variant.hpp"

namespace srs {

struct EvaluationOptions {
    std::vector<Variant> variants{Variant{}};
    int iterations = 20;  ///< N_iter
    int threads = 0;      ///< workers over scenes (0: all)
    /// Distractor references (issue 18, docs/scale.md) added to the manifest's, encoded
    /// with the run's parameters (srs db add-distractors); refused for a variant that
    /// encodes otherwise (no_roi, no_depth_weight, other encoding parameters).
    std::vector<ReferenceScene> distractors;
    /// Each test is compared with the shortlist.k references (distractors included)
    /// whose VLAD vectors are nearest its own (shortlist.hpp), not with all of them.
    bool shortlist = false;
    /// progress(stage, done, total), from the calling thread
    std::function<void(const std::string&, std::size_t, std::size_t)> progress;
    /// Asked before each scene's encoding, each (test, run)'s matching and each decision,
    /// from any worker: true stops the evaluation, which then throws Error(BadInput)
    /// naming the stage and how far it got (srs evaluate --max-minutes). Empty: never.
    std::function<bool()> stopRequested;
};

struct SceneOutcome {
    std::string id;
    bool positive = false;
    std::vector<std::string> expect;
    int accepted = 0;                    ///< runs that accepted
    int correct = 0;                     ///< runs decided correctly
    std::map<std::string, int> matched;  ///< accepted reference -> runs
    double gCandMedian = 0;              ///< median candidate score (G_cand, N%cand or cosine)
    double dTMedian = 0;                 ///< median D_t (NaN for SimpSRS and BoW)
    std::size_t keypoints = 0;           ///< N_1d of the test scene
    std::vector<std::string> warnings;   ///< the test encoder's warnings
    std::string cause;                   ///< run 0's root cause (explanation.hpp), empty: none
};

struct VariantSummary {
    std::string name;
    double pAcc = 0, pRej = 0, pOverall = 0;  ///< percent (eq 7.1, 7.2)
    int nPos = 0, nNeg = 0;
    PrCurve pr;
    std::vector<SceneOutcome> scenes;
    double keypointsMedian = 0;  ///< test scenes' N_1d
    double queryMsPerReferenceMedian = 0;
    double encodeMsMedian = 0;       ///< of this variant's encoding
    std::vector<std::string> notes;  ///< e.g. the calibrated floors and their source
};

struct EvaluationResult {
    std::string dataset;
    int iterations = 0;
    std::vector<VariantSummary> variants;
    double encodeMsMedian = 0;
    double queryMsPerReferenceMedian = 0;  ///< of the srs variant (or the first one)
    std::string parametersJson;
    std::vector<std::string> warnings;  ///< every scene's encoder warnings, named
    std::size_t distractors = 0;        ///< distractor references added
    bool shortlist = false;             ///< compared with the shortlist only
};

/// Runs the evaluation. Throws Error(BadInput) naming the entry for a scene
/// that cannot be encoded (a missing or corrupt frame, frames of different sizes).
[[nodiscard]] EvaluationResult evaluateRecognition(const RecognitionManifest& manifest,
                                                   const Parameters& parameters,
                                                   const EvaluationOptions& options);

[[nodiscard]] std::string evaluationToJson(const EvaluationResult& result);
/// The tables in the layout of thesis Tables 7.2-7.15, plus per-scene outcomes.
[[nodiscard]] std::string evaluationToMarkdown(const EvaluationResult& result);

}  // namespace srs
