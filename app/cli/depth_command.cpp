// srs depth <manifest.json> [--json [out.json]] [--params p.json] [--seed N]:
// how well the encoder's ordinal depth orders the salient-SURF keypoints
// against a true disparity (issue 5): per pair of a depth manifest, Spearman's
// ρ between each Scene-cell keypoint's d_prox (eq 5.6) and the true disparity
// at its pixel, before and after the AHC layers (sec 5.2.3), and beside it
// the same ρ for cv::StereoSGBM's disparity sampled at the same keypoints.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/decision/rank_correlation.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/file_system.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/variant.hpp"

namespace srs::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct DepthOptions {
    std::string manifest;
    std::string json;
    bool jsonGiven = false;
    std::string params;
    std::uint64_t seed = 0;
    int minKeypoints = 10;
};

// The SGBM baseline's settings: OpenCV's documented recipe (P1 = 8·cn·b²,
// P2 = 32·cn·b²), a disparity range covering the encoder's flow ceiling.
struct SgbmSettings {
    int blockSize = 5;
    int numDisparities = 0;  ///< multiple of 16 ≥ depth.max_flow_fraction × width
    int uniquenessRatio = 10;
    int speckleWindowSize = 100;
    int speckleRange = 2;
    int disp12MaxDiff = 1;
};

SgbmSettings sgbmSettings(int width, double maxFlowFraction) {
    SgbmSettings s;
    const int range = static_cast<int>(std::ceil(maxFlowFraction * width));
    s.numDisparities = std::max(16, (range + 15) / 16 * 16);
    return s;
}

ordered_json toJson(const SgbmSettings& s) {
    return {{"mode", "MODE_SGBM"},
            {"min_disparity", 0},
            {"num_disparities", s.numDisparities},
            {"block_size", s.blockSize},
            {"p1", 8 * 3 * s.blockSize * s.blockSize},
            {"p2", 32 * 3 * s.blockSize * s.blockSize},
            {"uniqueness_ratio", s.uniquenessRatio},
            {"speckle_window_size", s.speckleWindowSize},
            {"speckle_range", s.speckleRange},
            {"disp12_max_diff", s.disp12MaxDiff}};
}

/// SGBM disparity of f1 (the left view) in pixels, CV_32F; negative = invalid.
cv::Mat sgbmDisparity(const cv::Mat& f1, const cv::Mat& f2, const SgbmSettings& s) {
    const int p1 = 8 * 3 * s.blockSize * s.blockSize;
    const int p2 = 32 * 3 * s.blockSize * s.blockSize;
    auto sgbm = cv::StereoSGBM::create(0, s.numDisparities, s.blockSize, p1, p2, s.disp12MaxDiff, 0,
                                       s.uniquenessRatio, s.speckleWindowSize, s.speckleRange,
                                       cv::StereoSGBM::MODE_SGBM);
    cv::Mat fixedPoint, disparity;
    sgbm->compute(f1, f2, fixedPoint);  // CV_16S, disparity × 16; invalid = (min − 1) × 16
    fixedPoint.convertTo(disparity, CV_32F, 1.0 / 16.0);
    return disparity;
}

/// The true disparity file, raw values (CV_64F), same size as f1.
cv::Mat readTrueDisparity(const DepthPair& pair, cv::Size frameSize) {
    requireRegularFile(pair.disparity, "a disparity image");
    cv::Mat raw = cv::imread(pair.disparity.string(), cv::IMREAD_UNCHANGED);
    if (raw.empty())
        throw Error(ErrorKind::Corrupt,
                    pair.disparity.string() + ": not a readable disparity image");
    if (raw.channels() > 1)
        cv::extractChannel(raw, raw, 0);
    if (raw.size() != frameSize)
        throwBadInput(pair.disparity.string() + ": disparity is " + std::to_string(raw.cols) + "x" +
                      std::to_string(raw.rows) + " but " + pair.frames[0].string() + " is " +
                      std::to_string(frameSize.width) + "x" + std::to_string(frameSize.height));
    cv::Mat values;
    raw.convertTo(values, CV_64F);
    return values;
}

