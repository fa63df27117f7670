#pragma once
// Parameters of the scene decision module (thesis chapter 6).
#include "srs/parameters/field_visitor.hpp"

namespace srs {

/// How t_rank (eq 6.16) thresholds the rank-correlation columns of Δ_s.
enum class TRankRule {
    /// Each family is thresholded by its own median: Spearman columns by
    /// min(med Σ_ρΔ, cap), Kendall columns by min(med Λ_τΔ, cap). Reproduces
    /// every worked example of Appendix C (C.2 included); the default.
    PerFamily,
    /// The prose of eq 6.16: one t_rank = min(med Σ_ρΔ, med Λ_τΔ, cap) for all
    /// six columns. Does not reproduce the printed Ξ_s of Appendix C.2.
    MinOfFamilies,
};

struct DecisionParameters {
    double tPercent = 10.0;       ///< t_%: Δ_s keeps rows with N% > t_% (sec 6.2.2)
    int nTop = 5;                 ///< N_top: Δ_s keeps rows among the N_top largest G_c
    double tRankCap = 0.6;        ///< upper limit of t_rank (sec 6.2.2)
    double dMin = 0.01;           ///< D_min, absolute minimum for G_cand (eq 6.18)
    double dMinAmbiguous = 0.05;  ///< D*_min, used instead of D_min when Δ_s is empty (sec 6.2.4)
    TRankRule tRankRule = TRankRule::PerFamily;
    int minMatchesForCorrelation = 3;  ///< fewer matches: the correlations carry no information
    // Beyond the thesis (docs/real_photos.md): floors calibrated on the database itself.
    /// true: t_%, D_min and D*_min come from the database's cross-place comparisons
    /// (decision_calibration.hpp) at the false-accept rate below; false: the fixed values above.
    bool calibrated = false;
    double calibrationFalseAcceptRate = 0.01;  ///< share of cross-place comparisons let through
    int calibrationMaxPairs = 4000;            ///< cross-place comparisons sampled at most
    int calibrationMinPairs = 6;  ///< fewer: the calibration falls back to the fixed floors
    /// References at most this many apart in the database's order are taken to overlap
    /// (frames along a route) and are left out of the cross-place comparisons; 0: none.
    int calibrationNeighbourGap = 0;
    /// The calibrated D_min and D*_min are never below this: the low end of what different
    /// places score under viewpoint change (0.001-0.004, issue 15), G_c's noise level.
    double calibrationMinFloor = 0.001;
    /// Synthetic views per reference for the same-place figures (syntheticSamePlaceComparisons;
    /// in srs evaluate); 0: none.
    int calibrationSyntheticViews = 0;
    /// Which floors the calibration sets: D_min and D*_min only (t_% stays), or t_% too.
    enum class CalibratedFloors { DMin = 0, DMinAndTPercent = 1 };
    CalibratedFloors calibrationFloors = CalibratedFloors::DMin;
};

void describe(DecisionParameters& p, FieldVisitor& v);

}  // namespace srs
