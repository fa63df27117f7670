#include "srs/scene/explanation.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace srs {

namespace {

std::string channelText(int c) {
    return std::string(channelName(static_cast<Channel>(c)));
}

/// "a", "a and b", "a, b and c".
std::string listInWords(const std::vector<std::string>& items) {
    std::string text;
    for (std::size_t i = 0; i < items.size(); ++i)
        text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return text;
}

std::string fixed(double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

Finding finding(FindingStage stage, std::string code, FindingSeverity severity, std::string message,
                std::map<std::string, double> data = {}, std::string reference = {},
                int channel = -1) {
    return {stage,           std::move(code),      severity, std::move(message),
            std::move(data), std::move(reference), channel};
}

bool contains(const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

void encodingFindings(const SceneCell& test, const SceneEncoding* encoding,
                      const Parameters& parameters, std::vector<Finding>& out) {
    constexpr auto S = FindingStage::TestEncoding;
    std::ostringstream counts;
    std::map<std::string, double> data;
    // the whole-frame cap (features.surf_max_keypoints): how many of f1's keypoints it dropped
    const bool cap = encoding && parameters.features.surfMaxKeypoints > 0;
    std::vector<std::string> dropped;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto inCell = static_cast<double>(test.channels[cu].size());
        counts << (c ? ", " : "") << channelText(c) << ' ';
        if (encoding) {
            const auto& k = encoding->keypointCounts[cu];
            counts << k[0] << " / " << k[1] << " / " << k[2];
            data[channelText(c) + "_whole_frame"] = k[0];
            data[channelText(c) + "_in_rois"] = k[1];
            if (cap) {
                const int n = encoding->keypoints1.channels[cu].droppedByCap;
                data[channelText(c) + "_dropped_by_cap"] = n;
                if (n > 0)
                    dropped.push_back(std::to_string(n) + " in " + channelText(c));
            }
        } else {
            counts << inCell;
        }
        data[channelText(c) + "_scene_matrix"] = inCell;
    }
    const std::string capped = dropped.empty()
                                   ? std::string()
                                   : " The whole frame keeps its " +
                                         std::to_string(parameters.features.surfMaxKeypoints) +
                                         " strongest SURF keypoints per channel "
                                         "(features.surf_max_keypoints); the cap dropped " +
                                         listInWords(dropped) + ".";
    out.push_back(finding(S, "encoding.keypoints", FindingSeverity::Info,
                          std::string("Test keypoints per channel") +
                              (encoding ? " (whole frame / in the ROIs / in the Scene matrix)"
                                        : " (in the Scene matrix)") +
                              ": " + counts.str() + "." + capped,
                          data));
    const auto& warnings = encoding ? encoding->warnings : test.warnings;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (test.channels[cu].size() > 0)
            continue;
        std::string why;
        if (test.greyscale && c != 2)
            why = "the frames are greyscale, so only V is encoded";
        else if (encoding && encoding->keypointCounts[cu][0] == 0)
            why = c == 0 ? "no hue keypoint in the whole frame (hue is masked where saturation is "
                           "below features.hue_min_saturation)"
                         : "no keypoint in the whole frame";
        else if (encoding && encoding->keypointCounts[cu][1] == 0)
            why = "no keypoint inside the salient ROIs";
        else if (encoding)
            why = "none of its keypoints in the ROIs had a verified flow";
        else
            why = "no keypoint in its Scene matrix";
        out.push_back(finding(
            S, "encoding.channel_empty", FindingSeverity::Warning,
            std::string("Channel ") + channelText(c) + " of the test is empty: " + why + ".", {},
            {}, c));
    }
    if (test.motion == SidewaysMotion::Left)
        out.push_back(finding(S, "encoding.frames_reversed", FindingSeverity::Info,
                              "The test's frames are in the other order (the camera moved left "
                              "from f1 to f2); the depth was measured that way."));
    if (!test.hasDepth) {
        std::string why = "a single frame";
        if (contains(warnings, "moved vertically, not sideways"))
            why = "a pair whose camera moved vertically, not sideways (encoded as f1 alone)";
        else if (contains(warnings, "no horizontal displacement"))
            why =
                "a pair without sideways displacement (identical frames, or the camera did not "
                "move)";
        else if (contains(warnings, "sideways direction"))
            why = "a pair whose sideways direction is ambiguous (encoded as f1 alone)";
        else if (contains(warnings, "without depth") || contains(warnings, "no usable"))
            why = "a pair without a usable flow of its salient keypoints";
        out.push_back(finding(S, "encoding.no_depth", FindingSeverity::Info,
                              "Depth is unavailable for the test: " + why +
                                  "; the rank correlations run over x and y."));
    }
    for (const auto& w : warnings) {
        const bool ends = !w.empty() && (w.back() == '.' || w.back() == '?' || w.back() == '!');
        out.push_back(finding(S, "encoding.warning", FindingSeverity::Warning,
                              "Encoder warning: " + w + (ends ? "" : ".")));
    }
    const std::size_t total = test.keypointCount();
    std::size_t most = 0;
    for (const auto& m : test.channels)
        most = std::max(most, m.size());
    const auto minimum = static_cast<std::size_t>(parameters.features.ransacMinPoints);
    if (most < minimum)
        out.push_back(finding(S, "encoding.too_few_keypoints", FindingSeverity::Cause,
                              "The test has " + std::to_string(total) +
                                  " salient keypoints, at most " + std::to_string(most) +
                                  " in one channel: fewer than RANSAC's minimum of " +
                                  std::to_string(minimum) +
                                  " matches (features.ransac_min_points), so no match of any "
                                  "channel can be verified.",
                              {{"keypoints", static_cast<double>(total)},
                               {"most_in_a_channel", static_cast<double>(most)},
                               {"ransac_min_points", static_cast<double>(minimum)}}));
}

void matchingFindings(const std::vector<ReferenceScene>& references,
                      const std::vector<SceneComparison>& comparisons, const DecisionTrace& trace,
                      const Parameters& parameters, std::vector<Finding>& out) {
    constexpr auto S = FindingStage::Matching;
    const auto& fp = parameters.features;
    const bool voting = fp.consistencyAngleBin > 0 || fp.consistencyScaleBin > 0;
    bool anyRan = false;
    std::size_t mostMatches = 0;
    std::string mostAt;
    for (std::size_t r = 0; r < comparisons.size(); ++r)
        for (int c = 0; c < 3; ++c) {
            const auto cu = static_cast<std::size_t>(c);
            anyRan = anyRan || comparisons[r].epipolar[cu].ransacRan;
            // what RANSAC was given: the vote's matches when it ran
            const auto& vote = comparisons[r].similarity[cu];
            const std::size_t given = vote.ran ? static_cast<std::size_t>(vote.keptCount)
                                               : comparisons[r].matches[cu].matches.size();
            if (given > mostMatches) {
                mostMatches = given;
                mostAt = references[r].id + " (" + channelText(c) + ")";
            }
        }
    if (!comparisons.empty() && !anyRan)
        out.push_back(finding(
            S, "matching.ransac_never_ran", FindingSeverity::Cause,
            "RANSAC never ran: every reference has fewer than " +
                std::to_string(parameters.features.ransacMinPoints) + " one-to-one matches" +
                (voting ? " agreeing in turn and scale" : "") + " in every channel (the most: " +
                std::to_string(mostMatches) + (mostAt.empty() ? std::string() : " with " + mostAt) +
                "), so no match is verified and N% = 0 everywhere.",
            {{"most_matches", static_cast<double>(mostMatches)},
             {"ransac_min_points", static_cast<double>(parameters.features.ransacMinPoints)}}));
    if (!trace.candidate || *trace.candidate >= comparisons.size())
        return;
    const std::size_t k = *trace.candidate;
    const auto& cmp = comparisons[k];
    const std::string& id = references[k].id;
    int verified = 0;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto n = cmp.matches[cu].matches.size();
        const auto& e = cmp.epipolar[cu];
        std::string text = std::string("Candidate ") + id + ", channel " + channelText(c) + ": " +
                           std::to_string(n) + " one-to-one matches; ";
        const auto& vote = cmp.similarity[cu];
        if (vote.ran) {
            text += std::to_string(vote.keptCount) + " of them agree in turn and scale";
            std::vector<std::string> where;
            if (fp.consistencyAngleBin > 0)
                where.push_back("turned by about " + fixed(vote.turnDegrees, 0) + "°");
            if (fp.consistencyScaleBin > 0)
                where.push_back("scaled by about " + fixed(vote.zoom, 2));
            text += where.empty() ? "; " : " (" + listInWords(where) + "); ";
        }
        if (e.ransacRan)
            text += "RANSAC ran, " + std::to_string(e.inlierCount) + " inliers.";
        else if (n == 0)
            text += "nothing to verify.";
        else
            text += "RANSAC skipped (" + e.skippedReason + ").";
        verified += e.ransacRan ? e.inlierCount : 0;
        out.push_back(
            finding(S, "matching.channel", FindingSeverity::Info, text,
                    {{"matches", static_cast<double>(n)},
                     {"agreeing_in_turn_and_scale",
                      static_cast<double>(vote.ran ? vote.keptCount : static_cast<int>(n))},
                     {"ransac_ran", e.ransacRan ? 1.0 : 0.0},
                     {"inliers", static_cast<double>(e.inlierCount)}},
                    id, c));
    }
    if (!trace.accepted() && verified == 0 && anyRan)
        out.push_back(
            finding(S, "matching.candidate_unverified", FindingSeverity::Cause,
                    "No match with the candidate " + id + " was verified by RANSAC in any channel.",
                    {}, id));
}

