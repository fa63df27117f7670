// srs repeatability <manifest.json> [--json [out.json]] [--surf-threshold T] [--params p.json]:
// detector repeatability and matching score under known homographies
// (Mikolajczyk et al. 2005) for srs SURF and, in the same run, OpenCV's SIFT and AKAZE.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/repeatability.hpp"
#include "srs/features/surf.hpp"
#include "srs/file_system.hpp"
#include "srs/image/image_io.hpp"
#include "srs/stage_timer.hpp"

namespace srs::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct RepeatabilityOptions {
    std::string manifest;
    std::string json;
    bool jsonGiven = false;
    std::string params;
    double surfThreshold = -1;
};

struct PairEntry {
    fs::path image;
    fs::path homography;
};

struct Manifest {
    std::string name;
    fs::path reference;
    std::vector<PairEntry> images;
};

Manifest readManifest(const fs::path& file) {
    requireRegularFile(file, "a manifest");  // a FIFO would block the read forever
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw Error(ErrorKind::Io, file.string() + ": cannot open the manifest");
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    requireNoNulBytes(bytes, file.string());
    ordered_json j;
    try {
        j = ordered_json::parse(bytes);
    } catch (const std::exception& e) {
        throw Error(ErrorKind::Corrupt, file.string() + ": not valid JSON (" + e.what() + ")");
    }
    const fs::path dir = file.parent_path();
    const auto text = [&](const ordered_json& o, const char* key, const std::string& where) {
        if (!o.is_object() || !o.contains(key) || !o[key].is_string()) {
            throwBadInput(file.string() + ": " + where + " needs a string \"" + key + "\"");
        }
        return o[key].get<std::string>();
    };
    Manifest m;
    m.name = j.is_object() && j.contains("name") && j["name"].is_string()
                 ? j["name"].get<std::string>()
                 : file.parent_path().filename().string();
    m.reference = dir / text(j, "reference", "the manifest");
    if (!j.contains("images") || !j["images"].is_array() || j["images"].empty()) {
        throwBadInput(file.string() + ": \"images\" must be a non-empty array");
    }
    for (std::size_t i = 0; i < j["images"].size(); ++i) {
        const std::string where = "images[" + std::to_string(i) + "]";
        m.images.push_back({dir / text(j["images"][i], "file", where),
                            dir / text(j["images"][i], "homography", where)});
    }
    return m;
}

cv::Mat grey(const LoadedImage& image) {
    cv::Mat g;
    cv::cvtColor(image.bgr, g, cv::COLOR_BGR2GRAY);
    return g;
}

struct Detection {
    std::vector<ScaleRegion> regions;  ///< distinct regions
    std::vector<int> regionOf;         ///< per keypoint (descriptor row): its region
    cv::Mat descriptors;
    bool binary = false;
};

// SIFT gives one keypoint per dominant orientation at the same place and
// size: such keypoints are one region (one detection) with several descriptors.
void setRegions(Detection& d, const std::vector<ScaleRegion>& perKeypoint) {
    d.regions.clear();
    d.regionOf.clear();
    for (const ScaleRegion& r : perKeypoint) {
        const bool same = !d.regions.empty() && d.regions.back().x == r.x &&
                          d.regions.back().y == r.y && d.regions.back().radius == r.radius;
        if (!same) {
            d.regions.push_back(r);
        }
        d.regionOf.push_back(static_cast<int>(d.regions.size()) - 1);
    }
}

// Regions are circles of radius 3σ: σ = s for SURF (s = 1.2 L / 9), σ =
// KeyPoint::size / 2 for OpenCV's SIFT and AKAZE.
std::vector<ScaleRegion> keypointRegions(const std::vector<cv::KeyPoint>& keypoints) {
    std::vector<ScaleRegion> regions;
    for (const cv::KeyPoint& k : keypoints) {
        regions.push_back({k.pt.x, k.pt.y, 3.0 * k.size / 2.0});
    }
    return regions;
}