/// Pass-(a) f1 keypoint of a Scene-matrix row. The Scene cell does not keep
/// the row → keypoint index, so it is recovered by equality of position, scale
/// and response (the encoder copies them bit for bit); -1 when none matches.
int f1KeypointOf(const SurfResult& k1, const SceneKeypoint& k, const ChannelFlow& flow) {
    int found = -1;
    for (std::size_t i = 0; i < k1.keypoints.size(); ++i) {
        const auto& s = k1.keypoints[i];
        if (s.x != k.x || s.y != k.y || s.scale != k.scale || s.response != k.strength)
            continue;
        found = static_cast<int>(i);
        if (i < flow.correspondenceOf.size() && flow.correspondenceOf[i] >= 0)
            break;
    }
    return found;
}

std::optional<double> rhoIfEnough(const std::vector<double>& a, const std::vector<double>& b,
                                  int minimum) {
    if (static_cast<int>(a.size()) < std::max(2, minimum))
        return std::nullopt;
    return spearmanRho(a, b);
}

ordered_json jsonValue(const std::optional<double>& v) {
    return v ? ordered_json(*v) : ordered_json();
}

std::string cell(const std::optional<double>& v) {
    if (!v)
        return "     -";
    char b[16];
    std::snprintf(b, sizeof b, "%6.3f", *v);
    return b;
}

struct PairResult {
    std::string id;
    int sceneKeypoints = 0;
    int withoutDepth = 0;  ///< scene keypoints kept with d_prox unknown (not scored)
    int scored = 0;        ///< scene keypoints with a valid truth and a d_prox before AHC
    int sgbmScored = 0;    ///< of those, with a valid SGBM disparity
    int flows = 0;         ///< kept pass-(a) flows with a valid truth
    /// Fraction of the scored keypoints (and of all kept flows) whose
    /// horizontal flow is more than 1 px from the true disparity: mismatches.
    std::optional<double> outliers, flowsOutliers;
    /// Range of the true disparity at the scored keypoints and over the frame:
    /// a narrow range (one surface) leaves ρ to the localisation noise.
    double truthMin = 0, truthMax = 0, frameTruthMin = 0, frameTruthMax = 0;
    std::optional<double> rho, rhoAfterAhc, sgbmRho, flowsRho;
    std::vector<std::string> warnings;
    /// Every scored keypoint, for inspecting what a ρ is made of: channel, position and
    /// scale, flow (u, v), d_prox before and after AHC, the truth and SGBM at its pixel.
    ordered_json salient = ordered_json::array();
};

/// The true disparity of a pair's f1, read at keypoint positions (rounded, clamped).
struct TrueDisparity {
    const cv::Mat& truth;
    const DepthPair& pair;
    [[nodiscard]] cv::Point pixel(float x, float y) const {
        return {std::clamp(static_cast<int>(std::lround(x)), 0, truth.cols - 1),
                std::clamp(static_cast<int>(std::lround(y)), 0, truth.rows - 1)};
    }
    [[nodiscard]] std::optional<double> at(cv::Point p) const {
        const double raw = truth.at<double>(p);
        if (raw == pair.invalidValue)
            return std::nullopt;
        return raw / pair.disparityScale;
    }
};

