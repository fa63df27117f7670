#pragma once
// The demo reference database built at first start from photos Debian's
// opencv-doc package installs (/usr/share/doc/opencv-doc/examples/data), and
// a small test manifest over the same photos for the stepper.
#include <QString>
#include <functional>

namespace srs::studio {

/// The opencv-doc samples folder ($SRS_OPENCV_SAMPLES overrides it).
[[nodiscard]] QString opencvSamplesDirectory();
/// AppDataLocation/demo.srsdb.
[[nodiscard]] QString defaultDemoDatabasePath();
/// The demo test manifest written next to a demo database (demo.tests.json).
[[nodiscard]] QString demoManifestPath(const QString& databasePath);
/// How many reference scenes the demo has.
[[nodiscard]] int demoSceneCount();

/// Encodes the demo scenes into `databasePath` (via a ".part" file renamed at
/// the end, so a cancelled or failed build leaves nothing at the path) and
/// writes the demo manifest. `progress(done, total, name)` before each scene;
/// `cancelled()` is polled between scenes: returns false when cancelled.
/// Throws srs::Error naming the file for a missing sample or an unwritable path.
bool buildDemoDatabase(const QString& databasePath,
                       const std::function<void(int, int, const QString&)>& progress,
                       const std::function<bool()>& cancelled);

}  // namespace srs::studio
