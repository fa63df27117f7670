// srs match <image1> <image2> [--channel H|S|V|all] [--json [out.json]] [--draw out.png]
// [--seed N] [--params p.json]: one-to-one SURF matches per channel and their
// epipolar verification (thesis sec 5.1.3 and 5.2.2), after the similarity vote when the
// parameters ask for it (features.consistency_*; docs/real_photos.md).
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/features/channel_keypoints.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/epipolar_verification.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/features/similarity_consistency.hpp"
#include "srs/image/image_io.hpp"

namespace srs::cli {

namespace {

using nlohmann::ordered_json;

struct MatchOptions {
    std::string image1;
    std::string image2;
    std::string channel = "all";
    std::string json;
    bool jsonGiven = false;
    std::string draw;
    std::string params;
    std::uint64_t seed = 0;
};

/// One channel: mutual-ratio matching, RANSAC, its line of the report, the verified points
/// to draw, and its JSON.
ordered_json matchChannel(const SurfResult& r1, const SurfResult& r2, Channel c,
                          const FeatureParameters& fp, std::uint64_t seed, std::ostream& report,
                          std::vector<cv::Point2f>& drawn1, std::vector<cv::Point2f>& drawn2,
                          int& totalVerified) {
    const int index = static_cast<int>(c);
    const std::string name(channelName(c));
    const MatchResult m = matchDescriptors(r1.descriptors, r2.descriptors, fp.dRatio);
    std::vector<cv::Point2f> p1;
    std::vector<cv::Point2f> p2;
    std::vector<float> turn, zoom;
    for (const DescriptorMatch& d : m.matches) {
        const SurfKeypoint& k1 = r1.keypoints[d.index1];
        const SurfKeypoint& k2 = r2.keypoints[d.index2];
        p1.emplace_back(k1.x, k1.y);
        p2.emplace_back(k2.x, k2.y);
        turn.push_back(k2.orientation - k1.orientation);
        zoom.push_back(k1.scale > 0 && k2.scale > 0 ? std::log2(k2.scale / k1.scale) : 0.0F);
    }
    // Beyond the thesis, as a comparison of scenes does it (features.consistency_*): only
    // the matches of the fullest (turn, scale) bin go on to RANSAC.
    const SimilarityVote vote =
        similarityConsistentMatches(turn, zoom, fp.consistencyAngleBin, fp.consistencyScaleBin);
    // One seed per channel, derived from --seed, so channels draw independently.
    const EpipolarResult e = verifyEpipolar(p1, p2, vote.kept, fp, seed * 3 + index);
    report << "  " << name << ": " << r1.keypoints.size() << " / " << r2.keypoints.size()
           << " keypoints, " << m.mutualBest << " mutual best, " << m.matches.size()
           << " pass θ1/θ2 < " << fp.dRatio << ", ";
    if (vote.ran)
        report << vote.keptCount << " agree in turn and scale, ";
    if (e.ransacRan) {
        report << e.inlierCount << " epipolar-verified (RANSAC, best of " << e.inliersPerRun.size()
               << " runs)\n";
    } else {
        report << "RANSAC skipped (" << e.skippedReason << "): " << e.inlierCount << " kept\n";
    }
    totalVerified += e.inlierCount;
    ordered_json matches = ordered_json::array();
    for (std::size_t i = 0; i < m.matches.size(); ++i) {
        const DescriptorMatch& d = m.matches[i];
        matches.push_back({{"index1", d.index1},
                           {"index2", d.index2},
                           {"x1", p1[i].x},
                           {"y1", p1[i].y},
                           {"x2", p2[i].x},
                           {"y2", p2[i].y},
                           {"theta1", d.theta1},
                           {"theta2", d.theta2},
                           {"kept_by_vote", vote.kept[i] != 0},
                           {"verified", e.inliers[i] != 0}});
        if (e.inliers[i]) {
            drawn1.push_back(p1[i]);
            drawn2.push_back(p2[i]);
        }
    }
    ordered_json f = ordered_json::array();
    for (int r = 0; r < 3; ++r) {
        f.push_back({e.fundamental(r, 0), e.fundamental(r, 1), e.fundamental(r, 2)});
    }
    return {{"computed", true},
            {"keypoints1", r1.keypoints.size()},
            {"keypoints2", r2.keypoints.size()},
            {"mutual_best", m.mutualBest},
            {"matches", m.matches.size()},
            {"similarity_vote", vote.ran},
            {"agreeing_in_turn_and_scale", vote.keptCount},
            {"ransac_ran", e.ransacRan},
            {"skipped_reason", e.skippedReason},
            {"verified", e.inlierCount},
            {"inliers_per_run", e.inliersPerRun},
            {"trials_per_run", e.trialsPerRun},
            {"seed", e.seed},
            {"fundamental", f},
            {"correspondences", matches}};
}

void runMatch(const MatchOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const FeatureParameters& fp = parameters.features;
    ChannelMask channels = channelsFromName(o.channel);
    const LoadedImage a = readImage(o.image1, ImageLimits::from(parameters.image));
    const LoadedImage b = readImage(o.image2, ImageLimits::from(parameters.image));
    const bool greyscale = a.greyscale || b.greyscale;
    // A greyscale frame has V only, so both frames are treated as greyscale.
    const ChannelKeypoints k1 = detectChannelKeypoints(a.bgr, greyscale, fp, {}, channels);
    const ChannelKeypoints k2 = detectChannelKeypoints(b.bgr, greyscale, fp, {}, channels);

    std::ostream& report = (o.jsonGiven && o.json.empty()) ? std::cerr : std::cout;
    report << o.image1 << " (" << a.bgr.cols << "x" << a.bgr.rows << ") <-> " << o.image2 << " ("
           << b.bgr.cols << "x" << b.bgr.rows << ")"
           << (greyscale ? ": a greyscale frame, V only" : "") << '\n';
    ordered_json channelsJson = ordered_json::object();
    std::vector<cv::Point2f> drawn1;
    std::vector<cv::Point2f> drawn2;
    int totalVerified = 0;
    for (const Channel c : {Channel::H, Channel::S, Channel::V}) {
        const int index = static_cast<int>(c);
        const std::string name(channelName(c));
        if (!k1.computed[index] || !k2.computed[index]) {
            channelsJson[name] = {{"computed", false}};
            continue;
        }
        channelsJson[name] =
            matchChannel(k1[c], k2[c], c, fp, o.seed, report, drawn1, drawn2, totalVerified);
    }
    report << "  total epipolar-verified: " << totalVerified << '\n';
    if (!o.draw.empty()) {
        writeImage(o.draw, drawCorrespondences(a.bgr, b.bgr, drawn1, drawn2));
        report << "drawing: " << o.draw << '\n';
    }
    if (o.jsonGiven) {
        ordered_json j;
        j["image1"] = o.image1;
        j["image2"] = o.image2;
        j["greyscale"] = greyscale;
        j["seed"] = o.seed;
        j["channels"] = channelsJson;
        j["total_verified"] = totalVerified;
        j["parameters"] = ordered_json::parse(toJson(parameters));
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace), o.json,
                 report);
    }
}