void decisionFindings(const DecisionTrace& t, std::vector<Finding>& out) {
    constexpr auto S = FindingStage::Decision;
    for (const auto& n : t.notes)
        out.push_back(finding(S, "decision.calibration", FindingSeverity::Info, n));
    if (t.pi.empty() || !t.candidate) {
        out.push_back(finding(S, "decision.empty_database", FindingSeverity::Cause,
                              "The reference database is empty: nothing can match."));
        return;
    }
    const std::size_t c = *t.candidate;
    const auto& cand = t.pi[c];
    out.push_back(finding(S, "decision.candidate", FindingSeverity::Info,
                          "The candidate is " + cand.referenceId + ": G_cand = " +
                              fixed(t.gCand, 4) + ", N% = " + fixed(cand.nPercent, 1) + ".",
                          {{"G_cand", t.gCand}, {"N_percent", cand.nPercent}}, cand.referenceId));
    // the best reference of another place
    std::optional<std::size_t> rival;
    const std::string place = cand.place.empty() ? cand.referenceId : cand.place;
    for (std::size_t i = 0; i < t.pi.size(); ++i) {
        const std::string p = t.pi[i].place.empty() ? t.pi[i].referenceId : t.pi[i].place;
        if (p != place && (!rival || t.pi[i].gc > t.pi[*rival].gc))
            rival = i;
    }
    if (rival)
        out.push_back(finding(S, "decision.competitor", FindingSeverity::Info,
                              "The nearest competing place is " + t.pi[*rival].referenceId +
                                  " with G_c = " + fixed(t.pi[*rival].gc, 4) + ", a margin of " +
                                  fixed(t.gCand - t.pi[*rival].gc, 4) + ".",
                              {{"G_c", t.pi[*rival].gc}, {"margin", t.gCand - t.pi[*rival].gc}},
                              t.pi[*rival].referenceId));
    if (t.variant.rule == DecisionRule::Simple) {
        out.push_back(finding(S, t.accepted() ? "decision.accepted" : "decision.below_simple",
                              t.accepted() ? FindingSeverity::Info : FindingSeverity::Cause,
                              "SimpSRS: N%cand " + fixed(cand.nPercent, 1) +
                                  (t.accepted() ? " > " : " <= ") +
                                  fixed(t.variant.simplePercent, 1) + "."));
        return;
    }
    if (t.ambiguous)
        out.push_back(finding(S, "decision.ambiguous", FindingSeverity::Info,
                              "Δ_s is empty (no row of the N_top largest G_c has N% > t_% = " +
                                  fixed(t.parameters.tPercent, 2) +
                                  "): the ambiguous case, D_min is raised to D*_min = " +
                                  fixed(t.dMinUsed, 4) + "."));
    else if (!t.candidateInDelta)
        out.push_back(finding(S, "decision.candidate_not_in_delta", FindingSeverity::Warning,
                              "The candidate is not in Δ_s (its N% is at most t_% = " +
                                  fixed(t.parameters.tPercent, 2) +
                                  "): N%Ξ comes from other rows."));
    const bool onlyCandidate = t.delta.empty() || (t.delta.size() == 1 && t.delta[0] == c);
    if (onlyCandidate)
        out.push_back(finding(S, "decision.threshold_did_not_discriminate", FindingSeverity::Info,
                              std::string("Δ_s ") +
                                  (t.delta.empty() ? "is empty" : "holds only the candidate") +
                                  ", so D_t = G_cand: the adaptive threshold did not discriminate; "
                                  "only the floor D_min decides."));
    if (t.accepted()) {
        out.push_back(
            finding(S, "decision.accepted", FindingSeverity::Info,
                    "ACCEPT: G_cand = " + fixed(t.gCand, 4) + " >= D_t = " + fixed(t.dT, 4) +
                        " and >= " + (t.ambiguous ? "D*_min" : "D_min") + " = " +
                        fixed(t.dMinUsed, 4) + "; the test matches " + cand.referenceId + ".",
                    {{"G_cand", t.gCand}, {"D_t", t.dT}, {"D_min", t.dMinUsed}}, cand.referenceId));
    } else if (t.gCand < t.dMinUsed) {
        out.push_back(finding(S, "decision.below_floor", FindingSeverity::Cause,
                              "REJECT: G_cand = " + fixed(t.gCand, 4) + " < " +
                                  (t.ambiguous ? "D*_min" : "D_min") + " = " +
                                  fixed(t.dMinUsed, 4) + ".",
                              {{"G_cand", t.gCand}, {"D_min", t.dMinUsed}}, cand.referenceId));
    } else {
        out.push_back(finding(S, "decision.below_dt", FindingSeverity::Cause,
                              "REJECT: G_cand = " + fixed(t.gCand, 4) +
                                  " < D_t = " + fixed(t.dT, 4) +
                                  ": the candidate's rank correlations are weaker than those of "
                                  "the best few matches.",
                              {{"G_cand", t.gCand}, {"D_t", t.dT}}, cand.referenceId));
    }
}

}  // namespace