Detection detect(const std::string& detector, const cv::Mat& image, const FeatureParameters& p) {
    Detection d;
    if (detector == "surf") {
        const SurfResult r = detectAndDescribe(image, p);
        std::vector<ScaleRegion> regions;
        for (const SurfKeypoint& k : r.keypoints) {
            regions.push_back({k.x, k.y, 3.0 * k.scale});
        }
        setRegions(d, regions);
        d.descriptors = r.descriptors;
        return d;
    }
    std::vector<cv::KeyPoint> keypoints;
    if (detector == "sift") {
        cv::SIFT::create()->detectAndCompute(image, cv::noArray(), keypoints, d.descriptors);
        d.descriptors.convertTo(d.descriptors, CV_32F);
        for (int i = 0; i < d.descriptors.rows; ++i) {
            const double n = cv::norm(d.descriptors.row(i));
            if (n > 0) {
                d.descriptors.row(i) /= n;
            }
        }
    } else {
        cv::AKAZE::create()->detectAndCompute(image, cv::noArray(), keypoints, d.descriptors);
        d.binary = true;
    }
    setRegions(d, keypointRegions(keypoints));
    return d;
}

// SURF and SIFT: the thesis matcher (unit descriptors, θ ratio). AKAZE's
// binary descriptors: mutual nearest Hamming neighbours with the same ratio
// on distances (OpenCV's brute-force matcher).
std::vector<std::pair<int, int>> matchKeypoints(const Detection& a, const Detection& b,
                                                double dRatio) {
    std::vector<std::pair<int, int>> pairs;
    if (a.descriptors.empty() || b.descriptors.empty()) {
        return pairs;
    }
    if (!a.binary) {
        for (const DescriptorMatch& m :
             matchDescriptors(a.descriptors, b.descriptors, dRatio).matches) {
            pairs.emplace_back(m.index1, m.index2);
        }
        return pairs;
    }
    cv::BFMatcher matcher(cv::NORM_HAMMING);
    std::vector<std::vector<cv::DMatch>> forward;
    std::vector<cv::DMatch> backward;
    matcher.knnMatch(a.descriptors, b.descriptors, forward, 2);
    matcher.match(b.descriptors, a.descriptors, backward);
    for (const auto& candidates : forward) {
        if (candidates.size() < 2) {
            continue;
        }
        const cv::DMatch& best = candidates[0];
        if (backward[best.trainIdx].trainIdx == best.queryIdx &&
            best.distance < dRatio * candidates[1].distance) {
            pairs.emplace_back(best.queryIdx, best.trainIdx);
        }
    }
    return pairs;
}

