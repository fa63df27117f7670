#pragma once
// Every decision explained down to its cause (issue 16): an ordered list of
// findings from the test's encoding, the matching of each reference and the
// decision, each with a stable code (docs/decision.md lists them), a severity,
// the numbers behind it and one sentence; plus the decision's counterfactuals.
// The root cause of a decision is its first finding of severity Cause.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "srs/decision/counterfactuals.hpp"
#include "srs/decision/decision_trace.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs {

enum class FindingStage { TestEncoding, ReferenceEncoding, Matching, Decision };
enum class FindingSeverity { Info, Warning, Cause };

struct Finding {
    FindingStage stage = FindingStage::Decision;
    std::string code;  ///< stable, e.g. "matching.ransac_skipped"
    FindingSeverity severity = FindingSeverity::Info;
    std::string message;                 ///< one sentence
    std::map<std::string, double> data;  ///< the numbers behind it
    std::string reference;               ///< the reference it is about, if any
    int channel = -1;                    ///< 0 H, 1 S, 2 V; -1: all
};

struct Explanation {
    std::vector<Finding> findings;
    std::vector<Counterfactual> counterfactuals;
    /// Which parameters the query ran with, in words (DatabaseParameters::profile, set by
    /// the caller); empty: not said.
    std::string parametersProfile;
    /// The first finding of severity Cause, or nullptr.
    [[nodiscard]] const Finding* cause() const;
};

/// What a query did and why it decided so. `encoding` (optional) is the test's
/// full encoding, for the keypoint counts at each filter; without it they come
/// from the cell. `comparisons` (optional, one per reference in order) give the
/// per-channel matches and RANSAC; `references` give the references' cells.
/// `withCounterfactuals` false leaves them out (re-deciding Π_s at every break
/// point), for callers that need only the findings.
[[nodiscard]] Explanation explainQuery(const SceneCell& test, const SceneEncoding* encoding,
                                       const std::vector<ReferenceScene>& references,
                                       const std::vector<SceneComparison>* comparisons,
                                       const DecisionTrace& trace, const Parameters& parameters,
                                       bool withCounterfactuals = true);

[[nodiscard]] const char* toString(FindingStage s);
[[nodiscard]] const char* toString(FindingSeverity s);
/// {"findings": [{stage, code, severity, message, data, ...}], "counterfactuals":
/// [{parameter, current, flip_at, decision_after, match_after}], "cause": code|null}.
[[nodiscard]] std::string explanationToJson(const Explanation& e);
/// The findings and counterfactuals as text, one line each.
[[nodiscard]] std::string explanationToText(const Explanation& e);

}  // namespace srs
