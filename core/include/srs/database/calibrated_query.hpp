#pragma once
// A query decided with the database's own calibration (decision.calibrated,
// docs/real_photos.md): the floors come from the database's cross-place
// comparisons, which cover every reference, so every reference is compared.
// `srs query` and the studio's Query tab both run it.
#include <cstdint>
#include <string>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/scene/decision_calibration.hpp"

namespace srs {

struct CalibratedDatabaseQuery {
    DatabaseQuery query;              ///< exhaustive; query.result decided at the floors
    DecisionCalibration calibration;  ///< as applied (its comparisons and floors)
};

/// The calibration is brought up to date (unchanged pairs reused) and stored back
/// when `store`; a database that cannot be written is calibrated in memory, and
/// query.notes says so, as it says that the shortlist is not used (any `mode` but
/// SearchMode::Exhaustive).
/// Throws Error(BadInput) naming `databaseName` when no scene can be read.
[[nodiscard]] CalibratedDatabaseQuery queryDatabaseCalibrated(
    ReferenceDatabase& db, const SceneCell& test, const Parameters& parameters,
    const Variant& variant, std::uint64_t seed, int threads, SearchMode mode, bool store,
    const std::string& databaseName);

}  // namespace srs
