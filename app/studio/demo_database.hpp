#pragma once
// Where the studio keeps its demo database and finds the photos for it; the
// building is srs::DemoDatabaseBuilder (srs/session/demo_database.hpp).
#include <QString>
#include <functional>

#include "srs/session/demo_database.hpp"

namespace srs::studio {

/// The opencv-doc samples folder ($SRS_OPENCV_SAMPLES overrides it).
[[nodiscard]] QString opencvSamplesDirectory();
/// AppDataLocation/demo.srsdb.
[[nodiscard]] QString defaultDemoDatabasePath();
/// The demo test manifest written next to a demo database (demo.tests.json).
[[nodiscard]] QString demoManifestPath(const QString& databasePath);
/// How many reference scenes the demo has.
[[nodiscard]] int demoSceneCount();

/// srs::DemoDatabaseBuilder (srs/session/demo_database.hpp) over the samples folder:
/// false when `step` cancelled it (nothing is left at the path).
bool buildDemoDatabase(const QString& databasePath, const JobStep& step = {});

}  // namespace srs::studio
