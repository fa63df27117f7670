// srs encode <f1> [<f2>] -o scene.srsc [--params p.json] [--seed N] [--dump DIR] [--json]:
// the encoder of thesis chapters 4-5, from frames to the Scene cell M_s.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/file_system.hpp"
#include "srs/image/image_io.hpp"
#include "srs/image/pictures.hpp"
#include "srs/scene/scene_cell_file.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::cli {
namespace {

struct EncodeOptions {
    std::string f1, f2, output, params, dump;
    std::uint64_t seed = 0;
    JsonOption json;
};

const char* const kChannels[3] = {"H", "S", "V"};

nlohmann::ordered_json summary(const SceneEncoding& e) {
    nlohmann::ordered_json j;
    j["frame_size"] = {e.cell.frameSize.width, e.cell.frameSize.height};
    j["working_size"] = {e.cell.workingSize.width, e.cell.workingSize.height};
    j["has_depth"] = e.cell.hasDepth;
    j["greyscale"] = e.cell.greyscale;
    nlohmann::ordered_json channels;
    for (int c = 0; c < 3; ++c) {
        const auto& k = e.keypointCounts[static_cast<std::size_t>(c)];
        nlohmann::ordered_json ch;
        ch["keypoints_f1"] = k[0];
        ch["in_rois"] = k[1];
        ch["salient_surf"] = k[2];
        if (!e.flows[static_cast<std::size_t>(c)].matches.matches.empty() ||
            e.flows[static_cast<std::size_t>(c)].epipolar.ransacRan) {
            ch["matches_f1_f2"] = e.flows[static_cast<std::size_t>(c)].matches.matches.size();
            ch["epipolar_inliers"] = e.flows[static_cast<std::size_t>(c)].epipolar.inlierCount;
        }
        channels[kChannels[c]] = ch;
    }
    j["channels"] = channels;
    j["keypoints"] = e.cell.keypointCount();
    if (e.proximityDepth)
        j["proximity_flows"] = e.proximityDepth->kept.size();
    j["rois"] = e.rois.rois.size();
    if (e.depth) {
        j["depth_kept"] = e.depth->kept.size();
        j["depth_layers"] = e.depth->clusterCount;
    }
    j["warnings"] = e.warnings;
    j["timing_ms"] = e.timingMs;
    return j;
}

void dumpIntermediates(const SceneEncoding& e, const SceneCapture& capture,
                       const std::filesystem::path& dir, nlohmann::ordered_json& index) {
    makeOutputFolder(dir);
    nlohmann::ordered_json maps;
    auto save = [&](const std::string& key, const cv::Mat& image) {
        if (image.empty())
            return;
        const std::string file = key + ".png";
        writeImage(dir / file, image);
        maps[key] = file;
    };
    save("f1", capture.f1);
    save("f2", capture.f2);
    for (const auto& f : e.saliency.features)
        save("C_" + f.key, mapToPicture(f.conspicuity, cv::COLORMAP_INFERNO));
    save("S_m", mapToPicture(e.saliency.saliencyFrame, cv::COLORMAP_INFERNO));
    save("S_dm", mapToPicture(e.saliency.depthWeightedFrame, cv::COLORMAP_INFERNO));
    if (!e.rois.labels.empty()) {
        save("L_m", e.rois.labels);  // 16-bit labels, 0 = background
        save("L_m_colour", labelsToFalseColour(e.rois.labels));
    }
    if (e.proximityDepth) {  // pass (a): the maps that weight S_dm
        cv::Mat sparse;
        cv::dilate(e.proximityDepth->sparseProximity, sparse,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
        save("D_prox", mapToPicture(sparse, cv::COLORMAP_JET));
        save("D_hat_prox", mapToPicture(e.proximityDepth->denseProximity, cv::COLORMAP_JET));
        cv::Mat arrows = capture.f1.clone();
        for (std::size_t i = 0; i < e.proximityCorrespondences.size(); ++i) {
            const auto& c = e.proximityCorrespondences[i];
            const bool kept = e.proximityDepth->status[i] == FlowStatus::Kept;
            cv::arrowedLine(arrows, {cvRound(c.x1), cvRound(c.y1)}, {cvRound(c.x2), cvRound(c.y2)},
                            kept ? cv::Scalar(255, 255, 0) : cv::Scalar(0, 0, 255), 1, cv::LINE_AA,
                            0, 0.3);
        }
        save("flow_pass_a", arrows);
    }
    if (e.depth) {  // pass (b): the salient keypoints' own flows and AHC layers
        // flow arrows f1 -> f2 (Fig 5.9) and the depth layers after AHC (Fig 5.10)
        cv::Mat arrows = capture.f1.clone(), layers = capture.f1.clone();
        const int n = e.depth->clusterCount;
        for (std::size_t i = 0; i < e.correspondences.size(); ++i) {
            const auto& c = e.correspondences[i];
            const bool kept = e.depth->status[i] == FlowStatus::Kept;
            cv::arrowedLine(arrows, {cvRound(c.x1), cvRound(c.y1)}, {cvRound(c.x2), cvRound(c.y2)},
                            kept ? cv::Scalar(255, 255, 0) : cv::Scalar(0, 0, 255), 1, cv::LINE_AA,
                            0, 0.3);
            if (kept && n > 0) {
                const double t =
                    n > 1 ? static_cast<double>(e.depth->clusterLabels[i]) / (n - 1) : 1.0;
                cv::circle(layers, {cvRound(c.x1), cvRound(c.y1)}, 4, rampColour(t), cv::FILLED,
                           cv::LINE_AA);
            }
        }
        save("flow", arrows);
        save("depth_layers", layers);
    }
    // the final salient-SURF keypoints per channel (cross and scale circle, Fig 5.6)
    for (int c = 0; c < 3; ++c)
        save(std::string("keypoints_") + kChannels[c],
             drawChannelKeypoints(capture.f1, channelKeypointsOf(e.cell, static_cast<Channel>(c))));
    index["maps"] = maps;
    index["t_edge"] = e.rois.tEdgeSequence();
    nlohmann::ordered_json rois = nlohmann::ordered_json::array();
    for (const auto& r : e.rois.rois)
        rois.push_back({{"label", r.label},
                        {"box", {r.box.x, r.box.y, r.box.width, r.box.height}},
                        {"area", r.area}});
    index["rois"] = rois;
}

void runEncode(const EncodeOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const SceneCapture capture = loadSceneCapture(o.f1, o.f2, ImageLimits::from(parameters.image));
    EncodingOptions options;
    options.seed = o.seed;
    const SceneEncoding e = encodeScene(capture, parameters, options);
    if (!o.output.empty())
        writeSceneCell(o.output, e.cell);
    auto j = summary(e);
    j["f1"] = o.f1;
    if (!o.f2.empty())
        j["f2"] = o.f2;
    if (!o.output.empty())
        j["output"] = o.output;
    j["seed"] = o.seed;
    if (!o.dump.empty()) {
        nlohmann::ordered_json index = j;
        dumpIntermediates(e, capture, o.dump, index);
        index["parameters"] = nlohmann::ordered_json::parse(toJson(parameters));
        writeTextFile(
            std::filesystem::path(o.dump) / "index.json",
            index.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    }
    j["parameters"] = nlohmann::ordered_json::parse(toJson(parameters));
    if (o.json.given()) {
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace),
                 o.json.file, std::cout);
        if (o.json.toStdout())
            return;
    }
    std::cout << "Scene " << o.f1 << (o.f2.empty() ? " (single frame: no depth)" : " + " + o.f2)
              << "\n";
    for (int c = 0; c < 3; ++c) {
        const auto& k = e.keypointCounts[static_cast<std::size_t>(c)];
        std::cout << "  " << kChannels[c] << ": " << k[0] << " SURF keypoints in f1, " << k[1]
                  << " in ROIs, " << k[2] << " salient-SURF";
        const auto& f = e.flows[static_cast<std::size_t>(c)];
        if (capture.isPair())
            std::cout << "  (f1→f2: " << f.matches.matches.size() << " matches, "
                      << f.epipolar.inlierCount << " epipolar inliers)";
        std::cout << '\n';
    }
    std::cout << "  ROIs: " << e.rois.rois.size()
              << ", depth: " << (e.cell.hasDepth ? "yes" : "no");
    if (e.depth)
        std::cout << " (" << e.depth->kept.size() << " flows, " << e.depth->clusterCount
                  << " layers)";
    std::cout << "\n  Scene cell: " << e.cell.keypointCount() << " keypoints";
    if (!o.output.empty())
        std::cout << " -> " << o.output;
    std::cout << '\n';
    double total = 0;
    for (const auto& [stage, ms] : e.timingMs)
        total += ms;
    std::cout << "  time: " << static_cast<int>(total) << " ms (";
    bool first = true;
    for (const auto& [stage, ms] : e.timingMs) {
        std::cout << (first ? "" : ", ") << stage << ' ' << static_cast<int>(ms);
        first = false;
    }
    std::cout << ")\n";
    for (const auto& w : e.warnings)
        std::cout << "  warning: " << w << '\n';
}

void setupEncode(CLI::App& app) {
    auto o = std::make_shared<EncodeOptions>();
    auto* sub = app.add_subcommand(
        "encode",
        "Encode a scene (one frame, or a sideways pair f1 f2 with the camera moved right) into a "
        "Scene cell: saliency, D̂_prox, S_dm, ROIs, salient SURF in H, S, V with ordinal depth.");
    sub->add_option("f1", o->f1, "first frame")->required();
    sub->add_option("f2", o->f2, "second frame, camera moved sideways (optional)");
    sub->add_option("-o,--output", o->output, "write the Scene cell (.srsc)");
    sub->add_option("--params", o->params, "parameters JSON");
    sub->add_option("--seed", o->seed, "seed of the f1→f2 RANSAC (default 0)")
        ->check(seedValidator());
    sub->add_option("--dump", o->dump, "write every intermediate as PNG plus index.json into DIR");
    addJsonOption(sub, o->json, "the summary");
    sub->callback([o] { runEncode(*o); });
}

const bool registered = registerCommand("encode", setupEncode);

}  // namespace
}  // namespace srs::cli
