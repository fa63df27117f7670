#pragma once
// Bringing a reference database's decision calibration up to date after an edit (a
// Qt-free controller: the studio runs it on a worker right after scenes are added,
// removed, renamed or re-encoded; issue 15). The calibration is the one `srs query` and
// `srs db calibrate` keep (database_calibration.hpp), for the parameters of the
// database's first scene, as the studio's query uses them.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "srs/scene/decision_calibration.hpp"
#include "srs/session/job_progress.hpp"

namespace srs {

struct DatabaseRecalibration {
    /// The first scene's parameters say decision.calibrated (otherwise nothing was done)
    bool calibrated = false;
    bool stopped = false;             ///< cancelled: the stored calibration was left as it was
    DecisionCalibration calibration;  ///< brought up to date and stored (calibrated, not stopped)
    std::vector<std::string> notes;   ///< what databaseCalibration noted (a damaged record, ...)
};

/// Opens the database at `path` and, when its first scene was encoded with
/// decision.calibrated, brings the stored calibration up to date: the comparisons of
/// unchanged scenes are reused, the new ones made, and the result stored in one
/// transaction. Synthetic views are kept for unchanged scenes and not made (`srs db
/// calibrate` makes them). `step(done, total, "")` follows the new comparisons; false
/// cancels, and nothing is written. Throws srs::Error naming the file (missing, damaged)
/// or a scene whose cell cannot be read.
[[nodiscard]] DatabaseRecalibration recalibrateDatabase(const std::filesystem::path& path,
                                                        const JobStep& step = {});

}  // namespace srs
