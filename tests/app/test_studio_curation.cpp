// Curating a reference database in srs-studio, headless: import (one image,
// a folder of pairs by a pattern, a manifest's references) with the "is this
// a new place?" review checked against the core's query; rename, tags,
// notes, place, search and tag filter; delete and undo bringing the scene
// back bit for bit; re-encoding the selection equal to the core's encoding
// and undone; and a kill of the studio in the middle of an import that loses
// no committed scene and leaves none half written.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLabel>
#include <QListView>
#include <QMimeData>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "curation_view.hpp"
#include "demo_database.hpp"
#include "main_window.hpp"
#include "scene_import_job.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/scene_library_model.hpp"
#include "studio_test_support.hpp"

using srs::studio::CurationView;
using srs::studio::MainWindow;
using srs::test::cyanPixels;
using srs::test::output;
using srs::test::saveShot;
namespace {
std::int64_t idOf(const srs::ReferenceDatabase& db, const std::string& name) {
    const auto id = db.findScene(name);
    return id ? *id : -1;
}
}  // namespace

class StudioCurationTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QTemporaryDir settings_;
    QString samples_;
    QString pairs_;  ///< a folder of *_left / *_right pairs

    /// A headless 1280×820 window on a new database `name`, imports under `policy`.
    std::unique_ptr<MainWindow> windowOnNewDatabase(const QString& name,
                                                    CurationView::ImportPolicy policy) {
        auto window = std::make_unique<MainWindow>();
        window->setHeadless(true);
        window->resize(1280, 820);
        window->show();
        if (!window->createDatabase(dir_.filePath(name), false))
            return nullptr;
        window->curation()->setImportPolicy(policy);
        return window;
    }

    /// The same, holding box.png, added as it is.
    std::unique_ptr<MainWindow> windowWithBox(const QString& name) {
        auto window = windowOnNewDatabase(name, CurationView::ImportPolicy::AddAll);
        if (!window || !window->curation()->importFiles({samples_ + QStringLiteral("/box.png")}) ||
            !window->waitUntilIdle(120000) || window->database()->scenes.size() != 1)
            return nullptr;
        return window;
    }

    QString copySample(const QString& from, const QString& to) {
        const QString target = dir_.filePath(to);
        QDir().mkpath(QFileInfo(target).absolutePath());
        QFile::remove(target);
        if (!QFile::copy(samples_ + QLatin1Char('/') + from, target))
            qFatal("cannot copy %s", qPrintable(from));
        return target;
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(settings_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
        samples_ = srs::studio::opencvSamplesDirectory();
        if (!QFileInfo::exists(samples_ + QStringLiteral("/graf1.png")))
            QSKIP("opencv-doc samples absent");
        QVERIFY(dir_.isValid());
        copySample(QStringLiteral("aloeL.jpg"), QStringLiteral("pairs/aloe_left.jpg"));
        copySample(QStringLiteral("aloeR.jpg"), QStringLiteral("pairs/aloe_right.jpg"));
        copySample(QStringLiteral("right.jpg"), QStringLiteral("pairs/books_left.jpg"));
        copySample(QStringLiteral("left.jpg"), QStringLiteral("pairs/books_right.jpg"));
        copySample(QStringLiteral("box.png"), QStringLiteral("pairs/lonely_left.png"));
        pairs_ = dir_.filePath(QStringLiteral("pairs"));
    }

    void importReviewsEveryNewPlace() {
        MainWindow window;
        window.setHeadless(true);
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QString path = dir_.filePath(QStringLiteral("curated.srsdb"));
        QVERIFY2(window.createDatabase(path, false), qPrintable(window.lastError()));
        QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::CurationTab));
        auto* curation = window.curation();
        QCOMPARE(curation->visibleCount(), 0);
        QVERIFY(!window.createDatabase(path, false));  // never overwrites
        QVERIFY(window.lastError().contains(path));

        // one image: examined, reviewed (an empty database: a new place), added
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/box.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(curation->reviewing());
        QCOMPARE(int(curation->reviewCandidates().size()), 1);
        QVERIFY(curation->reviewCandidates()[0].add);
        QVERIFY(curation->reviewTable()->item(0, 4)->text().contains(QStringLiteral("empty")));
        curation->commitReview();
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(!curation->reviewing());
        QCOMPARE(int(window.database()->scenes.size()), 1);
        QCOMPARE(curation->model()->rowCount(), 1);

        // a folder by pattern: aloe and books are pairs, lonely has no f2
        QVERIFY(curation->importFolder(pairs_, {"*_left.*", "*_right.*"}));
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(int(curation->reviewCandidates().size()), 2);
        curation->commitReview();
        QVERIFY(window.waitUntilIdle(120000));
        {
            const auto db = srs::ReferenceDatabase::open(path.toStdString());
            QCOMPARE(int(db.sceneCount()), 3);
            const auto aloe = db.scene(idOf(db, "aloe"));
            QCOMPARE(int(aloe.summary.framePaths.size()), 2);
            QVERIFY(aloe.cell.hasDepth);
            QVERIFY(!aloe.thumbnailPng.empty());
            QVERIFY(db.findScene("books").has_value());
            QVERIFY(!db.findScene("lonely").has_value());
        }
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/graf1.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        curation->commitReview();
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(int(window.database()->scenes.size()), 4);
        saveShot(window, QStringLiteral("curation_grid.png"));

        // "is this a new place?": graf3 shows the place of graf1
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/graf3.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(curation->reviewing());
        const auto& c = curation->reviewCandidates()[0];
        // the core on the same input says the same
        const srs::Parameters parameters = window.database()->parameters(0);
        const auto cell =
            srs::encodeScene(
                srs::loadSceneCapture((samples_ + QStringLiteral("/graf3.png")).toStdString()),
                parameters)
                .cell;
        const auto core = srs::queryScene(cell, window.database()->references(), parameters, {}, 0);
        QVERIFY(core.trace.accepted());
        QCOMPARE(QString::fromStdString(core.trace.match()->referenceId), QStringLiteral("graf1"));
        QVERIFY(c.matchesExisting);
        QCOMPARE(QString::fromStdString(c.matchedReference), QStringLiteral("graf1"));
        QCOMPARE(c.trace.dT, core.trace.dT);
        QVERIFY(!c.add);  // not added unless the user checks it
        QVERIFY(curation->reviewTable()->item(0, 4)->text().contains(QStringLiteral("graf1")));
        QCOMPARE(curation->reviewTable()->item(0, 0)->checkState(), Qt::Unchecked);
        // the match is shown: graf3 beside graf1 with cyan correspondence lines
        const QImage match = curation->reviewMatchView()->image();
        QVERIFY(match.width() > 1000);  // two frames side by side
        QVERIFY2(cyanPixels(match) > 50, "no correspondences drawn");
        saveShot(window, QStringLiteral("curation_review.png"));
        curation->discardReview();
        QCOMPARE(int(window.database()->scenes.size()), 4);  // nothing added

        // a negative is a new place, checked by default; a name clash is renamed
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/baboon.jpg")}));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(!curation->reviewCandidates()[0].matchesExisting);
        QVERIFY(curation->reviewCandidates()[0].add);
        curation->discardReview();
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/box.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(QString::fromStdString(curation->reviewCandidates()[0].name),
                 QStringLiteral("box-2"));
        curation->discardReview();

        // bad input: named, nothing changes
        QVERIFY(!curation->importFiles({QStringLiteral("/nonexistent/a.png"),
                                        QStringLiteral("b.png"), QStringLiteral("c.png")}));
        QVERIFY(!curation->importFolder(QStringLiteral("/nonexistent/folder"), {"*.png", ""}));
        QVERIFY(curation->lastError().contains(QStringLiteral("/nonexistent/folder")));
        QVERIFY(curation->importFiles({QStringLiteral("/nonexistent/a.png")}));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(QString::fromStdString(curation->reviewCandidates()[0].error)
                    .contains(QStringLiteral("/nonexistent/a.png")));
        QVERIFY(!curation->reviewCandidates()[0].add);
        curation->commitReview();  // nothing to add
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(int(window.database()->scenes.size()), 4);

        // a manifest's references, into another new database
        const QString second = dir_.filePath(QStringLiteral("from_manifest.srsdb"));
        QVERIFY(window.createDatabase(second, false));
        const QString demoDb = dir_.filePath(QStringLiteral("demo.srsdb"));
        QVERIFY(srs::studio::buildDemoDatabase(demoDb));
        curation->setImportPolicy(CurationView::ImportPolicy::AddNewPlaces);
        QVERIFY(curation->importManifest(srs::studio::demoManifestPath(demoDb)));
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(int(window.database()->scenes.size()), srs::studio::demoSceneCount());
        QVERIFY(!curation->importManifest(dir_.filePath(QStringLiteral("nope.json"))));
        QVERIFY(curation->lastError().contains(QStringLiteral("nope.json")));
    }

    void everyEditIsUndoable() {
        const QString path = dir_.filePath(QStringLiteral("edits.srsdb"));
        const auto owned =
            windowOnNewDatabase(QStringLiteral("edits.srsdb"), CurationView::ImportPolicy::AddAll);
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        QVERIFY(curation->importFolder(pairs_, {"*_left.*", "*_right.*"}));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/box.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(curation->model()->rowCount(), 3);
        auto* stack = curation->undoStack();
        QVERIFY(stack);
        QCOMPARE(stack->count(), 2);  // the two imports
        auto db = [&] { return srs::ReferenceDatabase::open(path.toStdString()); };
        const std::int64_t box = idOf(db(), "box");

        // rename, undo, redo — in the database and in the view
        QVERIFY(curation->renameScene(box, QStringLiteral("box_on_floor")));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(db().findScene("box_on_floor").has_value());
        QVERIFY(curation->model()->rowOf(box) >= 0);
        QCOMPARE(curation->model()->entries()[std::size_t(curation->model()->rowOf(box))].name,
                 QStringLiteral("box_on_floor"));
        QVERIFY(!curation->renameScene(box, QStringLiteral("aloe")));  // taken: refused, named
        QVERIFY(window.waitUntilIdle(60000));                          // the views re-read it
        QVERIFY(curation->lastError().contains(QStringLiteral("aloe")));
        curation->setLibraryLayout(CurationView::Layout::List);
        QVERIFY(curation->listView()->isVisible());
        saveShot(window, QStringLiteral("curation_renamed.png"));
        stack->undo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(db().findScene("box").has_value());
        QVERIFY(!db().findScene("box_on_floor").has_value());
        saveShot(window, QStringLiteral("curation_undone.png"));
        stack->redo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(db().findScene("box_on_floor").has_value());
        stack->undo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it

        // tags, notes, place; the search and the tag filter
        QVERIFY(curation->setSceneTags(box, QStringLiteral("indoor, toy, indoor")));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QCOMPARE(db().scene(box).summary.tags, (std::vector<std::string>{"indoor", "toy"}));
        QVERIFY(curation->setSceneNotes(box, QStringLiteral("on the floor")));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(curation->setScenePlace(box, QStringLiteral("lab")));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QCOMPARE(db().scene(box).summary.place, std::string("lab"));
        curation->setTagFilter(QStringLiteral("toy"));
        QCOMPARE(curation->visibleCount(), 1);
        curation->setTagFilter(QString());
        curation->setSearchText(QStringLiteral("ALO"));
        QCOMPARE(curation->visibleCount(), 1);
        curation->setSearchText(QStringLiteral("floor"));  // the notes
        QCOMPARE(curation->visibleCount(), 1);
        curation->setSearchText(QString());
        QCOMPARE(curation->visibleCount(), 3);
        stack->undo();                         // place
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        stack->undo();                         // notes
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QCOMPARE(db().scene(box).summary.place, std::string("box"));
        QCOMPARE(db().scene(box).summary.notes, std::string());
        QCOMPARE(db().scene(box).summary.tags.size(), std::size_t(2));

        // rename aloe, delete it, undo both: it comes back whole, under its name
        std::int64_t aloe = idOf(db(), "aloe");
        const auto before = db().scene(aloe);
        QVERIFY(curation->renameScene(aloe, QStringLiteral("aloe_vera")));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(curation->removeScenes({aloe}));
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QCOMPARE(int(db().sceneCount()), 2);
        QCOMPARE(curation->model()->rowCount(), 2);
        // a new scene may now take the freed id; the undo must not touch it
        curation->setImportPolicy(CurationView::ImportPolicy::AddAll);
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/graf1.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        stack->undo();                         // the graf1 import
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        stack->undo();                         // the removal
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        stack->undo();                         // the rename
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QCOMPARE(int(db().sceneCount()), 3);
        QVERIFY(!db().findScene("graf1").has_value());
        aloe = idOf(db(), "aloe");
        QVERIFY(aloe >= 0);
        const auto after = db().scene(aloe);
        QVERIFY(srs::identical(after.cell, before.cell));
        QCOMPARE(after.summary.framePaths, before.summary.framePaths);
        QCOMPARE(after.summary.tags, before.summary.tags);
        QCOMPARE(after.thumbnailPng, before.thumbnailPng);
        QCOMPARE(after.parametersJson, before.parametersJson);
        // redo all three, then undo the import and the removal again
        stack->redo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        stack->redo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(!db().findScene("aloe_vera").has_value());
        stack->redo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(db().findScene("graf1").has_value());
        stack->undo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        stack->undo();
        QVERIFY(window.waitUntilIdle(60000));  // the views re-read it
        QVERIFY(db().findScene("aloe_vera").has_value());
        QVERIFY(!db().findScene("graf1").has_value());
    }

    /// After an edit the database is read again in the background: the views
    /// keep the previous one until it is read, and a reload asked for while one
    /// runs follows it, so the views end on the latest edit.
    void reloadRunsInTheBackgroundAndFollowsTheLatestEdit() {
        const QString path = dir_.filePath(QStringLiteral("reload.srsdb"));
        const auto owned = windowWithBox(QStringLiteral("reload.srsdb"));
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        const auto before = window.database();
        QCOMPARE(int(before->scenes.size()), 1);
        const std::int64_t box = before->scenes.front().id;
        // two edits from outside the window, a reload asked after each
        srs::ReferenceDatabase::open(path.toStdString()).renameScene(box, "first");
        QVERIFY(window.reloadDatabase());
        QVERIFY(window.busy());
        QCOMPARE(window.database(), before);  // not replaced until it has been read
        QCOMPARE(curation->model()->entries().front().name, QStringLiteral("box"));
        srs::ReferenceDatabase::open(path.toStdString()).renameScene(box, "second");
        QVERIFY(window.reloadDatabase());
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(!window.busy());
        QCOMPARE(window.database()->scenes.front().name, std::string("second"));
        QCOMPARE(curation->model()->entries().front().name, QStringLiteral("second"));
        QCOMPARE(int(window.database()->references().size()), 1);
        QCOMPARE(window.database()->references().front().id, std::string("second"));
        // a database that can no longer be read: a message naming it, the previous one kept
        const auto last = window.database();
        QFile::remove(path);
        QVERIFY(window.reloadDatabase());
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(window.database(), last);
        QVERIFY2(window.lastError().contains(path), qPrintable(window.lastError()));
    }

    /// An edit reads only the scenes it changed again (StudioDatabase's incremental
    /// update): after each edit the window's database equals one read afresh from the
    /// file (summaries, Scene cells, thumbnails), while an unchanged scene's cached
    /// thumbnail is the very image read before (the same QImage data, not a re-read).
    // Issue 15: a database made with the real-photo profile (decision.calibrated) has its
    // stored decision calibration brought up to date right after an edit, on a worker with
    // the status bar's progress (recalibrateDatabase, core/session). Its comparisons then
    // name the renamed scene and equal the core's calibration of the database as it is.
    void anEditRecalibratesADatabaseMadeWithTheRealPhotoProfile() {
        const QString path = dir_.filePath(QStringLiteral("calibrated.srsdb"));
        srs::Parameters p =
            srs::loadParameters(SRS_SOURCE_DIR "/resources/params/real_photos.json");
        p.features.threads = 1;
        {
            auto db = srs::ReferenceDatabase::create(path.toStdString());
            for (const char* name : {"graf1.png", "box.png", "home.jpg"})
                db.addScene(srs::encodeNewScene(
                    name, name, {(samples_ + QLatin1Char('/') + QLatin1String(name)).toStdString()},
                    {}, p));
        }
        auto db = [&] { return srs::ReferenceDatabase::open(path.toStdString()); };
        const std::uint64_t hash = srs::calibrationHash(p);
        QVERIFY(!db().calibration(hash).has_value());
        MainWindow window;
        window.setHeadless(true);
        window.resize(1280, 820);
        window.show();
        QVERIFY(window.openDatabase(path, false));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(!db().calibration(hash).has_value());  // opening alone does not calibrate
        auto* curation = window.curation();
        QVERIFY(curation->renameScene(idOf(db(), "box.png"), QStringLiteral("box_on_floor")));
        QVERIFY(window.waitUntilIdle(120000));
        const QString status = window.statusLabel()->text();
        QVERIFY2(status.contains(QStringLiteral("up to date: 6 comparisons, 0 of them reused")),
                 qPrintable(status));
        QVERIFY(!window.progressBar()->isVisible());
        const auto stored = db().calibration(hash);
        QVERIFY(stored.has_value());
        const auto c = srs::calibrationFromJson(*stored, "stored");
        QCOMPARE(c.comparisons.size(), std::size_t(6));
        const auto direct = srs::calibrateDecision(srs::loadReferences(db()), p, 1);
        QCOMPARE(direct.comparisons.size(), c.comparisons.size());
        bool renamed = false;
        for (const auto& x : c.comparisons) {
            QVERIFY(x.test != "box.png" && x.reference != "box.png");
            renamed = renamed || x.test == "box_on_floor" || x.reference == "box_on_floor";
            bool found = false;
            for (const auto& y : direct.comparisons)
                if (y.test == x.test && y.reference == x.reference) {
                    QCOMPARE(y.gc, x.gc);
                    found = true;
                }
            QVERIFY2(found, (x.test + " against " + x.reference).c_str());
        }
        QVERIFY(renamed);
    }

    void anEditReadsOnlyTheChangedScenesAgain() {
        const QString path = dir_.filePath(QStringLiteral("incremental.srsdb"));
        const auto owned = windowWithBox(QStringLiteral("incremental.srsdb"));
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        for (const char* f : {"graf1.png", "fruits.jpg"}) {
            QVERIFY(curation->importFiles({samples_ + QLatin1Char('/') + QLatin1String(f)}));
            QVERIFY(window.waitUntilIdle(120000));
        }
        QCOMPARE(int(window.database()->scenes.size()), 3);
        const auto sameAsFresh = [&](const srs::studio::StudioDatabase& d) {
            const srs::studio::StudioDatabase fresh(path);
            QCOMPARE(d.scenes.size(), fresh.scenes.size());
            for (std::size_t i = 0; i < d.scenes.size(); ++i) {
                const auto &a = d.scenes[i], &b = fresh.scenes[i];
                QCOMPARE(a.id, b.id);
                QCOMPARE(a.name, b.name);
                QCOMPARE(a.place, b.place);
                QCOMPARE(a.tags, b.tags);
                QCOMPARE(a.notes, b.notes);
                QCOMPARE(a.created, b.created);
                QCOMPARE(a.keypoints, b.keypoints);
                QCOMPARE(a.parametersHash, b.parametersHash);
                QCOMPARE(d.thumbnail(int(i)), fresh.thumbnail(int(i)));
                QCOMPARE(d.references()[i].id, fresh.references()[i].id);
                QCOMPARE(d.references()[i].place, fresh.references()[i].place);
                QVERIFY(srs::identical(d.references()[i].cell, fresh.references()[i].cell));
            }
        };
        const auto start = window.database();
        const std::int64_t box = start->scenes[0].id, graf = start->scenes[1].id,
                           fruits = start->scenes[2].id;
        const qint64 fruitsThumbnail = start->thumbnail(2).cacheKey();
        (void)start->references();  // the cells read once
        QVERIFY(curation->renameScene(box, QStringLiteral("box renamed")));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(window.database() != start);
        sameAsFresh(*window.database());
        QCOMPARE(window.database()->thumbnail(2).cacheKey(), fruitsThumbnail);
        QVERIFY(curation->setSceneTags(graf, QStringLiteral("wall, painted")));
        QVERIFY(window.waitUntilIdle(60000));
        sameAsFresh(*window.database());
        QVERIFY(curation->removeScenes({graf}));
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(int(window.database()->scenes.size()), 2);
        sameAsFresh(*window.database());
        QCOMPARE(window.database()->thumbnail(1).cacheKey(), fruitsThumbnail);
        curation->undoStack()->undo();  // graf comes back under its id
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(int(window.database()->scenes.size()), 3);
        QCOMPARE(window.database()->scenes[1].id, graf);
        sameAsFresh(*window.database());
        QCOMPARE(window.database()->thumbnail(2).cacheKey(), fruitsThumbnail);
        QCOMPARE(window.database()->scenes[2].id, fruits);
        // the curation view shows the edits
        QCOMPARE(curation->model()->entries().front().name, QStringLiteral("box renamed"));
    }

    /// Dropping onto the library imports: drag events carrying local files are
    /// accepted (others not); images, a folder (its pattern found) and a
    /// manifest each make their import; anything else is refused, named.
    void dropImportsImagesAFolderOrAManifest() {
        using srs::studio::importItemsFromDrop;
        // what each drop asks for (no window needed)
        {
            const QString left = pairs_ + QStringLiteral("/aloe_left.jpg");
            const QString right = pairs_ + QStringLiteral("/aloe_right.jpg");
            const auto pair = importItemsFromDrop({right, left});  // dropped in either order
            QCOMPARE(int(pair.items.size()), 1);
            QCOMPARE(pair.items[0].name, std::string("aloe_left"));
            QCOMPARE(pair.items[0].frames.size(), std::size_t(2));
            QCOMPARE(QString::fromStdString(pair.items[0].frames[0].string()), left);  // f1
            const auto three = importItemsFromDrop({samples_ + QStringLiteral("/graf3.png"),
                                                    samples_ + QStringLiteral("/box.png"),
                                                    samples_ + QStringLiteral("/graf1.png")});
            QCOMPARE(int(three.items.size()), 3);  // one single-frame scene each, by name
            QCOMPARE(three.items[0].name, std::string("box"));
            QCOMPARE(three.items[2].name, std::string("graf3"));
            for (const auto& item : three.items)
                QCOMPARE(item.frames.size(), std::size_t(1));
            const auto folder = importItemsFromDrop({pairs_});  // *_left / *_right found
            QCOMPARE(int(folder.items.size()), 2);
            QCOMPARE(folder.items[0].name, std::string("aloe"));
            QCOMPARE(folder.items[1].name, std::string("books"));
            QVERIFY(folder.skipped.join(QLatin1Char(' ')).contains(QStringLiteral("lonely")));
            const QString manifest = dir_.filePath(QStringLiteral("drop_manifest.json"));
            QFile m(manifest);
            QVERIFY(m.open(QIODevice::WriteOnly));
            m.write(QStringLiteral(R"({"name": "drop", "kind": "recognition",
                "references": [{"id": "boxref", "place": "lab", "frames": ["%1/box.png"]}],
                "tests": [{"id": "t", "frames": ["%1/graf1.png"], "expect": null}]})")
                        .arg(samples_)
                        .toUtf8());
            m.close();
            const auto references = importItemsFromDrop({manifest});  // its references
            QCOMPARE(int(references.items.size()), 1);
            QCOMPARE(references.items[0].name, std::string("boxref"));
            QCOMPARE(references.items[0].place, std::string("lab"));
            const QString notes = dir_.filePath(QStringLiteral("notes.txt"));
            QFile f(notes);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("not an image");
            f.close();
            // (what is dropped, the path the error must name)
            const std::vector<std::pair<QStringList, QString>> bad{
                {{notes}, notes},
                {{left, pairs_}, pairs_},  // a folder with a file
                {{dir_.filePath(QStringLiteral("missing.png"))},
                 dir_.filePath(QStringLiteral("missing.png"))}};
            for (const auto& [paths, named] : bad) {
                try {
                    (void)importItemsFromDrop(paths);
                    QFAIL(qPrintable(paths.join(QLatin1Char(' ')) + QStringLiteral(": accepted")));
                } catch (const srs::Error& e) {
                    QVERIFY2(QString::fromUtf8(e.what()).contains(named), e.what());
                }
            }
        }
        // through the window's drag-and-drop events
        const QString path = dir_.filePath(QStringLiteral("drop.srsdb"));
        const auto owned =
            windowOnNewDatabase(QStringLiteral("drop.srsdb"), CurationView::ImportPolicy::AddAll);
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        auto mime = [](const QList<QUrl>& urls) {
            auto* m = new QMimeData;
            m->setUrls(urls);
            return m;
        };
        auto drop = [&](QMimeData* m) {
            QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, m, Qt::LeftButton,
                                  Qt::NoModifier);
            QCoreApplication::sendEvent(curation, &enter);
            const bool accepted = enter.isAccepted();
            if (accepted) {
                QDropEvent event(QPointF(10, 10), Qt::CopyAction, m, Qt::LeftButton,
                                 Qt::NoModifier);
                QCoreApplication::sendEvent(curation, &event);
            }
            delete m;
            return accepted;
        };
        QVERIFY(!drop(mime({QUrl(QStringLiteral("https://example.org/box.png"))})));
        QVERIFY(drop(mime({QUrl::fromLocalFile(samples_ + QStringLiteral("/box.png"))})));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(drop(mime({QUrl::fromLocalFile(pairs_)})));
        QVERIFY(window.waitUntilIdle(120000));
        const auto db = srs::ReferenceDatabase::open(path.toStdString());
        QCOMPARE(int(db.sceneCount()), 3);
        QVERIFY(db.findScene("box").has_value());
        QCOMPARE(db.scene(idOf(db, "aloe")).summary.framePaths.size(), std::size_t(2));
        QVERIFY(db.findScene("books").has_value());
        QCOMPARE(int(window.database()->scenes.size()), 3);
        // a refused drop: named, nothing added
        QVERIFY(drop(mime({QUrl::fromLocalFile(dir_.filePath(QStringLiteral("notes.txt")))})));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY2(curation->lastError().contains(QStringLiteral("notes.txt")),
                 qPrintable(curation->lastError()));
        QCOMPARE(int(srs::ReferenceDatabase::open(path.toStdString()).sceneCount()), 3);
    }

    /// One import holding two photos of a place the database does not have:
    /// the second is compared with the first too (the SRS accepts graf1 for
    /// graf3, as importReviewsEveryNewPlace shows with graf1 in the database),
    /// so it is unchecked and shown beside it; the core says the same.
    void importsAreComparedWithEachOther() {
        const QString path = dir_.filePath(QStringLiteral("together.srsdb"));
        const auto owned = windowOnNewDatabase(QStringLiteral("together.srsdb"),
                                               CurationView::ImportPolicy::Review);
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        QVERIFY(curation->importDropped({samples_ + QStringLiteral("/graf1.png"),
                                         samples_ + QStringLiteral("/box.png"),
                                         samples_ + QStringLiteral("/graf3.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(curation->reviewing());
        const auto& c = curation->reviewCandidates();
        QCOMPARE(int(c.size()), 3);  // by name: box, graf1, graf3
        QCOMPARE(c[0].name, std::string("box"));
        QVERIFY(c[0].add && c[1].add);  // new places
        QCOMPARE(c[1].name, std::string("graf1"));
        QVERIFY(!c[1].matchesExisting);  // box is not graf1's place
        QCOMPARE(c[2].name, std::string("graf3"));
        QVERIFY(c[2].matchesExisting);
        QCOMPARE(c[2].matchedCandidate, 1);
        QCOMPARE(c[2].matchedIndex, -1);
        QCOMPARE(QString::fromStdString(c[2].matchedReference), QStringLiteral("graf1"));
        QVERIFY(!c[2].add);
        // the core: graf3 against box and graf1 encoded the same way
        const srs::Parameters parameters;
        auto encode = [&](const char* name) {
            return srs::encodeScene(
                       srs::loadSceneCapture(
                           (samples_ + QLatin1Char('/') + QLatin1String(name)).toStdString()),
                       parameters)
                .cell;
        };
        const std::vector<srs::ReferenceScene> refs{{"box", "box", encode("box.png")},
                                                    {"graf1", "graf1", encode("graf1.png")}};
        const auto core = srs::queryScene(encode("graf3.png"), refs, parameters, {}, 0);
        QVERIFY(core.trace.accepted());
        QCOMPARE(QString::fromStdString(core.trace.match()->referenceId), QStringLiteral("graf1"));
        QCOMPARE(c[2].trace.dT, core.trace.dT);
        QVERIFY(curation->reviewTable()->item(2, 4)->text().contains(QStringLiteral("above")));
        QCOMPARE(curation->reviewTable()->item(2, 0)->checkState(), Qt::Unchecked);
        // shown first (the first match), beside graf1 with its correspondences
        const QImage match = curation->reviewMatchView()->image();
        QVERIFY(match.width() > 1000);
        QVERIFY2(cyanPixels(match) > 50, "no correspondences drawn");
        curation->commitReview();
        QVERIFY(window.waitUntilIdle(120000));
        const auto db = srs::ReferenceDatabase::open(path.toStdString());
        QCOMPARE(int(db.sceneCount()), 2);
        QVERIFY(!db.findScene("graf3").has_value());
    }

    void reencodingTheSelectionIsTheCoresAndUndoable() {
        const QString path = dir_.filePath(QStringLiteral("reencode.srsdb"));
        const auto owned = windowWithBox(QStringLiteral("reencode.srsdb"));
        QVERIFY(owned);
        MainWindow& window = *owned;
        auto* curation = window.curation();
        const std::int64_t box = window.database()->scenes.front().id;
        const auto original = srs::ReferenceDatabase::open(path.toStdString()).scene(box);
        srs::Parameters stricter;
        stricter.features.surfHessianThreshold =
            4 * srs::Parameters{}.features.surfHessianThreshold;
        curation->select({box});
        QCOMPARE(curation->selectedIds(), (std::vector<std::int64_t>{box}));
        QVERIFY(curation->reencodeScenes(curation->selectedIds(), stricter));
        QVERIFY(curation->busy());
        QVERIFY(window.waitUntilIdle(120000));
        const auto reencoded = srs::ReferenceDatabase::open(path.toStdString()).scene(box);
        const auto core =
            srs::encodeScene(
                srs::loadSceneCapture((samples_ + QStringLiteral("/box.png")).toStdString()),
                stricter)
                .cell;
        QVERIFY(srs::identical(reencoded.cell, core));
        QCOMPARE(reencoded.parametersJson, srs::toJson(stricter, -1));
        // a stricter Hessian threshold keeps a subset of the keypoints
        QVERIFY(reencoded.cell.keypointCount() < original.cell.keypointCount());
        // every scene of the database, re-encoded: its own parameters are the new ones
        const auto stored = srs::ReferenceDatabase::open(path.toStdString()).storedParameters();
        QVERIFY(stored.has_value());
        QCOMPARE(stored->encodingHash, srs::encodingHash(stricter));
        QVERIFY2(stored->profile.find("re-encoded in the studio") != std::string::npos,
                 stored->profile.c_str());
        QCOMPARE(window.database()->databaseParameters().parameters.features.surfHessianThreshold,
                 stricter.features.surfHessianThreshold);
        curation->undoStack()->undo();
        const auto back = srs::ReferenceDatabase::open(path.toStdString()).scene(box);
        QVERIFY(srs::identical(back.cell, original.cell));
        QCOMPARE(back.parametersJson, original.parametersJson);
        QCOMPARE(srs::ReferenceDatabase::open(path.toStdString()).storedParameters()->encodingHash,
                 srs::encodingHash(srs::Parameters{}));  // the undo brings them back too
        // cancelled: nothing changes
        QVERIFY(curation->reencodeScenes({box}, stricter));
        curation->cancel();
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(srs::identical(srs::ReferenceDatabase::open(path.toStdString()).scene(box).cell,
                               original.cell) ||
                curation->undoStack()->count() == 2);  // it may have finished before the cancel
        // one scene of two with another encoding: refused, naming the key (never a mix)
        if (srs::ReferenceDatabase::open(path.toStdString()).scene(box).summary.parametersHash !=
            original.summary.parametersHash)
            curation->undoStack()->undo();  // the re-encoding finished before the cancel
        QVERIFY(curation->importFiles({samples_ + QStringLiteral("/graf1.png")}));
        QVERIFY(window.waitUntilIdle(120000));
        QTRY_COMPARE_WITH_TIMEOUT(
            int(srs::ReferenceDatabase::open(path.toStdString()).sceneCount()), 2, 60000);
        QVERIFY(!curation->reencodeScenes({box}, stricter));
        QVERIFY2(curation->lastError().contains(QStringLiteral("features.surf_hessian_threshold")),
                 qPrintable(curation->lastError()));
        QVERIFY(!curation->busy());
        QCOMPARE(srs::ReferenceDatabase::open(path.toStdString()).scene(box).summary.parametersHash,
                 original.summary.parametersHash);
    }

    /// srs-studio --new-db X --import FOLDER, killed (SIGKILL) after its second
    /// commit: every scene it reported committed is there, whole; no other.
    void killDuringImportLosesNothingCommitted() {
        const QString folder = dir_.filePath(QStringLiteral("many"));
        QDir().mkpath(folder);
        const int n = 12;
        for (int i = 0; i < n; ++i) {
            const QString stem = QStringLiteral("many/s%1").arg(i, 2, 10, QLatin1Char('0'));
            copySample(QStringLiteral("aloeL.jpg"), stem + QStringLiteral("_left.jpg"));
            copySample(QStringLiteral("aloeR.jpg"), stem + QStringLiteral("_right.jpg"));
        }
        const QString path = dir_.filePath(QStringLiteral("killed.srsdb"));
        QProcess studio;
        studio.setProcessChannelMode(QProcess::SeparateChannels);
        studio.start(
            QStringLiteral(SRS_STUDIO_PATH),
            {QStringLiteral("--new-db"), path, QStringLiteral("--import"), folder,
             QStringLiteral("--screenshot"), output(QStringLiteral("curation_killed.png"))});
        QVERIFY(studio.waitForStarted());
        QStringList committed;
        QByteArray buffer;
        QElapsedTimer clock;
        clock.start();
        while (committed.size() < 2 && clock.elapsed() < 120000 &&
               studio.state() == QProcess::Running) {
            studio.waitForReadyRead(100);
            buffer += studio.readAllStandardError();
            int eol;
            while ((eol = int(buffer.indexOf('\n'))) >= 0) {
                const QString line = QString::fromUtf8(buffer.left(eol));
                buffer.remove(0, eol + 1);
                const int at = int(line.indexOf(QStringLiteral(" committed ")));
                if (at >= 0)
                    committed << line.mid(at + 11).trimmed();
            }
        }
        QVERIFY2(studio.state() == QProcess::Running, "the import ended before the kill");
        studio.kill();
        QVERIFY(studio.waitForFinished(10000));
        QCOMPARE(committed.size(), 2);
        // the database opens (integrity checked) and holds every reported scene, whole
        const auto db = srs::ReferenceDatabase::open(path.toStdString());
        const auto scenes = db.listScenes();
        QVERIFY(int(scenes.size()) >= committed.size());
        QVERIFY(int(scenes.size()) < n);  // killed in the middle
        const auto reference = srs::encodeScene(
            srs::loadSceneCapture((folder + QStringLiteral("/s00_left.jpg")).toStdString(),
                                  (folder + QStringLiteral("/s00_right.jpg")).toStdString()),
            srs::Parameters{});
        for (const QString& name : committed)
            QVERIFY2(db.findScene(name.toStdString()).has_value(), qPrintable(name));
        for (const auto& s : scenes) {
            const auto record = db.scene(s.id);  // every row reads back completely
            QVERIFY2(srs::identical(record.cell, reference.cell), s.name.c_str());
            QVERIFY(!record.thumbnailPng.empty());
        }
        qInfo("killed after %d reported commits: %d scenes in the database", int(committed.size()),
              int(scenes.size()));
    }
};

QTEST_MAIN(StudioCurationTest)
#include "test_studio_curation.moc"
