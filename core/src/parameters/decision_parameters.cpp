#include "srs/parameters/decision_parameters.hpp"

namespace srs {

void describe(DecisionParameters& p, FieldVisitor& v) {
    v.field("t_percent", p.tPercent, 0.0, 100.0, "t_%: Δ_s keeps rows with N% > t_% (sec 6.2.2)");
    v.field("n_top", p.nTop, 1, 1000000, "N_top: Δ_s keeps the N_top largest G_c (sec 6.2.2)");
    v.field("t_rank_cap", p.tRankCap, -1.0, 1.0, "maximum of t_rank (sec 6.2.2)");
    v.field("d_min", p.dMin, 0.0, 1.0, "D_min: absolute minimum of G_cand (eq 6.18)");
    v.field("d_min_ambiguous", p.dMinAmbiguous, 0.0, 1.0,
            "D*_min: D_min when Δ_s is empty (sec 6.2.4)");
    visitChoice(v, "t_rank_rule", p.tRankRule, {"per_family", "min_of_families"},
                "per_family: each family by its own median (reproduces App. C); "
                "min_of_families: the prose of eq 6.16");
    v.field("min_matches_for_correlation", p.minMatchesForCorrelation, 2, 1000000,
            "below this many matches a rank correlation is undefined and counts 0");
    v.field("calibrated", p.calibrated,
            "t_%, D_min and D*_min calibrated on the database's cross-place comparisons (not the "
            "thesis; docs/real_photos.md)");
    v.field("calibration_false_accept_rate", p.calibrationFalseAcceptRate, 0.0, 0.5,
            "calibrated floors: share of cross-place comparisons of the database above them");
    v.field("calibration_max_pairs", p.calibrationMaxPairs, 1, 10000000,
            "calibration: cross-place comparisons sampled at most (deterministic sample)");
    v.field("calibration_neighbour_gap", p.calibrationNeighbourGap, 0, 1000000,
            "calibration: references at most this many apart in the database's order (a "
            "route) are taken to overlap and left out of the cross-place comparisons (0: none)");
    visitChoice(v, "calibration_floors", p.calibrationFloors, {"d_min", "d_min_and_t_percent"},
                "calibrated floors: D_min and D*_min (t_% fixed), or t_% too");
    v.field("calibration_min_pairs", p.calibrationMinPairs, 1, 10000000,
            "calibration: fewer cross-place comparisons than this fall back to the fixed floors");
    v.field("calibration_synthetic_views", p.calibrationSyntheticViews, 0, 16,
            "calibration: seeded synthetic views of each reference (crop, zoom, rotation, "
            "homography, light, blur, noise) compared with it, for the same-place figures of "
            "srs evaluate; they never move the floors");
    v.field("calibration_min_floor", p.calibrationMinFloor, 0.0, 1.0,
            "calibrated D_min and D*_min are never below this (G_c's noise level: with every "
            "cross-place comparison at 0, a floor just above 0 accepts one chance correlation)");
}

}  // namespace srs