const Finding* Explanation::cause() const {
    for (const auto& f : findings)
        if (f.severity == FindingSeverity::Cause)
            return &f;
    return nullptr;
}

Explanation explainQuery(const SceneCell& test, const SceneEncoding* encoding,
                         const std::vector<ReferenceScene>& references,
                         const std::vector<SceneComparison>* comparisons,
                         const DecisionTrace& trace, const Parameters& parameters,
                         bool withCounterfactuals) {
    Explanation e;
    encodingFindings(test, encoding, parameters, e.findings);
    if (trace.candidate && *trace.candidate < references.size()) {
        const auto& ref = references[*trace.candidate];
        if (!ref.cell.hasDepth && test.hasDepth)
            e.findings.push_back(finding(
                FindingStage::ReferenceEncoding, "reference.no_depth", FindingSeverity::Info,
                "The candidate " + ref.id +
                    " has no depth (a single frame or no usable flow): "
                    "z is unavailable in its row although the test has it.",
                {}, ref.id));
        for (int c = 0; c < 3; ++c)
            if (ref.cell.channels[static_cast<std::size_t>(c)].size() == 0 &&
                test.channels[static_cast<std::size_t>(c)].size() > 0)
                e.findings.push_back(finding(
                    FindingStage::ReferenceEncoding, "reference.channel_empty",
                    FindingSeverity::Warning,
                    std::string("Channel ") + channelText(c) + " of the candidate " + ref.id +
                        " is empty" + (ref.cell.greyscale ? " (a greyscale reference)" : "") + ".",
                    {}, ref.id, c));
    }
    if (comparisons)
        matchingFindings(references, *comparisons, trace, parameters, e.findings);
    decisionFindings(trace, e.findings);
    if (withCounterfactuals)
        e.counterfactuals = decisionCounterfactuals(trace);
    return e;
}