void setupMatch(CLI::App& app) {
    auto options = std::make_shared<MatchOptions>();
    auto* sub = app.add_subcommand(
        "match",
        "Match SURF keypoints of two frames per HSV channel (never across channels): "
        "dot-product matrix, θ = arccos, mutual best, θ1/θ2 < d_ratio (thesis sec 5.1.3), "
        "then RANSAC fundamental-matrix verification (sec 5.2.2). --draw shows the "
        "epipolar-verified correspondences as cyan lines (thesis Fig 5.9).");
    sub->add_option("image1", options->image1, "first frame")->required();
    sub->add_option("image2", options->image2, "second frame")->required();
    sub->add_option("--channel", options->channel, "H, S, V or all (default all)");
    auto* json =
        sub->add_option("--json", options->json, "write JSON to this file (no file: to stdout)")
            ->expected(0, 1);
    sub->add_option("--draw", options->draw, "write the correspondence drawing here");
    sub->add_option("--seed", options->seed, "RANSAC seed (default 0)")->check(seedValidator());
    sub->add_option("--params", options->params, "parameters JSON (see `srs params`)");
    sub->callback([options, json] {
        options->jsonGiven = json->count() > 0;
        runMatch(*options);
    });
}

const bool registered = registerCommand("match", setupMatch);

}  // namespace

}  // namespace srs::cli
