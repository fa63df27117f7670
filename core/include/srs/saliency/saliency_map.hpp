#pragma once
// The modified Itti saliency map S_m and the depth-weighted S_dm (thesis sec 4.1-4.4).
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "srs/parameters/saliency_parameters.hpp"
#include "srs/saliency/composite_features.hpp"
#include "srs/saliency/normalisation.hpp"
#include "srs/saliency/skyline.hpp"

namespace srs {

/// One sub-channel of a composite feature (e.g. RG of colour, 45° of orientation).
struct FeatureChannel {
    std::string name;              ///< "int", "rg", "by", "ort0", ..., "edge", "sky"
    std::vector<cv::Mat> pyramid;  ///< P_1 ... P_n (index 0 is P_1 = the composite feature)
};

/// P_diff^j(i) (eq 4.2): the sum over the sub-channels of N1(|P_c - P_s|), at scale c.
struct DifferenceMap {
    int centre = 0;    ///< c (thesis scale, from 1)
    int surround = 0;  ///< s
    cv::Mat map;
    std::vector<N1Stats> n1;  ///< one per sub-channel
};

/// One composite feature j and its way to the conspicuity map C^j.
struct ConspicuityFeature {
    std::string key;    ///< "int", "ort", "col", "edge", "sky"
    cv::Mat composite;  ///< C_f^j for display (working size)
    std::vector<FeatureChannel> channels;
    std::vector<DifferenceMap> differences;  ///< six with the thesis's c, s
    cv::Mat conspicuity;                     ///< C^j = N1(Σ_i P_diff^j(i)) at the map scale
    N1Stats conspicuityN1;
    double entropy = 0.0;  ///< H(C^j), bits: the weight in eq 4.4
};

struct SaliencyResult {
    cv::Size frameSize;
    cv::Size workingSize;
    cv::Size mapSize;  ///< size of the conspicuity maps and the raw S_m
    cv::Mat workingBgr;
    OpponentColour colour;
    OrientationFeature orientation;
    LongEdgeFeature edges;
    SkylineResult skyline;
    std::vector<ConspicuityFeature> features;  ///< int, ort, col, edge, sky
    cv::Mat weightedSum;                       ///< Σ_j H(C^j) C^j (map scale)
    cv::Mat saliencyRaw;                       ///< N2(weightedSum) (map scale)
    cv::Mat saliency;                          ///< S_m (eq 4.4) in [0,1], working size
    cv::Mat saliencyFrame;                     ///< S_m at the frame's resolution
    cv::Mat proximity;      ///< D̂_prox in [0,1] at working size; empty when not given
    cv::Mat depthWeighted;  ///< S_dm (eq 4.5) in [0,1], working size; = S_m without D̂_prox
    cv::Mat depthWeightedFrame;
    std::map<std::string, double> timingMs;  ///< per stage, wall clock

    [[nodiscard]] const ConspicuityFeature& feature(std::string_view key) const;
};

/// Computes every map of the saliency model for one frame (CV_8UC3 BGR, or CV_8UC1 grey which
/// is replicated). `proximity` is the optional dense ordinal proximity D̂_prox (one channel, any
/// size and depth; larger = nearer), resized to the working size and scaled to [0,1].
/// Throws Error(BadInput) on an empty or malformed image or proximity map.
[[nodiscard]] SaliencyResult computeSaliency(const cv::Mat& bgr, const SaliencyParameters& p,
                                             const cv::Mat& proximity = {});

/// The first half of computeSaliency: every map up to S_m (eq 4.4), with
/// S_dm = S_m. It needs only the frame, so the encoder runs it while SURF works.
[[nodiscard]] SaliencyResult computeSaliencyMap(const cv::Mat& bgr, const SaliencyParameters& p);

/// The second half: S_dm = D̂_prox × S_m (eq 4.5) into `r`, or S_dm = S_m when
/// `proximity` is empty or saliency.depth_weighting is off. Throws like computeSaliency.
void weightByProximity(SaliencyResult& r, const cv::Mat& proximity, const SaliencyParameters& p);

}  // namespace srs