// Matches between regions: keypoint matches mapped to their regions, each
// region pair counted once.
std::vector<std::pair<int, int>> match(const Detection& a, const Detection& b, double dRatio) {
    std::vector<std::pair<int, int>> pairs;
    for (const auto& [i, j] : matchKeypoints(a, b, dRatio)) {
        pairs.emplace_back(a.regionOf[i], b.regionOf[j]);
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
}

void runRepeatability(const RepeatabilityOptions& o) {
    Parameters parameters = parametersFromOption(o.params);
    if (o.surfThreshold >= 0)
        parameters.features.surfHessianThreshold = o.surfThreshold;
    const Manifest manifest = readManifest(o.manifest);
    const LoadedImage reference =
        readImage(manifest.reference, ImageLimits::from(parameters.image));
    const cv::Mat referenceGrey = grey(reference);
    const std::vector<std::string> detectors{"surf", "sift", "akaze"};
    ordered_json results = ordered_json::object();
    ordered_json timing = ordered_json::object();
    ProgressLine progress("repeatability " + manifest.name,
                          detectors.size() * manifest.images.size());
    std::size_t done = 0;
    std::ostream& report = (o.jsonGiven && o.json.empty()) ? std::cerr : std::cout;
    std::vector<std::string> lines;
    for (const std::string& detector : detectors) {
        double milliseconds = 0;
        auto start = std::chrono::steady_clock::now();
        const Detection ref = detect(detector, referenceGrey, parameters.features);
        milliseconds += millisecondsSince(start);
        ordered_json list = ordered_json::array();
        for (const PairEntry& entry : manifest.images) {
            const LoadedImage image = readImage(entry.image, ImageLimits::from(parameters.image));
            const cv::Mat imageGrey = grey(image);
            const cv::Matx33d h = readHomography(entry.homography);
            start = std::chrono::steady_clock::now();
            const Detection other = detect(detector, imageGrey, parameters.features);
            milliseconds += millisecondsSince(start);
            const RepeatabilityScore s =
                scoreRepeatability(ref.regions, other.regions, h, referenceGrey.size(),
                                   imageGrey.size(), match(ref, other, parameters.features.dRatio));
            list.push_back({{"image", entry.image.filename().string()},
                            {"repeatability", s.repeatability},
                            {"matching_score", s.matchingScore},
                            {"keypoints", other.regions.size()},
                            {"keypoints_reference", ref.regions.size()},
                            {"common_reference", s.keypoints1},
                            {"common_image", s.keypoints2},
                            {"correspondences", s.correspondences},
                            {"matches", s.matches},
                            {"correct_matches", s.correctMatches}});
            char line[256];
            std::snprintf(line, sizeof line, "  %-6s %-10s %6zu %6zu   %6.1f %%   %6.1f %%",
                          detector.c_str(), entry.image.filename().string().c_str(),
                          ref.regions.size(), other.regions.size(), 100 * s.repeatability,
                          100 * s.matchingScore);
            lines.emplace_back(line);
            progress.update(++done);
        }
        results[detector] = list;
        timing[detector] = milliseconds;
    }
    report << "\n"
           << manifest.name << ": reference " << manifest.reference.filename().string()
           << "\n  detector image       kp ref  kp img   repeat.   match score\n";
    for (const std::string& line : lines)
        report << line << '\n';
    report << "  detect+describe time over the " << manifest.images.size() + 1
           << " images (ms): surf " << timing["surf"].get<double>() << ", sift "
           << timing["sift"].get<double>() << ", akaze " << timing["akaze"].get<double>() << '\n';
    if (o.jsonGiven) {
        ordered_json j;
        j["manifest"] = o.manifest;
        j["name"] = manifest.name;
        j["criterion"] =
            "circles of radius 3 sigma (SURF s; SIFT/AKAZE KeyPoint::size/2) mapped by the "
            "homography's local scale, normalised to radius 30 px; overlap error < 0.4; "
            "one-to-one greedy assignment; ratio to min(keypoints in the common part)";
        j["detectors"] = results;
        j["timing_ms"] = timing;
        j["parameters"] = ordered_json::parse(toJson(parameters));
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace), o.json,
                 report);
    }
}

void setupRepeatability(CLI::App& app) {
    auto options = std::make_shared<RepeatabilityOptions>();
    auto* sub = app.add_subcommand(
        "repeatability",
        "Repeatability and matching score of srs SURF, OpenCV SIFT and AKAZE on a "
        "repeatability manifest (reference image, images with homographies; e.g. "
        "../shared/data/repeatability/graf/manifest.json). Criterion: Mikolajczyk et al. 2005 "
        "overlap error < 40% on circular regions (see docs/features.md).");
    sub->add_option("manifest", options->manifest, "manifest.json")->required();
    auto* json =
        sub->add_option("--json", options->json, "write JSON to this file (no file: to stdout)")
            ->expected(0, 1);
    sub->add_option("--surf-threshold", options->surfThreshold,
                    "override features.surf_hessian_threshold for this run")
        ->check(CLI::Validator(
            [](std::string& text) {
                try {
                    const double v = std::stod(text);
                    if (std::isfinite(v) && v >= 0.0 && v <= 1e12)
                        return std::string();
                } catch (const std::exception&) {
                }
                return "--surf-threshold must be a number in [0, 1e12], not \"" + text + "\"";
            },
            "NUMBER in [0, 1e12]"));
    sub->add_option("--params", options->params, "parameters JSON (see `srs params`)");
    sub->callback([options, json] {
        options->jsonGiven = json->count() > 0;
        runRepeatability(*options);
    });
}

const bool registered = registerCommand("repeatability", setupRepeatability);

}  // namespace

}  // namespace srs::cli
