#pragma once
// The decision stepper's background work over a test manifest, as Qt-free controllers
// (the studio's Stepper tab runs them through its job runner):
//  - StepperEncoder: the tests' Scene cells (and, for the no_roi / no_depth_weight
//    ablations, the references re-encoded from their frames the same way);
//  - StepperMatcher: Π_s of every test for each of the N_iter runs (run k seeds RANSAC
//    with k, sec 7.2), for every channel mask, from one matching of all channels per
//    run, as srs evaluate does;
// and how its decisions are judged and summed up: with the evaluator's own rule and
// eq 7.1, 7.2 (srs/evaluation/recognition_rates.hpp).
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "srs/decision/decision_trace.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"
#include "srs/session/job_progress.hpp"
#include "srs/variant.hpp"

namespace srs {

/// A database scene as the stepper needs it: for the thesis's own encoding its cell,
/// for an ablation its frames (re-encoded).
struct StepperReference {
    ReferenceScene scene;
    std::vector<std::filesystem::path> frames;
};

/// The encodings the stepper matches.
struct StepperEncodings {
    std::string key;                              ///< Variant::encodingKey()
    std::vector<ReferenceScene> references;       ///< empty: the database's own cells
    std::vector<std::optional<SceneCell>> tests;  ///< per manifest test; none: error
    std::vector<std::string> errors;              ///< per manifest test ("" when encoded)
};

struct SteppedTest {
    std::string id;
    std::vector<std::string> expect;  ///< acceptable references; empty: a negative
    std::vector<std::string> expectedPlaces;
    /// Π_s of each run for every channel mask (index: H 1 + S 2 + V 4; 0 unused), all
    /// from one matching of every channel per run.
    std::array<std::vector<std::vector<MatchStatisticRow>>, 8> runsByChannels;
    std::vector<std::vector<MatchStatisticRow>> runs;  ///< Π_s of each run, the variant's channels
    std::vector<DecisionTrace> traces;                 ///< each run's decision
    int correctRuns = 0;                               ///< runs decided correctly
    std::string error;                                 ///< the test could not be encoded
    // The run shown:
    std::vector<MatchStatisticRow> pi;  ///< its Π_s
    DecisionTrace trace;                ///< its decision under the current parameters
    bool correct = false;               ///< every run decided correctly
};

struct StepperSummary {
    int positives = 0, negatives = 0, decided = 0;
    int runs = 1;                                    ///< N_iter
    int correctPositives = 0, correctNegatives = 0;  ///< correct (test, run) decisions
    double pAcc = 0, pRej = 0, pOverall = 0;         ///< percent; NaN without positives / negatives
};

class StepperEncoder {
  public:
    /// `parameters` are the database's encoding parameters; `database` names it in errors.
    StepperEncoder(std::string database, const Parameters& parameters, Variant variant);
    /// One step per re-encoded reference and per test (what: its name), numbered from
    /// `firstStep` of `totalSteps` (0: steps()); nullptr when cancelled. A test that
    /// cannot be encoded keeps its error; a reference that cannot be throws srs::Error.
    [[nodiscard]] std::shared_ptr<StepperEncodings> run(
        const std::vector<StepperReference>& references, const RecognitionManifest& manifest,
        const JobStep& step = {}, int firstStep = 0, int totalSteps = 0) const;
    /// How many steps run() takes for this variant.
    [[nodiscard]] int steps(std::size_t references, const RecognitionManifest& manifest) const;

  private:
    std::string database_;
    Parameters parameters_;
    Variant variant_;
};

class StepperMatcher {
  public:
    /// `parameters`: the database's, with the stepper's d_ratio.
    StepperMatcher(const Parameters& parameters, int runs);
    /// One step per (test, run) (what: the test's id), numbered from `firstStep` of
    /// `totalSteps`, and (total, total) at the end; nullopt when cancelled. `databaseReferences`
    /// are used when the encodings keep no references of their own.
    [[nodiscard]] std::optional<std::vector<SteppedTest>> run(
        const StepperEncodings& encodings, const std::vector<ReferenceScene>& databaseReferences,
        const RecognitionManifest& manifest, const JobStep& step = {}, int firstStep = 0,
        int totalSteps = 0) const;

  private:
    Parameters parameters_;
    int runs_;
};

/// Every run of `test`'s shown decision judged by runIsCorrect (srs evaluate's rule).
[[nodiscard]] bool decisionIsCorrect(const SteppedTest& test);
/// P_acc, P_rej, P_overall over every (test, run) by recognitionRates (eq 7.1, 7.2); a
/// test that could not be encoded is wrong in every run.
[[nodiscard]] StepperSummary summarise(const std::vector<SteppedTest>& tests);

}  // namespace srs
