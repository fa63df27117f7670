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
    Srs,      ///< adaptive threshold D_t (sec 6.2)
    Simple,   ///< SimpSRS@p: accept iff N%cand > p (sec 7.3)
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

    /// True when the variant changes the encoding (channels, ROIs, depth weighting).
    [[nodiscard]] bool changesEncoding() const;
    /// "srs", "no_roi", ...: the name of the encoding this variant needs.
    [[nodiscard]] std::string encodingKey() const;
};

/// Names: srs simp10 simp5 dis_x dis_y dis_z en_x en_y en_z dis_gs dis_sat dis_hue
/// en_gs en_sat en_hue bow no_roi no_depth_weight. Throws Error(BadInput) otherwise.
[[nodiscard]] Variant variantFromName(std::string_view name);
[[nodiscard]] const std::vector<std::string>& allVariantNames();
/// "srs,simp10" or "all".
[[nodiscard]] std::vector<Variant> variantsFromList(std::string_view list);

[[nodiscard]] std::string_view dimensionName(Dimension d);
[[nodiscard]] std::string_view channelName(Channel c);

}  // namespace srs
