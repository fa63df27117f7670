// srs features <image> [--channel H|S|V|all] [--mask m.png] [--json [out.json]]
// [--draw out.png] [--params p.json]: SURF keypoints per HSV channel (thesis sec 5.1).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/features/channel_keypoints.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/file_system.hpp"
#include "srs/image/image_io.hpp"

namespace srs::cli {

namespace {

using nlohmann::ordered_json;

struct FeaturesOptions {
    std::string image;
    std::string channel = "all";
    std::string mask;
    std::string json;
    bool jsonGiven = false;
    std::string draw;
    std::string params;
};

cv::Mat readMask(const std::string& file, cv::Size size) {
    requireRegularFile(file, "a mask image");
    const cv::Mat mask = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) {
        throw Error(ErrorKind::Io, file + ": cannot read the mask image");
    }
    if (mask.size() != size) {
        throwBadInput(file + ": the mask is " + std::to_string(mask.cols) + "x" +
                      std::to_string(mask.rows) + " but the frame is " +
                      std::to_string(size.width) + "x" + std::to_string(size.height));
    }
    return mask;
}

ordered_json keypointsJson(const SurfResult& r) {
    ordered_json list = ordered_json::array();
    for (std::size_t i = 0; i < r.keypoints.size(); ++i) {
        const SurfKeypoint& k = r.keypoints[i];
        const float* d = r.descriptors.ptr<float>(static_cast<int>(i));
        list.push_back({{"x", k.x},
                        {"y", k.y},
                        {"scale", k.scale},
                        {"response", k.response},
                        {"orientation", k.orientation},
                        {"laplacian", k.laplacian},
                        {"octave", k.octave},
                        {"layer", k.layer},
                        {"descriptor", std::vector<float>(d, d + kSurfDescriptorSize)}});
    }
    return list;
}

void runFeatures(const FeaturesOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const ChannelMask channels = channelsFromName(o.channel);
    const LoadedImage image = readImage(o.image, ImageLimits::from(parameters.image));
    const cv::Mat mask = o.mask.empty() ? cv::Mat() : readMask(o.mask, image.bgr.size());
    const ChannelKeypoints keypoints =
        detectChannelKeypoints(image.bgr, image.greyscale, parameters.features, mask, channels);

    std::ostream& report = (o.jsonGiven && o.json.empty()) ? std::cerr : std::cout;
    report << o.image << ": " << image.bgr.cols << "x" << image.bgr.rows
           << (keypoints.greyscale ? " (greyscale: V only, H and S empty)" : "") << '\n';
    ordered_json channelsJson = ordered_json::object();
    for (const Channel c : {Channel::H, Channel::S, Channel::V}) {
        const int index = static_cast<int>(c);
        const SurfResult& r = keypoints[c];
        const std::string name(channelName(c));
        if (keypoints.computed[index]) {
            report << "  " << name << ": " << r.keypoints.size() << " keypoints  (detect "
                   << r.detectMilliseconds << " ms, describe " << r.describeMilliseconds << " ms, "
                   << r.threadsUsed << " threads)\n";
        } else {
            report << "  " << name << ": not computed"
                   << (keypoints.greyscale && channels[index] ? " (greyscale frame)" : "") << '\n';
        }
        channelsJson[name] = {{"computed", keypoints.computed[index]},
                              {"count", r.keypoints.size()},
                              {"candidates", r.candidates},
                              {"rejected_by_interpolation", r.rejectedByInterpolation},
                              {"rejected_by_mask", r.rejectedByMask},
                              {"dropped_by_cap", r.droppedByCap},
                              {"detect_ms", r.detectMilliseconds},
                              {"describe_ms", r.describeMilliseconds},
                              {"threads", r.threadsUsed},
                              {"keypoints", keypointsJson(r)}};
    }
    if (!o.draw.empty()) {
        writeImage(o.draw, drawChannelKeypoints(image.bgr, keypoints));
        report << "drawing: " << o.draw << '\n';
    }
    if (o.jsonGiven) {
        ordered_json j;
        j["image"] = o.image;
        j["width"] = image.bgr.cols;
        j["height"] = image.bgr.rows;
        j["greyscale"] = keypoints.greyscale;
        j["mask"] = o.mask;
        j["channels"] = channelsJson;
        j["parameters"] = ordered_json::parse(toJson(parameters));
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace), o.json,
                 report);
    }
}

void setupFeatures(CLI::App& app) {
    auto options = std::make_shared<FeaturesOptions>();
    auto* sub = app.add_subcommand(
        "features",
        "SURF keypoints (Bay et al. 2008, implemented in srs) per HSV channel (thesis sec "
        "5.1): counts and times per channel; --json lists every keypoint with its 64-D "
        "descriptor; --draw marks each with a cross and a scale circle (thesis Fig 5.6; H "
        "magenta, S yellow, V green). A greyscale frame gives V only.");
    sub->add_option("image", options->image, "input frame")->required();
    sub->add_option("--channel", options->channel, "H, S, V or all (default all)");
    sub->add_option("--mask", options->mask,
                    "8-bit mask of the frame's size: keypoints only where non-zero (L_m)");
    auto* json =
        sub->add_option("--json", options->json, "write JSON to this file (no file: to stdout)")
            ->expected(0, 1);
    sub->add_option("--draw", options->draw, "write the keypoint drawing here (PNG, JPG)");
    sub->add_option("--params", options->params, "parameters JSON (see `srs params`)");
    sub->callback([options, json] {
        options->jsonGiven = json->count() > 0;
        runFeatures(*options);
    });
}

const bool registered = registerCommand("features", setupFeatures);

}  // namespace

}  // namespace srs::cli
