#pragma once
// A reference database's decision calibration (decision_calibration.hpp), kept
// in the database beside its scenes and brought up to date as they change.
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs {

/// The database's decision calibration for `parameters`: the stored one, brought
/// up to date (comparisons of unchanged scenes reused, new scenes compared) and
/// stored again when it changed and `store` is set. A stored calibration that
/// cannot be read is recomputed (named in `notes` if given).
///
/// With decision.calibration_synthetic_views V > 0 it also holds V synthetic same-place
/// views of each reference (of a sample of them, by fingerprint, past
/// decision.calibration_max_pairs / V references): the stored ones of unchanged scenes
/// are kept, and the missing ones are made from the frames the database names when
/// `makeSyntheticViews` is set (`srs db calibrate`; a query only keeps the stored ones).
/// A scene whose frames are not on disk gets none, and `notes` says so. They never move
/// the floors (syntheticSamePlaceComparisons). `progress(done, total)` follows the views,
/// `comparisonProgress(done, total)` the new cross- and same-place comparisons
/// (calibrateDecision); an exception thrown by either leaves the function before
/// anything is stored.
[[nodiscard]] DecisionCalibration databaseCalibration(
    ReferenceDatabase& db, const std::vector<ReferenceScene>& references,
    const Parameters& parameters, bool store, int threads = 0,
    std::vector<std::string>* notes = nullptr, bool makeSyntheticViews = false,
    const std::function<void(std::size_t, std::size_t)>& progress = {},
    const std::function<void(std::size_t, std::size_t)>& comparisonProgress = {});

}  // namespace srs
