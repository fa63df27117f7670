#pragma once
// Parameters of the ordinal depth from the sideways frame pair (thesis 5.2, App. B).
// See docs/depth.md for the sign convention and every choice the thesis leaves open.
#include "srs/parameters/field_visitor.hpp"

namespace srs {

/// Linkage of the 1-D agglomerative hierarchical clustering (sec 5.2.3; the thesis
/// says only "distance based"). Enumerator order is the JSON choice order.
enum class AhcLinkage { Single, Average, Ward };

/// Which way the camera moved between frames[0] and frames[1] (depth.camera_moves_right).
enum class SidewaysMotion {
    Left = 0,   ///< "false": frames[1] was taken to the left of frames[0]
    Right = 1,  ///< "true": to the right (the thesis's convention)
    Auto = 2,   ///< "auto": the sign of the median horizontal flow decides (issue 16)
};

/// Where the salient keypoints' flow comes from (depth.flow_source, issue 20).
enum class FlowSource {
    Surf = 0,          ///< "surf": the matched f2 SURF keypoint (the thesis, sec 5.2.2)
    Dense = 1,         ///< "dense": the dense DIS flow at the f1 keypoint, forward-backward checked
    SurfAndDense = 2,  ///< "surf_and_dense": the dense flow, trusted only where SURF's agrees
    Tracked = 3,  ///< "tracked": the SURF match refined by pyramidal LK, forward-backward checked
};

struct DepthParameters {
    double focalLengthPx = 700.0;  ///< f in eq 5.5 (cancels in the normalised depth when ω_y = 0)
    double omegaY = 0.0;           ///< ω_y in eq 5.5, radians per frame pair (App. B: 0)
    int flowKeypointsPerChannel =
        1500;  ///< encoder pass (a): strongest keypoints per channel for D̂_prox
    /// frames[1] taken with the camera to the right of frames[0] (true, the thesis), to the
    /// left (false), or decided from the flows (auto, the default: frames in either order).
    SidewaysMotion cameraMovesRight = SidewaysMotion::Auto;
    /// auto: at least this share of the moving flows must point one way, else the direction
    /// is ambiguous and the pair has no depth.
    double directionAgreement = 0.6;
    double zMax = 100.0;            ///< Z_max: normalised depths lie in [1, Z_max]; farther dropped
    double maxFlowFraction = 0.25;  ///< flows longer than this x frame width are dropped (5.2.2)
    double minFlowPx = 0.5;         ///< |horizontal flow| at or below this: no displacement
    double clusterFraction = 0.2;   ///< N_clust as a fraction of the usable flows (5.2.3)
    AhcLinkage linkage = AhcLinkage::Average;  ///< AHC linkage (5.2.3)
    double proximitySigmaFraction = 0.08;  ///< σ of G_large as a fraction of the frame width (5.7)
    double proximitySupportSigmas = 3.0;  ///< D̂_prox fades to the farthest layer this many σ away
    bool proximityMapsAfterAhc = true;    ///< D_prox, D̂_prox from the AHC-adjusted d_prox
    // The flow refinement (project addition, docs/depth.md): x2 of a salient
    // flow (both passes) refined by ZNCC of (2 refine_radius + 1)² patches along the epipolar
    // line within ±refine_search_px; a peak below refine_min_correlation or at
    // the search border drops the flow. 0 radius: off.
    int refineRadius = 0;  // off by default: see docs/depth.md "Precise depth"
    int refineSearchPx = 3;
    double refineMinCorrelation = 0.9;
    int refineIterations = 0;  ///< Gauss-Newton steps of the 2-D sub-pixel alignment; 0: parabola
    /// > 0: a salient flow's y2 is y1 minus the median vertical flow of this
    /// many nearest pass-(a) flows instead of SURF's f2 keypoint's y, and the
    /// alignment moves x2 only (docs/depth.md "The row of f2"); 0: off.
    int refineRowNeighbours = 0;
    // The flow-consistency check (project addition, docs/depth.md): a flow needs
    // consistency_support of its consistency_neighbours nearest pass-(a) flows
    // within consistency_tolerance_px + consistency_gradient × distance of its
    // horizontal flow. 0 neighbours: off.
    int consistencyNeighbours = 0;  // off by default (8 in the precise-depth profile)
    int consistencySupport = 3;
    double consistencyTolerancePx = 0.5;
    double consistencyGradient = 0.02;  ///< + this × the neighbour's distance (px per px)
    /// A salient keypoint whose flow fails the refinement or the consistency
    /// check: false drops it, true gives it the median flow of its
    /// consistency_neighbours nearest pass-(a) flows.
    bool replaceInconsistentFlows = false;
    /// A salient keypoint whose flow fails the refinement or the consistency
    /// check (and is not replaced): true keeps it in the Scene matrix with its depth
    /// unknown (d_prox NaN: its x and y take part in the decision, its z does
    /// not); false drops it.
    bool keepUnreliableWithoutDepth = true;  // issue 20 (false before, and the thesis)
    // The dense flow (project addition, docs/depth.md "Dense flow"): the salient
    // keypoints' flow read from OpenCV's DIS optical flow of the pair.
    FlowSource flowSource = FlowSource::SurfAndDense;  // issue 20; surf: the thesis
    int denseFlowPreset = 2;        ///< DIS preset: 0 ultrafast, 1 fast, 2 medium
    int denseFlowFinestScale = 0;   ///< DIS finest pyramid level (0: full size; -1: preset's)
    int denseFlowPatchStride = -1;  ///< DIS patch stride (px); -1: the preset's
    // 12 descent and 1 refinement steps (the medium preset's are 25 and 5) and a backward
    // flow at half size: 310 against 470 ms per 640x480 pair, at the same depth order
    // (docs/depth.md); resources/params/dense_full_depth.json has the preset's steps
    int denseFlowDescentIterations = 12;    ///< DIS gradient-descent steps; -1: the preset's
    int denseFlowRefinementIterations = 1;  ///< DIS variational refinement steps; -1: preset's
    /// The finest level of the backward flow, which only checks the forward one (1: half
    /// size; -2: as dense_flow_finest_scale)
    int denseBackwardFinestScale = 1;
    double denseForwardBackwardPx = 1.0;  ///< forward-backward error above this: not trusted
    int denseSampleRadius = 0;            ///< median over the trusted pixels this far around
    double denseAgreementPx = 3.0;        ///< surf_and_dense: |u_dense − u_SURF| allowed
    bool densePassA = false;              ///< pass (a)'s flows (D̂_prox) from the dense flow too
};

void describe(DepthParameters& p, FieldVisitor& v);

}  // namespace srs
