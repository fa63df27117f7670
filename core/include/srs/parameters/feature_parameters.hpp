#pragma once
// Parameters of SURF, matching and epipolar verification (thesis 3.2, 5.1, 5.2.2).
#include "srs/parameters/field_visitor.hpp"

namespace srs {

/// How a Scene cell keeps its SURF descriptors (features.descriptor_storage, issue 18):
/// float32 as computed (the thesis), or rounded to float16 (the default: half the bytes,
/// P_overall unchanged on the dev sets, docs/scale.md) or to int8 (x · 127) when the cell
/// is encoded, so that the cell in memory and on disk hold the same values.
enum class DescriptorStorage { Float32 = 0, Float16 = 1, Int8 = 2 };

/// Which keypoints the whole-frame cap (features.surf_max_keypoints) keeps: the strongest
/// (the default), or those covering the frame (ANMS, keypoint_cap.hpp; issue 34).
enum class CapSelection { Strongest = 0, Covering = 1 };

struct FeatureParameters {
    // SURF (Bay et al. 2008)
    int surfOctaves = 4;          ///< octaves of the Fast-Hessian pyramid
    int surfLayers = 4;           ///< filter sizes per octave (9, 15, 21, 27 in octave 1)
    int surfInitialSampling = 1;  ///< sampling step of the first octave, in pixels
    /// On det(H) of the image scaled to [0, 255]; the thesis's 10 (Fig 3.9). 20 is
    /// 27 % faster but loses recognition (docs/parameters.md).
    double surfHessianThreshold = 10;
    bool surfUpright = false;  ///< U-SURF: no orientation assignment
    int surfMaxKeypoints = 0;  ///< 0: no cap; else keep this many (surfCapSelection)
    CapSelection surfCapSelection = CapSelection::Strongest;
    /// 0: none; else, when fewer keypoints are above surf_hessian_threshold, the strongest
    /// above surf_min_threshold make up this many (a detection at the lower threshold).
    int surfMinKeypoints = 0;
    double surfMinThreshold = 1.0;  ///< the lowest threshold surf_min_keypoints may reach
    int threads = 0;                ///< 0: all hardware threads
    // Beyond the thesis (docs/real_photos.md); the defaults are the thesis's behaviour.
    /// Every frame is resampled so that its long side has this many pixels
    /// before saliency and SURF (up or down); 0: the frame as given (the thesis).
    int workingLongSide = 0;
    /// Per channel, aim for [min, max] salient keypoints (0: no budget, the thesis): SURF
    /// keeps at least 4 min keypoints per frame (surf_min_keypoints, down to
    /// surf_min_threshold), keypoints outside the ROIs are added by saliency if the ROIs
    /// still hold fewer than min, and only the max strongest salient ones are kept.
    int keypointBudgetMin = 0;
    int keypointBudgetMax = 0;
    // Colour channels (sec 5.1.1)
    double hueMinSaturation = 0.1;  ///< hue is masked where saturation (0..1) is below this
    int hueWrapMargin = 3;          ///< no hue keypoints within this many pixels of the red wrap
    // Matching (sec 5.1.3)
    double dRatio = 0.83;  ///< accept a mutual best if θ1/θ2 < d_ratio
    /// Beyond the thesis: before the RANSAC of a test/reference comparison, only the matches
    /// of the fullest bin of (orientation difference, log2 scale ratio) are kept
    /// (similarity_consistency.hpp). Bin widths; 0 leaves that dimension out, both 0 is the
    /// thesis. Not used between the two frames of a scene.
    double consistencyAngleBin = 0;  ///< degrees
    double consistencyScaleBin = 0;  ///< octaves
    // RANSAC fundamental matrix (sec 5.2.2, App. D console)
    double ransacTolerance = 0.02;   ///< Sampson distance, in normalised image coordinates
    int ransacMinPoints = 20;        ///< below this many matches verification is skipped
    int ransacPointsPerTrial = 10;   ///< points per minimal-set trial
    int ransacRuns = 5;              ///< independent runs; the one with most inliers wins
    int ransacMaxTrials = 500;       ///< trials per run
    double ransacConfidence = 0.99;  ///< adaptive stop: P(one all-inlier sample)
    /// Fewer matches than ransacMinPoints: Drop marks none verified, Keep marks all.
    enum class BelowMinimum { Drop = 0, Keep = 1 };
    BelowMinimum ransacBelowMinimum = BelowMinimum::Drop;
    DescriptorStorage descriptorStorage = DescriptorStorage::Float16;  ///< float32: the thesis
};

void describe(FeatureParameters& p, FieldVisitor& v);

}  // namespace srs
