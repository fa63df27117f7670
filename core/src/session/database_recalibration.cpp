#include "srs/session/database_recalibration.hpp"

#include "srs/database/database_calibration.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/parameters.hpp"

namespace srs {
namespace {
struct Cancelled {};  ///< thrown through the calibration when step() says stop
}  // namespace

DatabaseRecalibration recalibrateDatabase(const std::filesystem::path& path, const JobStep& step) {
    DatabaseRecalibration out;
    auto db = ReferenceDatabase::open(path);
    const auto scenes = db.listScenes();
    if (scenes.empty())
        return out;
    const std::string json = db.parametersJsonOf(scenes.front().id);
    const Parameters parameters =
        json.empty() ? Parameters{} : parametersFromJson(json, path.string());
    if (!parameters.decision.calibrated)
        return out;
    out.calibrated = true;
    const auto references = loadReferences(db);
    const auto progress = [&step](std::size_t done, std::size_t total) {
        if (step && !step(static_cast<int>(done), static_cast<int>(total), std::string()))
            throw Cancelled{};
    };
    try {
        out.calibration = databaseCalibration(db, references, parameters, true, 0, &out.notes,
                                              false, {}, progress);
    } catch (const Cancelled&) {
        out.stopped = true;
        out.calibration = {};
    }
    return out;
}

}  // namespace srs
