#include "demo_database.hpp"

#include <QStandardPaths>

namespace srs::studio {

QString opencvSamplesDirectory() {
    const QString env = qEnvironmentVariable("SRS_OPENCV_SAMPLES");
    return env.isEmpty() ? QStringLiteral("/usr/share/doc/opencv-doc/examples/data") : env;
}

QString defaultDemoDatabasePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/demo.srsdb");
}

QString demoManifestPath(const QString& databasePath) {
    return QString::fromStdString(
        DemoDatabaseBuilder::manifestPathFor(databasePath.toStdString()).string());
}

int demoSceneCount() {
    return DemoDatabaseBuilder::sceneCount();
}

bool buildDemoDatabase(const QString& databasePath, const JobStep& step) {
    return DemoDatabaseBuilder(opencvSamplesDirectory().toStdString(), databasePath.toStdString())
        .run(step);
}

}  // namespace srs::studio
