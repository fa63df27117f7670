// srs saliency <image> [--proximity p.png] [--params p.json] --out DIR:
// every map of the modified Itti saliency model and the salient ROIs (thesis chapter 4).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/file_system.hpp"
#include "srs/image/image_io.hpp"
#include "srs/saliency/saliency_map.hpp"
#include "srs/saliency/salient_rois.hpp"

namespace srs::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct SaliencyOptions {
    std::string image;
    std::string proximity;
    std::string params;
    std::string out;
    int pngWidth = 0;  ///< 0: every map at its own size; else PNGs narrower than this are kept
};

/// A map as an 8-bit picture: scaled by its maximum to 0..255 (a zero map stays black); a map
/// with negative values (RG, BY) is shown signed, 0 as mid-grey.
cv::Mat toPicture(const cv::Mat& map) {
    cv::Mat f;
    map.convertTo(f, CV_32F);
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(f, &lo, &hi);
    cv::Mat out;
    if (lo < 0.0) {
        const double m = std::max(-lo, hi);
        f.convertTo(out, CV_8U, 127.5 / m, 127.5);
    } else {
        f.convertTo(out, CV_8U, hi > 0.0 ? 255.0 / hi : 0.0);
    }
    return out;
}

/// Distinct colours for labels 1..N (golden-angle hues), black background.
cv::Mat falseColour(const cv::Mat& labels) {
    cv::Mat out = cv::Mat::zeros(labels.size(), CV_8UC3);
    for (int y = 0; y < labels.rows; ++y) {
        const unsigned short* l = labels.ptr<unsigned short>(y);
        cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < labels.cols; ++x) {
            if (l[x] == 0)
                continue;
            const int hue = static_cast<int>((l[x] * 137.508)) % 180;
            cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 220, 255)), bgr;
            cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
            o[x] = bgr.at<cv::Vec3b>(0, 0);
        }
    }
    return out;
}

/// One picture for people: the frame, the five conspicuity maps, S_m, S_dm and the ROIs,
/// each 256x192 with its name, in a 3x3 grid.
cv::Mat overviewSheet(const SaliencyResult& s, const cv::Mat& roisOverlay) {
    const cv::Size cell(256, 192);
    std::vector<std::pair<std::string, cv::Mat>> tiles;
    tiles.emplace_back("frame", s.workingBgr);
    for (const auto& f : s.features) {
        tiles.emplace_back("C^" + f.key + " H=" + cv::format("%.2f", f.entropy),
                           toPicture(f.conspicuity));
    }
    tiles.emplace_back("S_m", toPicture(s.saliency));
    tiles.emplace_back("S_dm", toPicture(s.depthWeighted));
    tiles.emplace_back("ROIs", roisOverlay);
    cv::Mat sheet(cell.height * 3, cell.width * 3, CV_8UC3, cv::Scalar(0, 0, 0));
    for (size_t i = 0; i < tiles.size() && i < 9; ++i) {
        cv::Mat tile;
        cv::resize(tiles[i].second, tile, cell, 0, 0,
                   tiles[i].second.cols < cell.width ? cv::INTER_NEAREST : cv::INTER_AREA);
        if (tile.channels() == 1)
            cv::cvtColor(tile, tile, cv::COLOR_GRAY2BGR);
        cv::putText(tile, tiles[i].first, cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                    cv::Scalar(0, 255, 255), 1);
        tile.copyTo(
            sheet(cv::Rect(static_cast<int>(i % 3) * cell.width,
                           static_cast<int>(i / 3) * cell.height, cell.width, cell.height)));
    }
    return sheet;
}

class MapWriter {
  public:
    MapWriter(fs::path dir, int maxWidth) : dir_(std::move(dir)), maxWidth_(maxWidth) {}
    void write(const std::string& key, const cv::Mat& picture) {
        const std::string file = key + ".png";
        if (maxWidth_ > 0 && picture.cols > maxWidth_ && key != "overview") {
            // Thumbnails for documents: labels and binary steps keep their values.
            const bool keepValues = picture.depth() == CV_16U || key.rfind("roi_", 0) == 0 ||
                                    key.rfind("L_m", 0) == 0 || key == "C_edge_canny" ||
                                    key.rfind("skyline_sky", 0) == 0 ||
                                    key.rfind("skyline_texture", 0) == 0;
            cv::Mat small;
            cv::resize(picture, small,
                       cv::Size(maxWidth_, std::max(1, picture.rows * maxWidth_ / picture.cols)), 0,
                       0, keepValues ? cv::INTER_NEAREST : cv::INTER_AREA);
            writeImage(dir_ / file, small);
        } else {
            writeImage(dir_ / file, picture);
        }
        maps_[key] = file;
    }
    void map(const std::string& key, const cv::Mat& m) { write(key, toPicture(m)); }
    [[nodiscard]] const ordered_json& maps() const { return maps_; }

