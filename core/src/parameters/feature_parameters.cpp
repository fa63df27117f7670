#include "srs/parameters/feature_parameters.hpp"

namespace srs {

void describe(FeatureParameters& p, FieldVisitor& v) {
    v.field("surf_octaves", p.surfOctaves, 1, 6, "SURF octaves");
    v.field("surf_layers", p.surfLayers, 3, 8, "SURF filter sizes per octave");
    v.field("surf_initial_sampling", p.surfInitialSampling, 1, 8,
            "SURF sampling step of the first octave (pixels)");
    v.field("surf_hessian_threshold", p.surfHessianThreshold, 0.0, 1e12,
            "SURF threshold on det(H), image in [0,255] (thesis Fig 3.9: 10 on its own scale)");
    v.field("surf_upright", p.surfUpright, "U-SURF: no orientation");
    v.field("surf_max_keypoints", p.surfMaxKeypoints, 0, 10000000,
            "keep at most this many keypoints by response (0: all)");
    visitChoice(v, "surf_cap_selection", p.surfCapSelection, {"strongest", "anms"},
                "which keypoints surf_max_keypoints keeps: the strongest, or those covering "
                "the frame (adaptive non-maximal suppression, Brown et al. 2005)");
    v.field("surf_min_keypoints", p.surfMinKeypoints, 0, 10000000,
            "0: none; else fewer keypoints above the threshold are made up to this many by the "
            "strongest above surf_min_threshold");
    v.field("surf_min_threshold", p.surfMinThreshold, 0.0, 1e12,
            "the lowest det(H) threshold surf_min_keypoints may reach");
    v.field("threads", p.threads, 0, 256, "worker threads (0: all)");
    v.field("working_long_side", p.workingLongSide, 0, 8192,
            "resample every frame to this long side before saliency and SURF (0: as given, the "
            "thesis; docs/real_photos.md)");
    v.field("keypoint_budget_min", p.keypointBudgetMin, 0, 100000,
            "per channel, at least this many salient keypoints when the frame has them (0: no "
            "budget, the thesis)");
    v.field("keypoint_budget_max", p.keypointBudgetMax, 0, 100000,
            "per channel, at most this many salient keypoints, the strongest (0: no cap)");
    v.field("hue_min_saturation", p.hueMinSaturation, 0.0, 1.0,
            "no hue keypoints where saturation is below this (sec 5.1.1)");
    v.field(
        "hue_wrap_margin", p.hueWrapMargin, 0, 100,
        "no hue keypoints within this many pixels of a red wrap-around edge (docs/features.md)");
    v.field("d_ratio", p.dRatio, 0.0, 1.0, "d_ratio: θ1/θ2 below this accepts a match (5.1.3)");
    v.field("consistency_angle_bin", p.consistencyAngleBin, 0.0, 360.0,
            "beyond the thesis: before a comparison's RANSAC keep the matches of the fullest "
            "bin of orientation difference, this wide in degrees (0: off, the thesis; "
            "docs/real_photos.md)");
    v.field("consistency_scale_bin", p.consistencyScaleBin, 0.0, 32.0,
            "beyond the thesis: the same vote's bin of log2 scale ratio, in octaves (0: off)");
    v.field("ransac_tolerance", p.ransacTolerance, 0.0, 1.0,
            "RANSAC inlier tolerance, normalised coordinates (App. D)");
    v.field("ransac_min_points", p.ransacMinPoints, 8, 100000,
            "RANSAC is skipped below this many matches (App. D)");
    v.field("ransac_points_per_trial", p.ransacPointsPerTrial, 8, 1000,
            "points per RANSAC trial (App. D)");
    v.field("ransac_runs", p.ransacRuns, 1, 1000, "RANSAC runs (App. D)");
    v.field("ransac_max_trials", p.ransacMaxTrials, 1, 1000000, "RANSAC trials per run");
    v.field("ransac_confidence", p.ransacConfidence, 0.0, 0.999999,
            "RANSAC stops a run once an all-inlier sample has this probability");
    visitChoice(v, "ransac_below_minimum", p.ransacBelowMinimum, {"drop", "keep"},
                "below ransac_min_points matches: drop (none verified) or keep (all, unverified)");
    visitChoice(v, "descriptor_storage", p.descriptorStorage, {"float32", "float16", "int8"},
                "how Scene cells keep their descriptors: float32 (the thesis), float16 or int8 "
                "(x * 127), rounded when encoded; 256, 128 or 64 bytes per keypoint "
                "(docs/scale.md)");
}

}  // namespace srs
