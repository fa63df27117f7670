#pragma once
// The encoder (thesis chapters 4 and 5): from a scene capture — two frames
// f1, f2 with the camera moved sideways, or one frame — to the Scene cell M_s.
//
// The circularity of the thesis (S_dm needs depth, depth needs the salient
// keypoints found in the ROIs of S_dm; SPEC §2.5) is resolved in two passes:
//  (a) SURF over the whole of f1 and f2 per channel; the strongest
//      depth.flow_keypoints_per_channel of each are matched f1→f2 and
//      epipolar-verified per channel; the pooled flows give D_prox and D̂_prox
//      (eq 5.4-5.7), hence S_dm = D̂_prox × S_m;
//  (b) the ROIs of S_dm (L_m) select the f1 keypoints inside them; these are
//      matched against all of f2's keypoints (one-to-one against all of f1
//      too) and verified against pass (a)'s fundamental matrix, and
//      their own flows give d_prox and the AHC layers (sec 5.2.3, N_clust a
//      fraction of these verified matches): the salient-SURF keypoints.
// A single frame: no depth; the ROIs of S_m select the keypoints, z is
// marked unavailable. docs/encoding.md records every decision.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "srs/depth/dense_flow.hpp"
#include "srs/depth/ordinal_depth.hpp"
#include "srs/features/channel_keypoints.hpp"
#include "srs/features/descriptor_matcher.hpp"
#include "srs/features/epipolar_verification.hpp"
#include "srs/image/image_io.hpp"
#include "srs/parameters.hpp"
#include "srs/saliency/saliency_map.hpp"
#include "srs/saliency/salient_rois.hpp"
#include "srs/scene/scene_cell.hpp"
#include "srs/variant.hpp"

namespace srs {

/// One or two frames of a scene (frames[1] taken with the camera moved sideways).
struct SceneCapture {
    cv::Mat f1;                    ///< CV_8UC3 BGR
    cv::Mat f2;                    ///< empty for a single-frame scene
    bool greyscale = false;        ///< the frames carry no colour (only V is encoded)
    std::filesystem::path f1Path;  ///< for messages and the database
    std::filesystem::path f2Path;
    std::vector<std::string> warnings;  ///< what reading the frames accepted with a warning

    [[nodiscard]] bool isPair() const { return !f2.empty(); }
};

/// Reads f1 (and f2); throws Error naming the file for a missing or corrupt
/// image and Error(BadInput) for frames of different sizes.
[[nodiscard]] SceneCapture loadSceneCapture(const std::filesystem::path& f1,
                                            const std::filesystem::path& f2 = {},
                                            const ImageLimits& limits = {});
/// The same from a scene's frame list (f1[, f2]); Error(BadInput) naming
/// `scene` for no or more than two frames.
[[nodiscard]] SceneCapture loadSceneCapture(const std::vector<std::filesystem::path>& frames,
                                            const std::string& scene,
                                            const ImageLimits& limits = {});

/// The encoding options a variant sets (thesis sec 7.3 channel masks, the ablations).
struct EncodingOptions {
    ChannelMask channels{true, true, true};
    bool useRoi = true;          ///< false (no_roi): keypoints over the whole frame
    bool useDepthWeight = true;  ///< false (no_depth_weight): S_dm = S_m
    std::uint64_t seed = 0;      ///< seeds the f1→f2 RANSAC
    /// With a working resolution (features.working_long_side): true, the inspection maps
    /// (S_m and S_dm at frame size, the ROI label, filled and perimeter images, the
    /// proximity maps) are resized back to the original frame, as everything else is;
    /// false, they stay at SceneEncoding::workingSize, for a caller that keeps only the
    /// cell (encodeSceneCell). The cell is the same either way.
    bool frameResolutionMaps = true;

