#include "srs/database/calibrated_query.hpp"

#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"

namespace srs {

CalibratedDatabaseQuery queryDatabaseCalibrated(ReferenceDatabase& db, const SceneCell& test,
                                                const Parameters& parameters,
                                                const Variant& variant, std::uint64_t seed,
                                                int threads, SearchMode mode, bool store,
                                                const std::string& databaseName) {
    CalibratedDatabaseQuery out;
    DatabaseQuery& dq = out.query;
    if (mode != SearchMode::Exhaustive)
        dq.notes.push_back(
            "decision.calibrated compares every reference: the shortlist is not used");
    dq.databaseScenes = db.sceneCount();
    dq.search = "exhaustive (decision.calibrated)";
    dq.references = loadReferences(db, &dq.skipped, &dq.sceneIds);
    if (dq.references.empty())
        throwBadInput(databaseName + ": no scene of the database could be read to compare with");
    try {
        out.calibration =
            databaseCalibration(db, dq.references, parameters, store, threads, &dq.notes);
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Io || !store)
            throw;
        dq.notes.push_back(std::string("the calibration could not be stored: ") + e.what());
        out.calibration = databaseCalibration(db, dq.references, parameters, false, threads);
    }
    dq.result =
        queryCalibrated(test, dq.references, parameters, variant, seed, out.calibration, threads);
    dq.timing.compareMs = dq.result.compareMilliseconds;
    dq.timing.decideMs = dq.result.decideMilliseconds;
    dq.timing.totalMs = dq.result.milliseconds;
    return out;
}

}  // namespace srs