  private:
    fs::path dir_;
    int maxWidth_ = 0;
    ordered_json maps_ = ordered_json::object();
};

cv::Mat readProximity(const std::string& file) {
    requireRegularFile(file, "a proximity map");
    cv::Mat m = cv::imread(file, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
    if (m.empty())
        throw Error(ErrorKind::Corrupt, file + ": not a decodable image");
    return m;
}

/// C_f^j and their sub-channels, the pyramids, P_diff and C^j, S_m, D̂_prox, S_dm and the
/// skyline's steps, as PNGs.
void writeSaliencyMaps(MapWriter& w, const SaliencyResult& s) {
    // Composite features C_f^j (working size) and their sub-channels.
    for (const auto& f : s.features)
        w.map("C_" + f.key, f.composite);
    w.map("C_col_RG", cv::abs(s.colour.redGreen));
    w.map("C_col_BY", cv::abs(s.colour.blueYellow));
    for (size_t i = 0; i < s.orientation.responses.size(); ++i) {
        w.map("C_ort_" + std::to_string(OrientationFeature::kDegrees[i]),
              s.orientation.responses[i]);
    }
    w.write("C_edge_canny", s.edges.canny);
    // Pyramids P_k per channel, difference maps, conspicuity maps.
    for (const auto& f : s.features) {
        for (const auto& ch : f.channels) {
            for (size_t k = 0; k < ch.pyramid.size(); ++k) {
                w.map("P_" + ch.name + "_" + std::to_string(k + 1), ch.pyramid[k]);
            }
        }
        for (const auto& d : f.differences) {
            w.map("D_" + f.key + "_" + std::to_string(d.centre) + "_" + std::to_string(d.surround),
                  d.map);
        }
        w.map("conspicuity_" + f.key, f.conspicuity);
    }
    w.map("weighted_sum", s.weightedSum);
    w.map("S_m", s.saliencyFrame);
    if (!s.proximity.empty())
        w.map("D_prox", s.proximity);
    w.map("S_dm", s.depthWeightedFrame);
    // Skyline steps and an overlay.
    if (!s.skyline.textureMask.empty())
        w.write("skyline_texture", s.skyline.textureMask);
    if (!s.skyline.skyMask.empty())
        w.write("skyline_sky", s.skyline.skyMask);
    {
        cv::Mat overlay = s.workingBgr.clone();
        const auto& line = s.skyline.polyline;
        for (size_t i = 0; i + 1 < line.size(); ++i) {
            if (line[i + 1].x == line[i].x + 1) {
                cv::line(overlay, line[i], line[i + 1], cv::Scalar(0, 0, 255), 2);
            }
        }
        w.write("skyline_overlay", overlay);
    }
}

/// The ROI steps (each pass's edges, dilation and fill), L_m and an overlay on the frame.
void writeRoiMaps(MapWriter& w, const RoiResult& rois, const cv::Mat& frame,
                  const SaliencyResult& s) {
    // ROI extraction steps.
    w.write("roi_input", rois.input);
    for (size_t k = 0; k < rois.iterations.size(); ++k) {
        const auto& it = rois.iterations[k];
        const std::string prefix = "roi_" + std::to_string(k + 1) + "_";
        w.write(prefix + "edges", it.edges);
        w.write(prefix + "dilated", it.dilated);
        w.write(prefix + "filled", it.filled);
    }
    w.write("roi_selected", rois.selected);
    w.write("roi_filled_frame", rois.filledFrame);
    w.write("roi_perimeters", rois.perimeters);
    w.write("L_m", rois.labels);  // 16-bit label values, 0 = background
    w.write("L_m_colour", falseColour(rois.labels));
    {
        cv::Mat overlay = frame.clone();
        overlay.setTo(cv::Scalar(0, 255, 255), rois.perimeters);
        for (const auto& roi : rois.rois) {
            cv::putText(overlay, std::to_string(roi.label), roi.box.tl() + cv::Point(3, 15),
                        cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1);
        }
        w.write("rois_overlay", overlay);
        w.write("overview", overviewSheet(s, overlay));
    }
}

/// index.json: the maps written, the entropy weights, the skyline, the ROIs and t_edge,
/// the sizes, the timing and the parameters.
ordered_json saliencyIndexJson(const SaliencyOptions& o, const SaliencyResult& s,
                               const RoiResult& rois, const MapWriter& w,
                               const Parameters& parameters,
                               std::chrono::steady_clock::duration saliencyTime,
                               std::chrono::steady_clock::duration roiTime) {
    ordered_json j;
    j["image"] = o.image;
    if (!o.proximity.empty())
        j["proximity"] = o.proximity;
    j["maps"] = w.maps();
    ordered_json weights = ordered_json::object();
    for (const auto& f : s.features)
        weights[f.key] = f.entropy;
    j["entropy_weights"] = weights;
    const double sx = static_cast<double>(s.frameSize.width) / s.workingSize.width;
    const double sy = static_cast<double>(s.frameSize.height) / s.workingSize.height;
    if (s.skyline.found) {
        ordered_json line = ordered_json::array();
        for (const auto& q : s.skyline.polyline) {
            line.push_back({static_cast<int>(std::lround((q.x + 0.5) * sx - 0.5)),
                            static_cast<int>(std::lround((q.y + 0.5) * sy - 0.5))});
        }
        j["skyline"] = line;
    } else {
        j["skyline"] = nullptr;
        j["skyline_reason"] = s.skyline.reason;
    }
    ordered_json roiList = ordered_json::array();
    for (const auto& r : rois.rois) {
        roiList.push_back({{"label", r.label},
                           {"box", {r.box.x, r.box.y, r.box.width, r.box.height}},
                           {"area", r.area},
                           {"mean_saliency", r.meanSaliency}});
    }
    j["rois"] = roiList;
    j["t_edge"] = rois.tEdgeSequence();
    ordered_json counts = ordered_json::array();
    for (const auto& it : rois.iterations)
        counts.push_back(it.count);
    j["roi_counts"] = counts;
    j["roi_converged"] = rois.converged;
    j["size"] = {s.frameSize.width, s.frameSize.height};
    j["working_size"] = {s.workingSize.width, s.workingSize.height};
    j["map_size"] = {s.mapSize.width, s.mapSize.height};
    ordered_json timing = ordered_json::object();
    for (const auto& [stage, ms] : s.timingMs)
        timing[stage] = ms;
    timing["saliency_total"] = std::chrono::duration<double, std::milli>(saliencyTime).count();
    timing["rois"] = std::chrono::duration<double, std::milli>(roiTime).count();
    j["timing_ms"] = timing;
    j["parameters"] = ordered_json::parse(toJson(parameters));
    return j;
}

void runSaliency(const SaliencyOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const SaliencyParameters& p = parameters.saliency;
    const LoadedImage image = readImage(o.image, ImageLimits::from(parameters.image));
    const cv::Mat proximity = o.proximity.empty() ? cv::Mat() : readProximity(o.proximity);
    if (!proximity.empty() && proximity.size() != image.bgr.size()) {
        std::cerr << "srs saliency: note: proximity map " << proximity.cols << "x" << proximity.rows
                  << " is resized to the working size\n";
    }
    const fs::path dir(o.out);
    makeOutputFolder(dir);

    const auto t0 = std::chrono::steady_clock::now();
    const SaliencyResult s = computeSaliency(image.bgr, p, proximity);
    const auto t1 = std::chrono::steady_clock::now();
    const RoiResult rois = extractSalientRois(s.depthWeighted, s.frameSize, p);
    const auto t2 = std::chrono::steady_clock::now();
    std::cerr << "srs saliency: maps computed, writing " << dir.string() << '\n';

    MapWriter w(dir, o.pngWidth);
    writeSaliencyMaps(w, s);
    writeRoiMaps(w, rois, image.bgr, s);
    const ordered_json j = saliencyIndexJson(o, s, rois, w, parameters, t1 - t0, t2 - t1);
    writeTextFile(dir / "index.json",
                  j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    std::cout << "saliency: " << rois.rois.size() << " ROIs, skyline "
              << (s.skyline.found ? "found" : "none") << ", " << w.maps().size() << " maps in "
              << dir.string() << '\n';
}

void setupSaliency(CLI::App& app) {
    auto options = std::make_shared<SaliencyOptions>();
    auto* sub = app.add_subcommand(
        "saliency",
        "Modified Itti saliency map with long edges and skyline, depth weighting and salient "
        "ROIs (thesis chapter 4). Writes a PNG of every composite feature C_*, pyramid level "
        "P_<channel>_<k>, difference map D_<feature>_<c>_<s>, conspicuity map "
        "conspicuity_<feature>, S_m, D_prox, S_dm (S_m, S_dm, L_m at the frame's resolution), "
        "every ROI step and L_m (16-bit labels) with L_m_colour, plus DIR/index.json.");
    sub->add_option("image", options->image, "input frame")->required();
    sub->add_option("--proximity", options->proximity,
                    "dense ordinal proximity map D̂_prox (one channel, larger = nearer)");
    sub->add_option("--params", options->params, "parameters JSON (see `srs params`)");
    sub->add_option("--out", options->out, "output folder")->required();
    sub->add_option("--png-width", options->pngWidth,
                    "shrink every PNG wider than this (thumbnails for documents; index.json "
                    "keeps frame coordinates); 0 = full size")
        ->check(seedValidator());
    sub->callback([options] { runSaliency(*options); });
}

const bool registered = registerCommand("saliency", setupSaliency);

}  // namespace

}  // namespace srs::cli