/// ρ of the salient-SURF keypoints of the Scene cell (all channels pooled), before
/// and after AHC, and of StereoSGBM at the same keypoints; each scored keypoint
/// goes into r.salient.
void scoreSalientKeypoints(const SceneEncoding& e, const TrueDisparity& truth,
                           const cv::Mat& sgbmMap, const DepthOptions& o, PairResult& r) {
    std::vector<double> before, after, truthAt, sgbmProx, sgbmTruth;
    int wrong = 0, unmapped = 0;
    for (int c = 0; c < 3; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        const auto& k1 = e.keypoints1.channels[cu];
        const auto& flow = e.flows[cu];
        for (const SceneKeypoint& k : e.cell.channels[cu].keypoints) {
            ++r.sceneKeypoints;
            if (!e.depth)
                continue;
            // kept with its depth unknown (keep_unreliable_without_depth)
            if (std::isnan(k.dProx)) {
                ++r.withoutDepth;
                continue;
            }
            const cv::Point p = truth.pixel(k.x, k.y);
            const auto t = truth.at(p);
            if (!t)
                continue;
            const int i = f1KeypointOf(k1, k, flow);
            const int j = i < 0 ? -1 : flow.correspondenceOf[static_cast<std::size_t>(i)];
            if (j < 0 || e.depth->status[static_cast<std::size_t>(j)] != FlowStatus::Kept) {
                if (e.cell.hasDepth)
                    ++unmapped;  // every row of a cell with depth has a kept flow
                continue;
            }
            before.push_back(e.depth->proximity[static_cast<std::size_t>(j)]);
            if (std::abs(e.depth->parallax[static_cast<std::size_t>(j)] - *t) > 1.0)
                ++wrong;
            after.push_back(k.dProx);
            truthAt.push_back(*t);
            const float s = sgbmMap.at<float>(p);
            if (s >= 0) {
                sgbmProx.push_back(s);
                sgbmTruth.push_back(*t);
            }
            const cv::Point2f uv = e.depth->flows[static_cast<std::size_t>(j)];
            r.salient.push_back({{"channel", std::string(channelName(static_cast<Channel>(c)))},
                                 {"x", k.x},
                                 {"y", k.y},
                                 {"scale", k.scale},
                                 {"u", uv.x},
                                 {"v", uv.y},
                                 {"d_prox", before.back()},
                                 {"d_prox_after_ahc", k.dProx},
                                 {"true_disparity", *t},
                                 {"sgbm_disparity", s >= 0 ? ordered_json(s) : ordered_json()}});
        }
    }
    r.scored = static_cast<int>(before.size());
    r.sgbmScored = static_cast<int>(sgbmProx.size());
    if (r.scored > 0) {
        r.outliers = static_cast<double>(wrong) / r.scored;
        r.truthMin = *std::min_element(truthAt.begin(), truthAt.end());
        r.truthMax = *std::max_element(truthAt.begin(), truthAt.end());
    }
    r.rho = rhoIfEnough(before, truthAt, o.minKeypoints);
    r.rhoAfterAhc = rhoIfEnough(after, truthAt, o.minKeypoints);
    r.sgbmRho = rhoIfEnough(sgbmProx, sgbmTruth, o.minKeypoints);
    if (unmapped > 0)
        r.warnings.push_back(
            std::to_string(unmapped) +
            " Scene-cell keypoints could not be traced back to a kept flow (not scored)");
    if (r.scored < o.minKeypoints)
        r.warnings.push_back(
            "only " + std::to_string(r.scored) +
            " salient-SURF keypoints with a depth and a valid true disparity: no ρ "
            "(--min-keypoints " +
            std::to_string(o.minKeypoints) + ")");
}

/// Diagnostic: ρ of every kept pass-(a) flow (the whole frame, the flows of D̂_prox).
void scoreAllFlows(const SceneEncoding& e, const TrueDisparity& truth, const DepthOptions& o,
                   PairResult& r) {
    if (!e.proximityDepth)
        return;
    const OrdinalDepthResult& d = *e.proximityDepth;
    std::vector<double> prox, t;
    int flowsWrong = 0;
    for (std::size_t j : d.kept) {
        const auto& fc = e.proximityCorrespondences[j];
        const auto v = truth.at(truth.pixel(fc.x1, fc.y1));
        if (!v)
            continue;
        prox.push_back(d.proximity[j]);
        t.push_back(*v);
        if (std::abs(d.parallax[j] - *v) > 1.0)
            ++flowsWrong;
    }
    r.flows = static_cast<int>(prox.size());
    if (r.flows > 0)
        r.flowsOutliers = static_cast<double>(flowsWrong) / r.flows;
    r.flowsRho = rhoIfEnough(prox, t, o.minKeypoints);
}