    [[nodiscard]] static EncodingOptions fromVariant(const Variant& v, std::uint64_t seed = 0);
};

/// Per channel, the f1→f2 matching of pass (a).
struct ChannelFlow {
    MatchResult matches;      ///< mutual-ratio matches f1→f2
    EpipolarResult epipolar;  ///< RANSAC inliers among them
    /// per f1 keypoint: index into correspondences, -1 (no flow) or
    /// kWithoutDepth (in the Scene matrix with d_prox unknown)
    std::vector<int> correspondenceOf;
    static constexpr int kWithoutDepth = -2;
    int inconsistent = 0;      ///< epipolar inliers dropped by the flow-consistency check
    int poorlyCorrelated = 0;  ///< epipolar inliers failing the ZNCC refinement
    int replaced = 0;          ///< of the failing ones, given their neighbours' median flow
    int keptWithoutDepth = 0;  ///< of the failing ones, kept with d_prox unknown
    int denseUntrusted = 0;    ///< epipolar inliers whose dense flow failed its checks
};

/// Everything the encoder computed.
struct SceneEncoding {
    SceneCell cell;               ///< M_s: the result
    ChannelKeypoints keypoints1;  ///< whole-frame SURF in f1 (uncapped unless surf_max_keypoints)
    ChannelKeypoints keypoints2;  ///< whole-frame SURF in f2 (pairs)
    // Pass (a): the strongest keypoints' flow gives D̂_prox for S_dm.
    std::array<std::vector<int>, 3>
        proximityKeypoints1;  ///< indices into keypoints1 used in pass (a)
    std::array<std::vector<int>, 3>
        proximityKeypoints2;                    ///< indices into keypoints2 used in pass (a)
    std::array<ChannelFlow, 3> proximityFlows;  ///< correspondenceOf over keypoints1 indices
    std::vector<FlowCorrespondence> proximityCorrespondences;
    std::vector<Channel> proximityChannel;             ///< channel of each pass-(a) correspondence
    std::optional<OrdinalDepthResult> proximityDepth;  ///< D_prox, D̂_prox (pairs)
    // Pass (b): the keypoints of f1 inside L_m, their own flow and d_prox.
    std::array<ChannelFlow, 3> flows;  ///< per channel; correspondenceOf over keypoints1 indices
    std::vector<FlowCorrespondence>
        correspondences;  ///< pooled verified matches of the salient keypoints
    std::vector<Channel> correspondenceChannel;  ///< channel of each correspondence
    std::optional<OrdinalDepthResult> depth;     ///< d_prox and AHC layers of the salient keypoints
    /// The pair's dense flow both ways (depth.flow_source dense or surf_and_dense).
    std::optional<DenseFlowField> denseFlow;
    /// Per channel, the keypoints1 index of each Scene-matrix row.
    std::array<std::vector<int>, 3> sceneKeypointIndex;
    SaliencyResult saliency;  ///< S_m, D̂_prox, S_dm and every map
    RoiResult rois;           ///< L_m and every step
    /// Per channel: keypoints of f1 before the filters, after the ROI filter,
    /// after the epipolar/depth filter (= in the Scene matrix).
    std::array<std::array<int, 3>, 3> keypointCounts{};
    std::vector<std::string> warnings;
    /// The size every stage ran at (features.working_long_side); the frame's own size when 0.
    /// Keypoints, correspondences, ROIs, L_m and the frame-resolution maps are mapped back to
    /// the original frame's pixels; the other maps and depth's flows stay in working pixels.
    cv::Size workingSize;
    std::array<double, 2> toOriginalScale{1.0, 1.0};  ///< original / working, x and y
    /// The keypoint budget per channel: keypoints outside the ROIs added to reach
    /// keypoint_budget_min, and salient keypoints dropped by keypoint_budget_max.
    std::array<int, 3> budgetAddedOutsideRois{};
    std::array<int, 3> budgetDroppedByMax{};
    std::map<std::string, double>
        timingMs;  ///< per stage, wall clock (their sum: the whole encoding)
    /// Time inside the tasks of the concurrent stage "surf_saliency_map_pass_a",
    /// summed per kind ("surf_f1", "surf_f2", "saliency_map", "dense_flow", "match_pass_a");
    /// single-threaded
    /// they add up to that stage.
    std::map<std::string, double> taskMs;
    EncodingOptions options;
};

/// Whole-frame keypoints SURF keeps at least per channel under the keypoint
/// budget: this many times keypoint_budget_min (the ROIs hold about a fifth).
inline constexpr int kWholeFrameBudgetFactor = 4;

/// The working size of a frame for features.working_long_side: its long side
/// becomes `longSide` pixels, the aspect ratio kept (rounded); 0: the frame's size.
[[nodiscard]] cv::Size workingSizeFor(cv::Size frame, int longSide);

/// Encodes one scene. Never throws on the content of the frames (no
/// keypoints, identical frames, a pair moved the wrong way, too few matches
/// for RANSAC: warnings, and a scene without depth where there is none);
/// throws Error(BadInput) for unusable input (an empty frame, frames of
/// different sizes). Deterministic for the parameters and options.seed.
[[nodiscard]] SceneEncoding encodeScene(const SceneCapture& capture, const Parameters& parameters,
                                        const EncodingOptions& options = {});

/// encodeScene for a caller that keeps only M_s (a database, an evaluation, a calibration):
/// the same cell, without resizing the inspection maps back to the original frame
/// (EncodingOptions::frameResolutionMaps false; docs/real_photos.md has the time it saves).
[[nodiscard]] SceneCell encodeSceneCell(const SceneCapture& capture, const Parameters& parameters,
                                        EncodingOptions options = {});

}  // namespace srs
