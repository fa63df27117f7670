#include "srs/parameters/depth_parameters.hpp"

namespace srs {

void describe(DepthParameters& p, FieldVisitor& v) {
    v.field("focal_length_px", p.focalLengthPx, 1e-3, 1e6, "f in pixels (eq 5.5)");
    v.field("omega_y", p.omegaY, -1.0, 1.0, "ω_y, radians between the frames (eq 5.5, App. B)");
    v.field(
        "flow_keypoints_per_channel", p.flowKeypointsPerChannel, 8, 1000000,
        "encoder pass (a): the strongest SURF keypoints per channel whose f1-f2 flow gives D_prox");
    visitChoice(v, "camera_moves_right", p.cameraMovesRight, {"false", "true", "auto"},
                "frame 2 taken with the camera moved right of frame 1 (true, the thesis), left "
                "(false), or auto: the sign of the median horizontal flow decides");
    v.field("direction_agreement", p.directionAgreement, 0.5, 1.0,
            "camera_moves_right auto: share of the moving flows that must point one way");
    v.field("z_max", p.zMax, 1.0, 1e6,
            "Z_max: depths are normalised to [1, Z_max] (nearest = 1), farther ones dropped");
    v.field("max_flow_fraction", p.maxFlowFraction, 1e-4, 10.0,
            "flows longer than this x frame width are dropped (sec 5.2.2)");
    v.field("min_flow_px", p.minFlowPx, 0.0, 1e4,
            "a horizontal flow of at most this many pixels counts as no displacement");
    v.field("cluster_fraction", p.clusterFraction, 0.001, 1.0,
            "N_clust / usable flows (sec 5.2.3: 0.20-0.25)");
    visitChoice(v, "linkage", p.linkage, {"single", "average", "ward"},
                "AHC linkage of the d_prox values (sec 5.2.3)");
    v.field("proximity_sigma_fraction", p.proximitySigmaFraction, 1e-4, 2.0,
            "σ of G_large / frame width (eq 5.7)");
    v.field("proximity_support_sigmas", p.proximitySupportSigmas, 0.5, 20.0,
            "D̂_prox fades to the farthest layer this many σ from any keypoint");
    v.field("proximity_maps_after_ahc", p.proximityMapsAfterAhc,
            "build D_prox and D̂_prox from the AHC-adjusted d_prox (else from the raw d_prox)");
    v.field("refine_radius", p.refineRadius, 0, 64,
            "flow refinement (project addition): ZNCC patch half-size for the sub-pixel x2 of "
            "the salient flows; 0 turns refinement off");
    v.field("refine_search_px", p.refineSearchPx, 1, 64,
            "flow refinement: offsets searched on each side of the SURF match along the line");
    v.field("refine_min_correlation", p.refineMinCorrelation, -1.0, 1.0,
            "flow refinement: a best ZNCC below this drops the flow as a mismatch");
    v.field("refine_iterations", p.refineIterations, 0, 50,
            "flow refinement: Gauss-Newton steps aligning the patch in x and y from the ZNCC "
            "peak (sub-pixel; docs/depth.md); 0: the parabola through the peak only");
    v.field("refine_row_neighbours", p.refineRowNeighbours, 0, 10000,
            "flow refinement of the salient flows: y2 from the median vertical flow of this "
            "many nearest pass-(a) flows, aligned in x only; 0: y2 from SURF, aligned in x and y");
    v.field("consistency_neighbours", p.consistencyNeighbours, 0, 1000,
            "flow consistency (project addition): nearest pass-(a) flows a flow is checked "
            "against; 0 turns the check off");
    v.field("consistency_support", p.consistencySupport, 1, 1000,
            "flow consistency: how many of those neighbours must agree");
    v.field("consistency_tolerance_px", p.consistencyTolerancePx, 0.0, 1e4,
            "flow consistency: horizontal flows within this many pixels agree");
    v.field(
        "consistency_gradient", p.consistencyGradient, 0.0, 10.0,
        "flow consistency: allowance per pixel of distance to the neighbour (a slanted surface)");
    v.field("replace_inconsistent_flows", p.replaceInconsistentFlows,
            "a salient keypoint whose flow fails refinement or consistency keeps its place in the "
            "Scene matrix with the median flow of its neighbours (else it is dropped)");
    v.field(
        "keep_unreliable_without_depth", p.keepUnreliableWithoutDepth,
        "a salient keypoint whose flow fails refinement or consistency (and is not replaced) stays "
        "in the Scene "
        "matrix with its depth unknown (d_prox NaN: x and y are compared, z is not); else it is "
        "dropped");
    visitChoice(v, "flow_source", p.flowSource, {"surf", "dense", "surf_and_dense", "tracked"},
                "the salient keypoints' flow: surf (the matched f2 keypoint, the thesis), dense "
                "(DIS optical flow at the f1 keypoint, forward-backward checked), surf_and_dense "
                "(the dense flow where the SURF match agrees with it)");
    v.field("dense_flow_preset", p.denseFlowPreset, 0, 2,
            "dense flow: DIS preset (0 ultrafast, 1 fast, 2 medium)");
    v.field("dense_flow_finest_scale", p.denseFlowFinestScale, -1, 8,
            "dense flow: the finest pyramid level DIS estimates (0: the full working size, 1: "
            "half, ...; -1: the preset's own)");
    v.field("dense_flow_patch_stride", p.denseFlowPatchStride, -1, 64,
            "dense flow: pixels between DIS patches (-1: the preset's)");
    // at most 100 each (4x the 25 descent steps of OpenCV's MEDIUM preset): 1000 of each with a
    // stride of 1 took 87 s on one 640x480 pair, 100 take 12 s (docs/reliability.md, "Parameter
    // ranges")
    v.field("dense_flow_descent_iterations", p.denseFlowDescentIterations, -1, 100,
            "dense flow: DIS gradient-descent steps per patch (-1: the preset's)");
    v.field("dense_flow_refinement_iterations", p.denseFlowRefinementIterations, -1, 100,
            "dense flow: DIS variational refinement steps (0: none; -1: the preset's)");
    v.field("dense_backward_finest_scale", p.denseBackwardFinestScale, -2, 8,
            "dense flow: the finest pyramid level of the f2 → f1 flow, which only checks the "
            "forward one (1: half size; -1: the preset's own; -2: as dense_flow_finest_scale)");
    v.field("dense_forward_backward_px", p.denseForwardBackwardPx, 0.0, 1e4,
            "dense flow: a forward-backward error above this many pixels leaves the depth unknown");
    v.field("dense_sample_radius", p.denseSampleRadius, 0, 32,
            "dense flow: the median of the trusted flows within this many pixels of the keypoint; "
            "0: its own pixel");
    v.field(
        "dense_agreement_px", p.denseAgreementPx, 0.0, 1e4,
        "surf_and_dense: the SURF match's horizontal flow must be within this of the dense one");
    v.field("dense_pass_a", p.densePassA,
            "dense flow: pass (a)'s flows (D_prox, D̂_prox) are read from it too");
}

}  // namespace srs