PairResult scorePair(const DepthPair& pair, const Parameters& parameters, const DepthOptions& o,
                     ordered_json& sgbmJson) {
    PairResult r;
    r.id = pair.id;
    const SceneCapture capture =
        loadSceneCapture(pair.frames[0], pair.frames[1], ImageLimits::from(parameters.image));
    EncodingOptions options;
    options.seed = o.seed;
    const SceneEncoding e = encodeScene(capture, parameters, options);
    r.warnings = e.warnings;
    const cv::Mat truthMap = readTrueDisparity(pair, capture.f1.size());
    const SgbmSettings sgbm = sgbmSettings(capture.f1.cols, parameters.depth.maxFlowFraction);
    if (sgbmJson.is_null())
        sgbmJson = toJson(sgbm);  // the first pair's (the range follows the width)
    const cv::Mat sgbmMap = sgbmDisparity(capture.f1, capture.f2, sgbm);
    const TrueDisparity truth{truthMap, pair};
    scoreSalientKeypoints(e, truth, sgbmMap, o, r);
    {
        const cv::Mat valid = truthMap != pair.invalidValue;
        double lo = 0, hi = 0;
        if (cv::countNonZero(valid) > 0)
            cv::minMaxLoc(truthMap, &lo, &hi, nullptr, nullptr, valid);
        r.frameTruthMin = lo / pair.disparityScale;
        r.frameTruthMax = hi / pair.disparityScale;
    }
    scoreAllFlows(e, truth, o, r);
    return r;
}

std::optional<double> meanOf(const std::vector<PairResult>& results,
                             std::optional<double> PairResult::*member, int& count) {
    double sum = 0;
    count = 0;
    for (const auto& r : results)
        if (r.*member) {
            sum += *(r.*member);
            ++count;
        }
    if (count == 0)
        return std::nullopt;
    return sum / count;
}

/// One pair's figures in srs depth's JSON.
ordered_json pairJson(const PairResult& r) {
    return {{"id", r.id},
            {"keypoints", r.scored},
            {"spearman", jsonValue(r.rho)},
            {"spearman_after_ahc", jsonValue(r.rhoAfterAhc)},
            {"sgbm_spearman", jsonValue(r.sgbmRho)},
            {"scene_keypoints", r.sceneKeypoints},
            {"scene_keypoints_without_depth", r.withoutDepth},
            {"fraction_known",
             r.sceneKeypoints > 0
                 ? ordered_json(static_cast<double>(r.sceneKeypoints - r.withoutDepth) /
                                r.sceneKeypoints)
                 : ordered_json()},
            {"sgbm_keypoints", r.sgbmScored},
            {"flows", r.flows},
            {"flows_spearman", jsonValue(r.flowsRho)},
            {"outliers", jsonValue(r.outliers)},
            {"true_disparity_range", {r.truthMin, r.truthMax}},
            {"frame_true_disparity_range", {r.frameTruthMin, r.frameTruthMax}},
            {"flows_outliers", jsonValue(r.flowsOutliers)},
            {"warnings", r.warnings},
            {"salient_keypoints", r.salient}};
}

