#include "srs/variant.hpp"

#include "srs/error.hpp"

namespace srs {

bool Variant::changesEncoding() const {
    return channels != ChannelMask{true, true, true} || !useRoi || !useDepthWeight;
}

std::string Variant::encodingKey() const {
    if (!useRoi)
        return "no_roi";
    if (!useDepthWeight)
        return "no_depth_weight";
    return "srs";  // channel masks select among the channels of the full encoding
}

// The values were chosen on the four dev sets together (docs/real_photos.md, "Sweep").
std::string_view workingResolutionOverlay() {
    return R"({"features": {"working_long_side": 640}})";
}
std::string_view keypointBudgetOverlay() {
    // and at most 1000 whole-frame keypoints per channel: a fifth less encoding time at
    // 640 px, the same P_overall on the dev sets (docs/real_photos.md)
    return R"({"features": {"keypoint_budget_min": 60, "keypoint_budget_max": 150,)"
           R"( "surf_max_keypoints": 1000, "ransac_min_points": 12, "ransac_points_per_trial": 8}})";
}
std::string_view similarityVoteOverlay() {
    // the vote leaves fewer, surer matches: RANSAC from 8 of them (features.ransac_min_points)
    return R"({"features": {"consistency_angle_bin": 30, "consistency_scale_bin": 1,)"
           R"( "ransac_min_points": 8, "ransac_points_per_trial": 8}})";
}
std::string_view calibratedDecisionOverlay() {
    return R"({"decision": {"calibrated": true, "calibration_false_accept_rate": 0.01,)"
           R"( "calibration_synthetic_views": 2}})";
}

std::string realPhotoProfileJson() {
    return R"({
  "features": {
    "working_long_side": 640,
    "keypoint_budget_min": 60,
    "keypoint_budget_max": 150,
    "surf_max_keypoints": 1000,
    "consistency_angle_bin": 30,
    "consistency_scale_bin": 1,
    "ransac_min_points": 8,
    "ransac_points_per_trial": 8
  },
  "decision": {
    "calibrated": true,
    "calibration_false_accept_rate": 0.01,
    "calibration_synthetic_views": 2
  }
}
)";
}

const std::vector<std::string>& allVariantNames() {
    static const std::vector<std::string> names = {
        "srs",   "simp10", "simp5",  "dis_x",  "dis_y",   "dis_z",
        "en_x",  "en_y",   "en_z",   "dis_gs", "dis_sat", "dis_hue",
        "en_gs", "en_sat", "en_hue", "bow",    "no_roi",  "no_depth_weight"};
    return names;
}

const std::vector<std::string>& realPhotoVariantNames() {
    static const std::vector<std::string> names = {"srs_cal", "srs_wr", "srs_kb", "srs_sv",
                                                   "srs_dc"};
    return names;
}

Variant variantFromName(std::string_view name) {
    Variant v;
    v.name = std::string(name);
    // Thesis short forms: gs = V (value, greyscale), sat = S, hue = H.
    auto channelIndex = [](std::string_view c) { return c == "hue" ? 0 : c == "sat" ? 1 : 2; };
    auto dimIndex = [](char c) { return c == 'x' ? 0 : c == 'y' ? 1 : 2; };
    if (name == "srs")
        return v;
    if (name == "srs_wr") {
        v.parametersOverlay = workingResolutionOverlay();
        return v;
    }
    if (name == "srs_kb") {
        v.parametersOverlay = keypointBudgetOverlay();
        return v;
    }
    if (name == "srs_sv") {
        v.parametersOverlay = similarityVoteOverlay();
        return v;
    }
    if (name == "srs_dc") {
        v.parametersOverlay = calibratedDecisionOverlay();
        return v;
    }
    if (name == "srs_cal") {
        v.parametersOverlay = realPhotoProfileJson();
        return v;
    }
    if (name == "simp10" || name == "simp5") {
        v.rule = DecisionRule::Simple;
        v.simplePercent = name == "simp10" ? 10.0 : 5.0;
        return v;
    }
    if (name == "bow") {
        v.rule = DecisionRule::BagOfWords;
        return v;
    }
    if (name == "no_roi") {
        v.useRoi = false;
        return v;
    }
    if (name == "no_depth_weight") {
        v.useDepthWeight = false;
        return v;
    }
    if ((name == "dis_x" || name == "dis_y" || name == "dis_z")) {
        v.dimensions[dimIndex(name[4])] = false;
        return v;
    }
    if ((name == "en_x" || name == "en_y" || name == "en_z")) {
        v.dimensions = {false, false, false};
        v.dimensions[dimIndex(name[3])] = true;
        return v;
    }
    if (name == "dis_gs" || name == "dis_sat" || name == "dis_hue") {
        v.channels[channelIndex(name.substr(4))] = false;
        return v;
    }
    if (name == "en_gs" || name == "en_sat" || name == "en_hue") {
        v.channels = {false, false, false};
        v.channels[channelIndex(name.substr(3))] = true;
        return v;
    }
    std::string known;
    for (const auto& n : allVariantNames())
        known += (known.empty() ? "" : " ") + n;
    for (const auto& n : realPhotoVariantNames())
        known += " " + n;
    throwBadInput("unknown variant \"" + std::string(name) + "\"; variants: " + known);
}

std::vector<Variant> variantsFromList(std::string_view list) {
    std::vector<Variant> out;
    if (list == "all") {
        for (const auto& n : allVariantNames())
            out.push_back(variantFromName(n));
        return out;
    }
    std::size_t start = 0;
    while (start <= list.size()) {
        const auto comma = list.find(',', start);
        const auto item =
            list.substr(start, comma == std::string_view::npos ? list.npos : comma - start);
        if (item.empty())
            throwBadInput("empty variant name in list \"" + std::string(list) + "\"");
        out.push_back(variantFromName(item));
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
    }
    return out;
}

std::string_view dimensionName(Dimension d) {
    switch (d) {
        case Dimension::X:
            return "x";
        case Dimension::Y:
            return "y";
        case Dimension::Z:
            return "z";
    }
    return "?";
}

std::string_view channelName(Channel c) {
    switch (c) {
        case Channel::H:
            return "H";
        case Channel::S:
            return "S";
        case Channel::V:
            return "V";
    }
    return "?";
}

}  // namespace srs
