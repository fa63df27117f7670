#pragma once
// Beyond the thesis: the decision's floors (t_%, D_min, D*_min) calibrated on
// the reference database itself (docs/real_photos.md; the database-level
// adaptivity the thesis asks for in sec 8.3).
//
// Each reference is compared, as a test, with every reference of another place
// (sampled past decision.calibration_max_pairs): these cross-place comparisons
// are what "a different place" scores in this database. A floor is then set at
// the conformal quantile for decision.calibration_false_accept_rate α: just above
// the ⌈(n + 1)(1 − α)⌉-th smallest of the n cross-place scores, so that a new
// cross-place comparison exchangeable with them reaches it with probability ≤ α
// (with n < 1/α − 1 that is above the largest):
//   D_min = D*_min from the cross-place G_c (G_cand >= D*_min accepts);
//   t_% = that order statistic of the cross-place N% (Δ_s keeps N% > t_%).
// Pairs of snapshots of one place, where the database has them, give the
// "same place" scores, reported beside the floors (how many reach them).
// Too few places or cross-place comparisons: the fixed floors stay, and the
// calibration says why.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs {

/// One comparison of the calibration: reference `test` as the test scene against `reference`.
struct CalibrationComparison {
    std::string test, reference;
    std::uint64_t testFingerprint = 0, referenceFingerprint = 0;  ///< sceneFingerprint of each
    bool samePlace = false;
    double gc = 0.0;         ///< G_c (eq 6.3)
    double nPercent = 0.0;   ///< N% (eq 6.4)
    bool synthetic = false;  ///< a synthetic view of the reference (syntheticSamePlaceComparisons)
};

struct DecisionCalibration {
    std::uint64_t parametersHash = 0;  ///< calibrationHash of the parameters it was made with
    double falseAcceptRate = 0.0;
    std::size_t references = 0, places = 0;
    std::vector<CalibrationComparison> comparisons;  ///< cross-place first, then same-place
    std::size_t crossPlace = 0, samePlace = 0;       ///< comparisons of each kind
    /// decision.calibration_neighbour_gap: references this close in the database's order
    /// were left out of the cross-place comparisons (0: none)
    std::size_t neighbourGap = 0;
    std::size_t reused = 0;  ///< taken over from a previous calibration (unchanged scenes)
    bool usable = false;     ///< false: the fixed floors stay (fallbackReason says why)
    std::string fallbackReason;
    double tPercent = 0.0, dMin = 0.0, dMinAmbiguous = 0.0;  ///< the calibrated floors
    double dMinAbove = 0.0;              ///< the cross-place G_c that D_min lies just above
    double minimumFloor = 0.0;           ///< decision.calibration_min_floor
    bool atMinimumFloor = false;         ///< D_min is minimumFloor: the quantile was below it
    std::size_t crossAtOrAboveDMin = 0;  ///< cross-place G_c >= D_min
    std::size_t crossAboveTPercent = 0;  ///< cross-place N% > t_%
    std::size_t sameAtOrAboveDMin = 0;   ///< same-place G_c >= D_min (snapshots)
    std::size_t synthetic = 0;           ///< same-place comparisons with synthetic views
    std::size_t syntheticAtOrAboveDMin = 0;
};

/// Hash of what the comparisons depend on: the encoding (encodingHash, which
/// includes matching and RANSAC) and decision.min_matches_for_correlation.
[[nodiscard]] std::uint64_t calibrationHash(const Parameters& parameters);
/// FNV-1a over a reference's id, place and Scene cell content: a scene whose
/// fingerprint is unchanged needs no new comparisons.
[[nodiscard]] std::uint64_t sceneFingerprint(const ReferenceScene& reference);

/// Calibrates on `references` (the database; never the test scenes of an
/// evaluation). Comparisons of `previous` (same calibrationHash) between scenes
/// whose fingerprints are unchanged are reused, so adding or removing scenes
/// compares only the new pairs. RANSAC of the comparison (a, b) is seeded from
/// the two fingerprints, not from row positions. `threads` workers (0: all);
/// `progress(done, total)` is told from the calling thread after each of the comparisons
/// it makes (the new ones), and once at the end. An exception thrown by it (a cancel)
/// skips the comparisons not yet started and leaves the function.
[[nodiscard]] DecisionCalibration calibrateDecision(
    const std::vector<ReferenceScene>& references, const Parameters& parameters, int threads = 0,
    const DecisionCalibration* previous = nullptr,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Same-place comparisons for a database with no two snapshots of a place: `views`
/// synthetic views (synthetic_view.hpp) of each reference whose frames are given
/// (frames[i] with an empty f1: none), seeded by its fingerprint, encoded with
/// `parameters` and compared, as tests, with it. They are marked samePlace and
/// synthetic. They never move the floors (those come from the cross-place
/// comparisons); they say how many revisits a floor would let through.
/// `progress(done, total)` is told from the calling thread, after each of its views.
[[nodiscard]] std::vector<CalibrationComparison> syntheticSamePlaceComparisons(
    const std::vector<ReferenceScene>& references, const std::vector<SceneCapture>& frames,
    const Parameters& parameters, int views, int threads = 0,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The fingerprint of synthetic view `index` of the reference whose fingerprint is
/// `referenceFingerprint`: its test fingerprint in the comparisons and its RANSAC seed.
[[nodiscard]] std::uint64_t syntheticViewFingerprint(std::uint64_t referenceFingerprint,
                                                     std::size_t index);

/// The floors recomputed from the stored comparisons for `rate` (no new matching);
/// D_min and D*_min are never below `minimumFloor`.
void setCalibratedFloors(DecisionCalibration& calibration, double rate, std::size_t minimumPairs,
                         double minimumFloor = 0.0);

/// A calibration applied to decision parameters: its floors at base's rate and
/// minimum (calibration_false_accept_rate, calibration_min_pairs), base with them
/// (calibratedDecisionParameters), and the notes naming them (calibrationNotes,
/// t_% as base.calibration_floors says). What a query or an evaluation decides with.
struct CalibratedDecision {
    DecisionCalibration calibration;  ///< with the floors for base's rate
    DecisionParameters parameters;
    std::vector<std::string> notes;
};
[[nodiscard]] CalibratedDecision calibratedDecision(const DecisionParameters& base,
                                                    DecisionCalibration calibration);

/// `base` with D_min and D*_min (and t_% when base.calibration_floors says so) of a
/// usable calibration (else `base`).
[[nodiscard]] DecisionParameters calibratedDecisionParameters(const DecisionParameters& base,
                                                              const DecisionCalibration& c);
/// One sentence per floor naming its value and where it came from (or the fallback).
[[nodiscard]] std::vector<std::string> calibrationNotes(const DecisionCalibration& c,
                                                        bool tPercentToo = true);

[[nodiscard]] std::string calibrationToJson(const DecisionCalibration& c);
/// Throws Error(Corrupt) naming `source` for a malformed calibration.
[[nodiscard]] DecisionCalibration calibrationFromJson(std::string_view json,
                                                      std::string_view source);

/// queryScene with the decision's floors from `calibration` when
/// decision.calibrated is set: the trace's notes say where they came from.
[[nodiscard]] QueryResult queryCalibrated(const SceneCell& test,
                                          const std::vector<ReferenceScene>& references,
                                          const Parameters& parameters, const Variant& variant,
                                          std::uint64_t seed,
                                          const DecisionCalibration& calibration, int threads = 0);

}  // namespace srs