void runDepth(const DepthOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const DepthManifest manifest = readDepthManifest(o.manifest);
    std::vector<PairResult> results;
    ordered_json sgbmJson;
    {
        ProgressLine progress("depth " + manifest.name, manifest.pairs.size());
        progress.update(0);
        for (const DepthPair& pair : manifest.pairs) {
            results.push_back(scorePair(pair, parameters, o, sgbmJson));
            progress.update(results.size());
        }
    }
    int nBefore = 0, nAfter = 0, nSgbm = 0, nFlows = 0;
    const auto meanBefore = meanOf(results, &PairResult::rho, nBefore);
    const auto meanAfter = meanOf(results, &PairResult::rhoAfterAhc, nAfter);
    const auto meanSgbm = meanOf(results, &PairResult::sgbmRho, nSgbm);
    const auto meanFlows = meanOf(results, &PairResult::flowsRho, nFlows);

    std::ostream& report = (o.jsonGiven && o.json.empty()) ? std::cerr : std::cout;
    report << manifest.name
           << ": Spearman ρ against the true disparity at the salient-SURF keypoints\n"
           << "  pair          kp  scored    ρ    ρ AHC  SGBM ρ (n)     all flows ρ (n)   >1px: kp "
              " flows\n";
    for (const auto& r : results) {
        char line[256];
        std::snprintf(line, sizeof line, "  %-12s %4d %5d  %s  %s  %s (%4d)  %s (%4d)    %s %s",
                      r.id.c_str(), r.sceneKeypoints, r.scored, cell(r.rho).c_str(),
                      cell(r.rhoAfterAhc).c_str(), cell(r.sgbmRho).c_str(), r.sgbmScored,
                      cell(r.flowsRho).c_str(), r.flows, cell(r.outliers).c_str(),
                      cell(r.flowsOutliers).c_str());
        report << line << '\n';
    }
    char line[256];
    std::snprintf(line, sizeof line, "  %-12s            %s  %s  %s         %s", "mean",
                  cell(meanBefore).c_str(), cell(meanAfter).c_str(), cell(meanSgbm).c_str(),
                  cell(meanFlows).c_str());
    report << line << '\n';
    report << "  means over the pairs with a ρ: " << nBefore << " of " << results.size()
           << " (salient-SURF), " << nSgbm << " (SGBM), " << nFlows << " (all flows)\n";
    int rows = 0, unknown = 0;
    for (const auto& r : results) {
        rows += r.sceneKeypoints;
        unknown += r.withoutDepth;
    }
    const double known = rows > 0 ? static_cast<double>(rows - unknown) / rows : 0.0;
    std::snprintf(line, sizeof line,
                  "  depth known for %d of %d Scene-matrix keypoints (%.1f %%; the others are "
                  "kept with d_prox unknown)",
                  rows - unknown, rows, 100.0 * known);
    report << line << '\n';
    for (const auto& r : results)
        for (const auto& w : r.warnings)
            report << "  " << r.id << ": warning: " << w << '\n';

    if (!o.jsonGiven)
        return;
    ordered_json pairs = ordered_json::array();
    for (const auto& r : results)
        pairs.push_back(pairJson(r));
    ordered_json j;
    j["pairs"] = pairs;
    j["mean_spearman"] = jsonValue(meanBefore);
    j["mean_spearman_after_ahc"] = jsonValue(meanAfter);
    j["mean_sgbm_spearman"] = jsonValue(meanSgbm);
    j["mean_flows_spearman"] = jsonValue(meanFlows);
    j["pairs_scored"] = nBefore;
    j["fraction_known"] = known;
    j["manifest"] = o.manifest;
    j["seed"] = o.seed;
    j["min_keypoints"] = o.minKeypoints;
    j["sgbm"] = sgbmJson;
    j["parameters"] = ordered_json::parse(srs::toJson(parameters));
    emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace), o.json,
             report);
}

void setupDepth(CLI::App& app) {
    auto o = std::make_shared<DepthOptions>();
    auto* sub = app.add_subcommand(
        "depth",
        "Ordinal depth of the encoder against true disparity on a depth manifest (e.g. "
        "../shared/data/depth/middlebury-2005-2006/manifest.json): per pair, Spearman ρ of the "
        "salient-SURF keypoints' d_prox before and after AHC, and of cv::StereoSGBM at the same "
        "keypoints (docs/encoding.md).");
    sub->add_option("manifest", o->manifest, "depth manifest.json")->required();
    auto* json = sub->add_option("--json", o->json, "write JSON to this file (no file: to stdout)")
                     ->expected(0, 1);
    sub->add_option("--params", o->params, "parameters JSON (see `srs params`)");
    sub->add_option("--seed", o->seed, "seed of the f1→f2 RANSAC (default 0)")
        ->check(seedValidator());
    sub->add_option("--min-keypoints", o->minKeypoints,
                    "fewest scored keypoints for a ρ (default 10; fewer: no ρ for the pair)")
        ->check(CLI::Range(2, 1000000));
    sub->callback([o, json] {
        o->jsonGiven = json->count() > 0;
        runDepth(*o);
    });
}

const bool registered = registerCommand("depth", setupDepth);

}  // namespace
}  // namespace srs::cli