const char* toString(FindingStage s) {
    switch (s) {
        case FindingStage::TestEncoding:
            return "test_encoding";
        case FindingStage::ReferenceEncoding:
            return "reference_encoding";
        case FindingStage::Matching:
            return "matching";
        case FindingStage::Decision:
            return "decision";
    }
    return "?";
}

const char* toString(FindingSeverity s) {
    switch (s) {
        case FindingSeverity::Info:
            return "info";
        case FindingSeverity::Warning:
            return "warning";
        case FindingSeverity::Cause:
            return "cause";
    }
    return "?";
}

std::string explanationToJson(const Explanation& e) {
    using nlohmann::ordered_json;
    ordered_json j;
    ordered_json findings = ordered_json::array();
    for (const auto& f : e.findings) {
        ordered_json x;
        x["stage"] = toString(f.stage);
        x["code"] = f.code;
        x["severity"] = toString(f.severity);
        x["message"] = f.message;
        ordered_json data = ordered_json::object();
        for (const auto& [k, v] : f.data)
            data[k] = std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
        x["data"] = data;
        if (!f.reference.empty())
            x["reference"] = f.reference;
        if (f.channel >= 0)
            x["channel"] = channelText(f.channel);
        findings.push_back(x);
    }
    j["findings"] = findings;
    ordered_json cf = ordered_json::array();
    for (const auto& c : e.counterfactuals) {
        ordered_json x;
        x["parameter"] = c.parameter;
        x["current"] = c.current;
        x["flip_at"] = c.flipAt ? ordered_json(*c.flipAt) : ordered_json(nullptr);
        x["decision_after"] =
            c.flipAt ? ordered_json(toString(c.decisionAfter)) : ordered_json(nullptr);
        x["match_after"] =
            c.flipAt && !c.matchAfter.empty() ? ordered_json(c.matchAfter) : ordered_json(nullptr);
        cf.push_back(x);
    }
    j["counterfactuals"] = cf;
    j["cause"] = e.cause() ? ordered_json(e.cause()->code) : ordered_json(nullptr);
    return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string explanationToText(const Explanation& e) {
    std::ostringstream out;
    if (!e.parametersProfile.empty())
        out << "Parameters: " << e.parametersProfile << ".\n";
    out << "Findings:\n";
    for (const auto& f : e.findings)
        out << "  [" << toString(f.severity) << "] " << f.code << ": " << f.message << '\n';
    if (const auto* c = e.cause())
        out << "Cause: " << c->code << ".\n";
    if (!e.counterfactuals.empty()) {
        out << "Counterfactuals (the nearest value that flips the decision):\n";
        for (const auto& c : e.counterfactuals) {
            out << "  " << c.parameter << " = " << c.current << ": ";
            if (!c.flipAt) {
                out << "no value in range flips it\n";
                continue;
            }
            char b[64];
            std::snprintf(b, sizeof b, "%.10g", *c.flipAt);
            out << "at " << b << " -> " << toString(c.decisionAfter)
                << (c.matchAfter.empty() ? "" : " (" + c.matchAfter + ")") << '\n';
        }
    }
    return out.str();
}

}  // namespace srs
