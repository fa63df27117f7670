#include "demo_database.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <filesystem>
#include <vector>

#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::studio {

namespace {
struct DemoScene {
    const char* name;
    const char* f1;
    const char* f2;  ///< nullptr: a single frame
};
// aloeL/aloeR (Middlebury, via opencv-doc) and right.jpg/left.jpg: sideways pairs;
// the rest single frames. right.jpg -> left.jpg is the order in which the
// encoder finds the flow of a camera moving right (the other order is
// reported as "frames swapped").
const DemoScene kReferences[] = {
    {"aloe", "aloeL.jpg", "aloeR.jpg"}, {"stereo_pair", "right.jpg", "left.jpg"},
    {"graffiti", "graf1.png", nullptr}, {"box", "box.png", nullptr},
    {"leuven", "leuvenA.jpg", nullptr},
};
struct DemoTest {
    const char* id;
    const char* frame;
    const char* expect;  ///< nullptr: a negative
};
const DemoTest kTests[] = {
    {"graffiti_view3", "graf3.png", "graffiti"},
    {"box_in_scene", "box_in_scene.png", "box"},
    {"leuven_b", "leuvenB.jpg", "leuven"},
    {"baboon", "baboon.jpg", nullptr},
};
}  // namespace

QString opencvSamplesDirectory() {
    const QString env = qEnvironmentVariable("SRS_OPENCV_SAMPLES");
    return env.isEmpty() ? QStringLiteral("/usr/share/doc/opencv-doc/examples/data") : env;
}

QString defaultDemoDatabasePath() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/demo.srsdb");
}

QString demoManifestPath(const QString& databasePath) {
    QString p = databasePath;
    if (p.endsWith(QStringLiteral(".srsdb")))
        p.chop(6);
    return p + QStringLiteral(".tests.json");
}

int demoSceneCount() {
    return int(std::size(kReferences));
}

bool buildDemoDatabase(const QString& databasePath,
                       const std::function<void(int, int, const QString&)>& progress,
                       const std::function<bool()>& cancelled) {
    const QDir samples(opencvSamplesDirectory());
    auto sample = [&](const char* name) {
        const QString path = samples.filePath(QString::fromLatin1(name));
        if (!QFileInfo::exists(path))
            throwBadInput(path.toStdString() +
                          ": demo photo not found (install the opencv-doc package, or set "
                          "SRS_OPENCV_SAMPLES)");
        return path.toStdString();
    };
    for (const auto& s : kReferences) {
        (void)sample(s.f1);
        if (s.f2 != nullptr)
            (void)sample(s.f2);
    }
    const QFileInfo target(databasePath);
    if (!QDir().mkpath(target.absolutePath()))
        throw Error(ErrorKind::Io,
                    target.absolutePath().toStdString() + ": cannot create the folder");
    const QString part = databasePath + QStringLiteral(".part");
    for (const char* suffix : {"", "-wal", "-shm"})
        QFile::remove(part + QLatin1String(suffix));

    const Parameters parameters;
    const int total = int(std::size(kReferences));
    {
        auto db = ReferenceDatabase::create(part.toStdString());
        int done = 0;
        for (const auto& s : kReferences) {
            if (cancelled && cancelled())
                break;
            if (progress)
                progress(done, total, QString::fromLatin1(s.name));
            std::vector<std::filesystem::path> frames{sample(s.f1)};
            if (s.f2 != nullptr)
                frames.emplace_back(sample(s.f2));
            NewScene scene =
                encodeNewScene(s.name, s.name, frames, {"demo", "opencv-doc"}, parameters);
            scene.notes = "Demo scene from the opencv-doc samples.";
            (void)db.addScene(scene);
            ++done;
        }
    }
    if (cancelled && cancelled()) {
        for (const char* suffix : {"", "-wal", "-shm"})
            QFile::remove(part + QLatin1String(suffix));
        return false;
    }
    if (progress)
        progress(total, total, QString());
    QFile::remove(databasePath);
    if (!QFile::rename(part, databasePath))
        throw Error(ErrorKind::Io, databasePath.toStdString() + ": cannot write the demo database");

    QJsonArray references;
    for (const auto& s : kReferences) {
        QJsonArray frames{QString::fromStdString(sample(s.f1))};
        if (s.f2 != nullptr)
            frames.append(QString::fromStdString(sample(s.f2)));
        references.append(QJsonObject{{QStringLiteral("id"), QString::fromLatin1(s.name)},
                                      {QStringLiteral("frames"), frames}});
    }
    QJsonArray tests;
    for (const auto& t : kTests) {
        QJsonObject o{
            {QStringLiteral("id"), QString::fromLatin1(t.id)},
            {QStringLiteral("frames"), QJsonArray{QString::fromStdString(sample(t.frame))}}};
        o.insert(QStringLiteral("expect"),
                 t.expect != nullptr ? QJsonValue(QString::fromLatin1(t.expect)) : QJsonValue());
        tests.append(o);
    }
    const QJsonObject manifest{
        {QStringLiteral("name"), QStringLiteral("srs-studio demo")},
        {QStringLiteral("kind"), QStringLiteral("recognition")},
        {QStringLiteral("description"),
         QStringLiteral("Tests over the opencv-doc photos against the demo database.")},
        {QStringLiteral("references"), references},
        {QStringLiteral("tests"), tests}};
    QFile out(demoManifestPath(databasePath));
    if (!out.open(QIODevice::WriteOnly))
        throw Error(ErrorKind::Io,
                    out.fileName().toStdString() + ": cannot write the demo manifest");
    out.write(QJsonDocument(manifest).toJson());
    return true;
}

}  // namespace srs::studio
