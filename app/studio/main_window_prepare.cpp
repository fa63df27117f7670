// MainWindow::prepareView and its parts: a view shown with a scene and computed, for
// headless use (--view, --screenshot) and the tests; one function per view.
#include "main_window.hpp"

#include <QFileInfo>
#include <QStringList>
#include <exception>

#include "curation_view.hpp"
#include "demo_database.hpp"
#include "inspector_view.hpp"
#include "query_view.hpp"
#include "scene3d_view.hpp"
#include "srs/evaluation/manifest.hpp"
#include "stepper_view.hpp"

namespace srs::studio {

namespace {

/// The frames of test `id` of the recognition manifest at `testsPath` (the first test when
/// `id` is empty; none when no test has that id). Throws srs::Error for a bad manifest.
QStringList testFrames(const QString& testsPath, const QString& id) {
    QStringList frames;
    for (const auto& t : readRecognitionManifest(testsPath.toStdString()).tests)
        if (id.isEmpty() || QString::fromStdString(t.id) == id) {
            for (const auto& f : t.frames)
                frames << QString::fromStdString(f.string());
            break;
        }
    return frames;
}

}  // namespace

bool MainWindow::failPreparing(const QString& message) {
    lastError_ = message;
    setStatus(message);
    return false;
}

bool MainWindow::prepareView(const QString& view, const QString& scene, const QString& testsPath,
                             const QString& candidate, int timeoutMs) {
    headless_ = true;
    lastError_.clear();
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out building the database"));
    if (!lastError_.isEmpty() && !database_)
        return false;  // the demo build failed
    if (!showView(view))
        return false;
    const QString v = view.toLower();
    if (v == QLatin1String("decision"))
        return true;
    if (!database_)
        return failPreparing(tr("no reference database is open (--db FILE)"));
    lastError_.clear();
    if (v == QLatin1String("scene3d"))
        return prepareScene3d(scene, candidate, timeoutMs);
    if (v == QLatin1String("curation"))
        return prepareCuration(scene);
    if (v == QLatin1String("inspector"))
        return prepareInspector(scene, testsPath, timeoutMs);
    if (v == QLatin1String("query"))
        return prepareQuery(scene, testsPath, timeoutMs);
    return prepareStepper(scene, testsPath, timeoutMs);
}

bool MainWindow::prepareScene3d(const QString& scene, const QString& candidate, int timeoutMs) {
    const QString name = scene.isEmpty() && !database_->scenes.empty()
                             ? QString::fromStdString(database_->scenes.front().name)
                             : scene;
    if (!scene3d_->showScene(name, candidate))
        return failPreparing(scene3d_->lastError());
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out comparing %1 with %2").arg(name, candidate));
    return scene3d_->lastError().isEmpty() || failPreparing(scene3d_->lastError());
}

bool MainWindow::prepareCuration(const QString& scene) {
    if (!scene.isEmpty()) {
        const int index = database_->indexOf(scene);
        if (index < 0)
            return failPreparing(
                tr("%1: no scene \"%2\" in the database").arg(database_->path, scene));
        curation_->select({database_->scenes[std::size_t(index)].id});
    }
    return true;
}

bool MainWindow::prepareInspector(const QString& scene, const QString& testsPath, int timeoutMs) {
    const QString name =
        scene.isEmpty()
            ? QString::fromStdString(database_->scenes.empty() ? std::string()
                                                               : database_->scenes.front().name)
            : scene;
    if (database_->indexOf(name) < 0 && !testsPath.isEmpty()) {  // a test scene by its id
        QStringList frames;
        try {
            frames = testFrames(testsPath, name);
        } catch (const std::exception& e) {
            return failPreparing(QString::fromStdString(e.what()));
        }
        if (frames.isEmpty())
            return failPreparing(
                tr("no scene \"%1\" in the database or in %2").arg(name, testsPath));
        if (!inspectImages(frames, tr("test %1").arg(name)))
            return failPreparing(lastError_);
    } else if (!inspector_->inspect(name)) {
        return failPreparing(tr("%1: no scene \"%2\" in the database").arg(database_->path, name));
    }
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out encoding %1").arg(name));
    return inspector_->lastError().isEmpty() || failPreparing(inspector_->lastError());
}

bool MainWindow::prepareQuery(const QString& scene, const QString& testsPath, int timeoutMs) {
    QStringList frames;  // a test of --tests by name, else a reference's own frames
    if (!testsPath.isEmpty()) {
        try {
            frames = testFrames(testsPath, scene);
        } catch (const std::exception& e) {
            return failPreparing(QString::fromStdString(e.what()));
        }
    }
    if (frames.isEmpty() && !scene.isEmpty()) {
        const int index = database_->indexOf(scene);
        if (index >= 0)
            for (const auto& f : database_->scenes[index].framePaths)
                frames << QString::fromStdString(f);
    }
    if (frames.isEmpty())
        return failPreparing(
            tr("no test scene \"%1\" (--scene names a test of --tests, or a reference)")
                .arg(scene));
    query_->query(frames[0], frames.size() > 1 ? frames[1] : QString());
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out querying %1").arg(frames[0]));
    return query_->lastError().isEmpty() || failPreparing(query_->lastError());
}

bool MainWindow::prepareStepper(const QString& scene, const QString& testsPath, int timeoutMs) {
    const QString manifest = testsPath.isEmpty() ? demoManifestPath(database_->path) : testsPath;
    if (!stepper_->openManifest(manifest))
        return failPreparing(stepper_->lastError());
    tabs_->setCurrentIndex(StepperTab);
    if (!waitUntilIdle(timeoutMs))
        return failPreparing(tr("timed out deciding %1").arg(manifest));
    if (!scene.isEmpty() && !stepper_->setCurrent(scene))
        return failPreparing(tr("%1: no test \"%2\"").arg(manifest, scene));
    return true;
}

}  // namespace srs::studio
