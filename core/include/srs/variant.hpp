#pragma once
// The SRS and its comparative variants (thesis sec 7.3) plus the project's
// ablations. A variant says which spatial dimensions enter the rank
// correlations, which colour channels are encoded and matched, how the
// decision is taken, and which encoding stages run.
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace srs {

enum class Dimension { X = 0, Y = 1, Z = 2 };
enum class Channel { H = 0, S = 1, V = 2 };

using DimensionMask = std::array<bool, 3>;  ///< x, y, z (z: d_prox)
using ChannelMask = std::array<bool, 3>;    ///< H, S, V

enum class DecisionRule {
    Srs,         ///< adaptive threshold D_t (sec 6.2)
    Simple,      ///< SimpSRS@p: accept iff N%cand > p (sec 7.3)
    BagOfWords,  ///< the tf-idf peer (evaluation only)
};

struct Variant {
    std::string name = "srs";
    DecisionRule rule = DecisionRule::Srs;
    double simplePercent = 0.0;                  ///< p of SimpSRS@p
    DimensionMask dimensions{true, true, true};  ///< DIS_1spatial_i / EN_1spatial_i
    ChannelMask channels{true, true, true};      ///< DIS_1col_j / EN_1col_j (act at encoding)
    bool useRoi = true;                          ///< no_roi: keypoints over the whole frame
    bool useDepthWeight = true;                  ///< no_depth_weight: S_dm = S_m
    /// Beyond the thesis: a partial parameters JSON laid over the run's parameters for
    /// this variant (srs_cal and its ablations srs_wr, srs_kb, srs_sv, srs_dc;
    /// docs/real_photos.md).
    std::string parametersOverlay;

    /// True when the variant changes the encoding (channels, ROIs, depth weighting).
    [[nodiscard]] bool changesEncoding() const;
    /// "srs", "no_roi", ...: the name of the encoding this variant needs.
    [[nodiscard]] std::string encodingKey() const;
};

/// The parts of the real-photo pipeline (docs/real_photos.md), each a partial
/// parameters JSON: the working resolution, the keypoint budget (with RANSAC's
/// minimum relative to it), the similarity vote before RANSAC (with RANSAC's minimum
/// for it), the database-calibrated decision; resources/params/real_photos.json is all
/// four, with the vote's RANSAC minimum.
[[nodiscard]] std::string_view workingResolutionOverlay();
[[nodiscard]] std::string_view keypointBudgetOverlay();
[[nodiscard]] std::string_view similarityVoteOverlay();
[[nodiscard]] std::string_view calibratedDecisionOverlay();
/// All four parts in one JSON object (the content of resources/params/real_photos.json).
[[nodiscard]] std::string realPhotoProfileJson();

/// Names: srs simp10 simp5 dis_x dis_y dis_z en_x en_y en_z dis_gs dis_sat dis_hue
/// en_gs en_sat en_hue bow no_roi no_depth_weight, and beyond the thesis srs_cal (the
/// real-photo pipeline) with its one-part ablations srs_wr (working resolution), srs_kb
/// (keypoint budget), srs_sv (similarity vote), srs_dc (calibrated decision).
/// Throws Error(BadInput) otherwise.
[[nodiscard]] Variant variantFromName(std::string_view name);
[[nodiscard]] const std::vector<std::string>& allVariantNames();
/// srs_cal srs_wr srs_kb srs_sv srs_dc: beyond the thesis, not in "all".
[[nodiscard]] const std::vector<std::string>& realPhotoVariantNames();
/// "srs,simp10" or "all" (the thesis's variants and the ablations above, without srs_cal & co).
[[nodiscard]] std::vector<Variant> variantsFromList(std::string_view list);

[[nodiscard]] std::string_view dimensionName(Dimension d);
[[nodiscard]] std::string_view channelName(Channel c);

}  // namespace srs
