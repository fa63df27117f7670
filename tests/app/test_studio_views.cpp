// srs-studio's views headless on the demo database (built here from the
// opencv-doc photos): the main window, the inspector on a demo scene, the
// query view with a decision equal to the core's, the decision stepper and
// its re-decisions, bad input reported by name, the GUI thread responsive
// while encodings run, and the --view/--screenshot command line.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QProcess>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "demo_database.hpp"
#include "inspector_view.hpp"
#include "main_window.hpp"
#include "query_view.hpp"
#include "scene_stages.hpp"
#include "session_log.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/why_panel.hpp"
#include "stepper_view.hpp"
#include "studio_test_support.hpp"

using srs::studio::MainWindow;
using srs::test::closeTo;
using srs::test::cyanPixels;
using srs::test::output;
using srs::test::paintedAt;
using srs::test::saveShot;

namespace {
/// Counts timer ticks while the event loop turns and records the longest gap.
struct Heartbeat {
    QTimer timer;
    QElapsedTimer clock;
    qint64 last = 0, maxGap = 0;
    int ticks = 0;
    Heartbeat() {
        clock.start();
        timer.setInterval(10);
        QObject::connect(&timer, &QTimer::timeout, [this] {
            const qint64 now = clock.elapsed();
            maxGap = std::max(maxGap, now - last);
            last = now;
            ++ticks;
        });
        timer.start();
    }
};

/// Where the Why panel's findings table differs from `srs query --json`'s findings (their
/// number, or a row's code or message, in order); empty when it holds exactly them.
QString findingsDiffer(const QTableWidget* table, const nlohmann::json& json) {
    const auto& findings = json["findings"];
    if (table->rowCount() != int(findings.size()))
        return QStringLiteral("%1 rows, %2 findings").arg(table->rowCount()).arg(findings.size());
    for (int r = 0; r < table->rowCount(); ++r) {
        const auto& f = findings[std::size_t(r)];
        const QString code = table->item(r, 0)->data(Qt::UserRole).toString();
        const QString message = table->item(r, 2)->text();
        if (code.toStdString() != f["code"].get<std::string>() ||
            message.toStdString() != f["message"].get<std::string>())
            return QStringLiteral("row %1: %2 \"%3\", the CLI has %4 \"%5\"")
                .arg(r)
                .arg(code, message, QString::fromStdString(f["code"].get<std::string>()),
                     QString::fromStdString(f["message"].get<std::string>()));
    }
    return {};
}

}  // namespace

class StudioViewsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QTemporaryDir settingsDir_;
    QString db_;
    QString manifest_;

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(settingsDir_.isValid());  // QSettings of this test only
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
        if (!QFileInfo::exists(srs::studio::opencvSamplesDirectory() +
                               QStringLiteral("/graf1.png")))
            QSKIP("opencv-doc samples absent");
        QVERIFY(dir_.isValid());
        db_ = dir_.filePath(QStringLiteral("demo.srsdb"));
        manifest_ = srs::studio::demoManifestPath(db_);
        // Build the demo database through the window, in the background: the
        // event loop must keep turning (a 10 ms timer keeps firing).
        MainWindow window;
        window.setHeadless(true);
        window.show();
        Heartbeat beat;
        QVERIFY(window.openDemoDatabase(db_));
        QVERIFY(window.buildingDemo());
        QVERIFY(window.progressBar()->isVisible());
        QElapsedTimer clock;
        clock.start();
        QVERIFY(window.waitUntilIdle(120000));
        const qint64 elapsed = clock.elapsed();
        qInfo("demo database: %lld ms, %d heartbeats, longest gap %lld ms", elapsed, beat.ticks,
              beat.maxGap);
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        QVERIFY(QFileInfo::exists(db_));
        QVERIFY(QFileInfo::exists(manifest_));
        QVERIFY(!QFileInfo::exists(db_ + QStringLiteral(".part")));
        QVERIFY(elapsed > 200);  // real encoding work happened
        QVERIFY2(beat.maxGap < 1000, "the GUI thread froze while the demo database was built");
        QVERIFY(beat.ticks > elapsed / 100);
        QVERIFY(window.database());
        QCOMPARE(int(window.database()->scenes.size()), srs::studio::demoSceneCount());
    }

    void cancellingTheDemoBuildLeavesNothing() {
        MainWindow window;
        window.setHeadless(true);
        const QString other = dir_.filePath(QStringLiteral("cancelled.srsdb"));
        QVERIFY(window.openDemoDatabase(other));
        QVERIFY(window.buildingDemo());
        window.cancelDemoBuild();
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(!window.buildingDemo());
        QVERIFY(!QFileInfo::exists(other));
        QVERIFY(!QFileInfo::exists(other + QStringLiteral(".part")));
        QVERIFY(window.statusLabel()->text().contains(QStringLiteral("cancelled")));
        QVERIFY(!window.database());
    }

    void mainWindowOnTheDemoDatabase() {
        MainWindow window;
        window.setHeadless(true);
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDemoDatabase(db_));  // exists: opened at once
        QVERIFY(!window.buildingDemo());
        QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::InspectorTab));
        auto* list = window.inspector()->sceneList();
        QVERIFY(list->isVisible());
        QCOMPARE(list->count(), srs::studio::demoSceneCount());
        QVERIFY(!list->item(0)->icon().isNull());  // thumbnails
        QVERIFY(window.statusLabel()->text().contains(db_));
        saveShot(window, QStringLiteral("studio_main.png"));
    }

    void inspectorShowsEveryStage() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY(window.showView(QStringLiteral("inspector")));
        Heartbeat beat;
        QVERIFY(window.inspector()->inspect(QStringLiteral("aloe")));
        QVERIFY(window.inspector()->busy());
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY2(beat.maxGap < 1000, "the GUI thread froze during the encoding");
        QVERIFY2(window.inspector()->lastError().isEmpty(),
                 qPrintable(window.inspector()->lastError()));
        const auto& pictures = window.inspector()->pictures();
        QStringList titles;
        for (const auto& p : pictures)
            titles << p.title;
        for (const char* t : {"f1", "f2", "C_f^int", "S_m", "D_prox", "D̂_prox", "S_dm", "L_m",
                              "SURF V (all)", "salient SURF V", "flow f1→f2 (salient)",
                              "dense flow u (DIS)", "forward-backward error", "depth layers (AHC)"})
            QVERIFY2(titles.contains(QString::fromUtf8(t)), t);
        // the dense flow of aloe, a left/right stereo pair: the scene moves left in f2, so
        // u = x1 − x2 > 0 almost everywhere, and most pixels come back within the default's
        // 1 px
        for (const auto& p : pictures) {
            if (p.title == QStringLiteral("dense flow u (DIS)")) {
                QCOMPARE(p.values.cols, pictures.front().image.width());
                QCOMPARE(p.values.rows, pictures.front().image.height());
                QVERIFY2(cv::countNonZero(p.values > 0) > 0.9 * double(p.values.total()),
                         "u > 0 at fewer than 90 % of the pixels");
            }
            if (p.title == QStringLiteral("forward-backward error")) {
                double lo = 0, hi = 0;
                cv::minMaxLoc(p.values, &lo, &hi);
                QVERIFY(lo >= 0.0 && hi <= 5.0);
                const double within =
                    double(cv::countNonZero(p.values <= 1.0)) / double(p.values.total());
                QVERIFY2(within > 0.5, qPrintable(QString::number(within)));
                QVERIFY2(p.caption.contains(QString::number(100.0 * within, 'f', 1) +
                                            QStringLiteral(" % within 1 px")),
                         qPrintable(p.caption));
            }
        }
        int conspicuity = 0;
        for (const auto& p : pictures) {
            if (p.title.startsWith(QStringLiteral("C^"))) {
                ++conspicuity;
                QVERIFY(p.caption.contains(QStringLiteral("bits")));
            }
            QVERIFY2(!p.image.isNull(), qPrintable(p.title));
        }
        QCOMPARE(conspicuity, 5);  // int, ort, col, edge, sky
        QCOMPARE(window.inspector()->stageList()->count(), int(pictures.size()));
        // frames, S_m, S_dm, L_m and the keypoints are real pictures
        for (const char* t : {"f1", "S_m", "S_dm", "L_m", "salient SURF V", "depth layers (AHC)"}) {
            QVERIFY(window.inspector()->showStage(QString::fromUtf8(t)));
            QVERIFY2(srs::widgets::hasContent(window.inspector()->imageView()->image()), t);
        }
        QVERIFY(window.inspector()->showStage(QStringLiteral("forward-backward error")));
        QVERIFY(srs::widgets::hasContent(window.inspector()->imageView()->image()));
        QVERIFY(window.inspector()
                    ->imageView()
                    ->describePoint(QPointF(10, 10))
                    .contains(QStringLiteral("error = ")));
        saveShot(window, QStringLiteral("studio_inspector_fb_error.png"));
        QVERIFY(window.inspector()->showStage(QStringLiteral("S_dm")));
        auto* view = window.inspector()->imageView();
        QVERIFY(view->legendVisible());
        QVERIFY(view->describePoint(QPointF(10, 10)).contains(QStringLiteral("S_dm = ")));
        QVERIFY(window.inspector()->captionLabel()->text().contains(QStringLiteral("S_dm")));
        saveShot(window, QStringLiteral("studio_inspector.png"));
        // f1 beside the stage, zoom and pan synchronised (S_dm is at f1's resolution)
        window.inspector()->setCompareVisible(true);
        auto* compare = window.inspector()->compareView();
        QVERIFY(compare->isVisible());
        QCOMPARE(compare->image().size(), pictures.front().image.size());
        view->setView(2.0, QPointF(-40, 12));
        QCOMPARE(compare->zoom(), 2.0 * view->image().width() / compare->image().width());
        QCOMPARE(compare->offset(), QPointF(-40, 12));
        compare->setView(1.5, QPointF(3, 4));  // and back
        QCOMPARE(view->offset(), QPointF(3, 4));
        QVERIFY(qAbs(view->zoom() - 1.5 * compare->image().width() / view->image().width()) <
                1e-12);
        window.inspector()->setCompareVisible(false);
        QVERIFY(!compare->isVisible());
    }

    void queryDecisionEqualsTheCore() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY2(window.prepareView(QStringLiteral("query"), QStringLiteral("graffiti_view3"),
                                    manifest_),
                 qPrintable(window.lastError()));
        auto* query = window.queryView();
        auto* panel = query->decisionPanel();
        const int nRef = int(window.database()->scenes.size());
        QCOMPARE(panel->table()->model()->rowCount(), nRef);
        // the core, on the same input
        const auto manifest = srs::readRecognitionManifest(manifest_.toStdString());
        const auto* test = &manifest.tests.front();
        QCOMPARE(QString::fromStdString(test->id), QStringLiteral("graffiti_view3"));
        const srs::Parameters parameters;
        const auto capture = srs::loadSceneCapture(test->frames[0]);
        const auto cell = srs::encodeScene(capture, parameters).cell;
        const auto core =
            srs::queryScene(cell, window.database()->references(), parameters, srs::Variant{}, 0);
        QCOMPARE(query->outcome()->result.trace.decision, core.trace.decision);
        QVERIFY(panel->decisionLabel()->text().startsWith(
            QString::fromLatin1(srs::toString(core.trace.decision))));
        for (std::size_t i = 0; i < core.trace.pi.size(); ++i)
            QCOMPARE(query->outcome()->result.trace.pi[i].gc, core.trace.pi[i].gc);
        // the candidate's correspondences are drawn, cyan lines on a real picture
        QVERIFY(core.trace.candidate.has_value());
        const int candidate = window.database()->indexOf(
            QString::fromStdString(core.trace.pi[*core.trace.candidate].referenceId));
        QCOMPARE(query->shownReference(), candidate);
        const auto& rows = core.comparisons[candidate].matching.rows;
        QCOMPARE(query->shownLines(), int(rows.size()));
        QVERIFY(!rows.empty());
        const QImage pair = query->correspondenceView()->image();
        QVERIFY(srs::widgets::hasContent(pair));
        const int cyan = cyanPixels(pair);
        QVERIFY2(cyan > 50, "no cyan correspondence lines");
        saveShot(window, QStringLiteral("studio_query.png"));
        // per-channel toggles: V off leaves the H and S lines
        const int nonV = int(std::count_if(
            rows.begin(), rows.end(), [](const auto& r) { return r.channel != srs::Channel::V; }));
        query->channelToggle(2)->setChecked(false);
        QCOMPARE(query->shownLines(), nonV);
        query->channelToggle(2)->setChecked(true);
        // clicking a Π_s row shows that reference
        auto* table = panel->table();
        for (int r = 0; r < table->model()->rowCount(); ++r) {
            const QString id = table->model()->index(r, 0).data().toString();
            table->setCurrentIndex(table->model()->index(r, 0));
            QCOMPARE(query->shownReference(), window.database()->indexOf(id));
        }
        // a missing test image: a message naming it, the window keeps working
        query->query(QStringLiteral("/nonexistent/test.png"));
        QVERIFY(window.waitUntilIdle(30000));
        QVERIFY(query->lastError().contains(QStringLiteral("/nonexistent/test.png")));
        QVERIFY(window.lastError().contains(QStringLiteral("/nonexistent/test.png")));
        QCOMPARE(panel->table()->model()->rowCount(), nRef);  // the previous decision stays
    }

    // Issue 16: the Query tab shows the test encoder's warnings, as srs query prints them:
    // the aloe pair given right frame first is read in the other order, and says so.
    // Help ▸ Guide shows docs/studio.md, embedded in the studio.
    void helpGuideShowsTheStudioDocs() {
        MainWindow window;
        window.setHeadless(true);
        window.show();
        auto* guide = window.findChild<QAction*>(QStringLiteral("guideAction"));
        QVERIFY(guide != nullptr);
        QCOMPARE(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
        guide->trigger();
        auto* text = window.findChild<QTextBrowser*>(QStringLiteral("guideText"));
        QVERIFY(text != nullptr);
        QVERIFY(text->isVisible());
        const QString shown = text->toPlainText();
        QVERIFY2(shown.contains(QStringLiteral("Headless screenshots")),
                 qPrintable(shown.left(200)));
        QVERIFY(shown.contains(QStringLiteral("srs-studio")));
    }

    void queryShowsTheTestsWarnings() {
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        const QString samples = srs::studio::opencvSamplesDirectory();
        window.queryView()->query(samples + QStringLiteral("/aloeR.jpg"),
                                  samples + QStringLiteral("/aloeL.jpg"));
        QVERIFY(window.waitUntilIdle(60000));
        const auto* outcome = window.queryView()->outcome();
        QVERIFY2(outcome != nullptr, qPrintable(window.queryView()->lastError()));
        QVERIFY(std::any_of(outcome->warnings.begin(), outcome->warnings.end(), [](const auto& w) {
            return w.find("frames in the other order") != std::string::npos;
        }));
        QVERIFY2(window.queryView()->pairCaption()->text().contains(
                     QStringLiteral("frames in the other order")),
                 qPrintable(window.queryView()->pairCaption()->text()));
    }

    // Issue 16: the Query tab's Why panel holds what `srs query --json` says (run here as a
    // separate process): the same findings in the same order, the same cause, the same
    // counterfactuals; the cause's row is painted in the cause colour, and clicking a
    // finding about a reference and a channel shows that reference in that channel alone.
    void queryWhyPanelIsTheCommandLinesExplanation() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        // baboon is no place of the demo database: rejected, with a cause
        const QString f1 = srs::studio::opencvSamplesDirectory() + QStringLiteral("/baboon.jpg");
        auto* view = window.queryView();
        view->query(f1);
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY2(view->outcome() != nullptr, qPrintable(view->lastError()));

        const CliRun cli = runSrs({QStringLiteral("query"), db_, f1, QStringLiteral("--json")});
        QCOMPARE(cli.exitCode, 0);
        const auto json = nlohmann::json::parse(cli.out.toStdString());
        const auto* why = view->whyPanel();
        const auto* findings = why->findingsTable();
        const QString differs = findingsDiffer(findings, json);
        QVERIFY2(differs.isEmpty(), qPrintable(differs));
        QVERIFY(findings->rowCount() > 0);
        int causeRow = -1, referenceRow = -1;
        for (int r = 0; r < findings->rowCount(); ++r) {
            const auto& f = json["findings"][std::size_t(r)];
            if (causeRow < 0 && f["severity"] == "cause")
                causeRow = r;
            if (referenceRow < 0 && f.contains("reference") && f.contains("channel"))
                referenceRow = r;
        }
        QVERIFY(json["cause"].is_string());
        QVERIFY(causeRow >= 0);
        QCOMPARE(findings->item(causeRow, 0)->data(Qt::UserRole).toString().toStdString(),
                 json["cause"].get<std::string>());
        QVERIFY2(why->causeLabel()->text().contains(
                     QString::fromStdString(
                         json["findings"][std::size_t(causeRow)]["message"].get<std::string>())
                         .toHtmlEscaped()),
                 qPrintable(why->causeLabel()->text()));
        const auto* counterfactuals = why->counterfactualsTable();
        QCOMPARE(counterfactuals->rowCount(), int(json["counterfactuals"].size()));
        for (int r = 0; r < counterfactuals->rowCount(); ++r)
            QCOMPARE(counterfactuals->item(r, 0)->text().toStdString(),
                     json["counterfactuals"][std::size_t(r)]["parameter"].get<std::string>());

        // what the screen shows: the cause's row in the cause colour
        QTableWidget* table = why->findingsTable();
        table->scrollToItem(table->item(causeRow, 2));
        QApplication::processEvents();
        const QRect cell = table->visualItemRect(table->item(causeRow, 2));
        const QColor inside = paintedAt(table->viewport(), {cell.right() - 3, cell.center().y()});
        QVERIFY2(closeTo(inside, srs::widgets::WhyPanel::causeColour(), 12),
                 qPrintable(inside.name()));
        saveShot(window, QStringLiteral("studio_why.png"));

        // clicking a finding about a reference and a channel shows its evidence
        QVERIFY2(referenceRow >= 0, "no finding names a reference and a channel");
        const auto& f = json["findings"][std::size_t(referenceRow)];
        const std::string channelName = f["channel"].get<std::string>();
        const int channel = channelName == "H" ? 0 : channelName == "S" ? 1 : 2;
        table->scrollToItem(table->item(referenceRow, 2));
        QApplication::processEvents();
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                          table->visualItemRect(table->item(referenceRow, 2)).center());
        QCOMPARE(view->shownReference(),
                 window.database()->indexOf(QString::fromStdString(f["reference"])));
        for (int c = 0; c < 3; ++c)
            QCOMPARE(view->channelToggle(c)->isChecked(), c == channel);

        // a finding of the test's encoding shows its stage map: the keypoint counts are
        // evidenced by the test's salient keypoints, in the Inspector
        int keypointsRow = -1;
        for (int r = 0; r < findings->rowCount() && keypointsRow < 0; ++r)
            if (json["findings"][std::size_t(r)]["code"] == "encoding.keypoints")
                keypointsRow = r;
        QVERIFY(keypointsRow >= 0);
        view->showFinding(keypointsRow);
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::InspectorTab));
        auto* stages = window.inspector()->stageList();
        QVERIFY(stages->currentItem() != nullptr);
        QCOMPARE(stages->currentItem()->text(),
                 srs::studio::stageTitleFor(
                     view->outcome()->explanation.findings[std::size_t(keypointsRow)]));
        QVERIFY(stages->currentItem()->text().startsWith(QStringLiteral("salient SURF")));
    }

    // A database made with the real-photo profile (decision.calibrated, issue 15): the Query
    // tab calibrates it in its worker as srs query does, with the parameters the database's
    // scenes were encoded with, and its Why panel holds the same findings, the calibrated
    // floors among them (3 references: 6 cross-place comparisons, the minimum).
    void queryCalibratesADatabaseMadeWithTheRealPhotoProfile() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString db = dir.filePath(QStringLiteral("calibrated.srsdb"));
        const QString params = dir.filePath(QStringLiteral("real_photos.json"));
        {
            QFile f(params);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"features": {"working_long_side": 640, "keypoint_budget_min": 60,
                        "keypoint_budget_max": 150, "ransac_min_points": 12,
                        "ransac_points_per_trial": 8},
                        "decision": {"calibrated": true}})");
        }
        const QString samples = srs::studio::opencvSamplesDirectory();
        QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        for (const char* name : {"graf1.png", "box.png", "leuvenA.jpg"})
            QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("add"), db,
                             samples + QLatin1Char('/') + QLatin1String(name),
                             QStringLiteral("--params"), params})
                         .exitCode,
                     0);
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        const QString test = samples + QStringLiteral("/graf3.png");
        auto* view = window.queryView();
        view->query(test);
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY2(view->outcome() != nullptr, qPrintable(view->lastError()));
        const CliRun cli = runSrs({QStringLiteral("query"), db, test, QStringLiteral("--json"),
                                   QStringLiteral("--params"), params});
        QCOMPARE(cli.exitCode, 0);
        const auto json = nlohmann::json::parse(cli.out.toStdString());
        QCOMPARE(QString::fromStdString(json["search"].get<std::string>()),
                 QStringLiteral("exhaustive (decision.calibrated)"));
        QCOMPARE(view->outcome()->search, json["search"].get<std::string>());
        const QString differs = findingsDiffer(view->whyPanel()->findingsTable(), json);
        QVERIFY2(differs.isEmpty(), qPrintable(differs));
        bool named = false;
        for (const auto& f : view->outcome()->explanation.findings)
            named = named || (f.code == "decision.calibration" &&
                              f.message.find("of 6 cross-place comparisons of this database (3 "
                                             "references, 3 places)") != std::string::npos);
        QVERIFY2(named, "no finding names the calibrated floors");
    }

    // The cases of issue 16 in the studio as on the command line: box_in_scene is greyscale
    // (H and S empty), the aloe pair given right frame first (frames in the other order),
    // stereo_pair's frames as a single frame (no depth). Each query's Why panel holds the
    // codes and messages of `srs query --json`, in order, and the findings named.
    void queryWhyPanelHasEachCaseAsTheCommandLine() {
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        const QString samples = srs::studio::opencvSamplesDirectory();
        struct Case {
            QStringList frames;
            const char* mustHave;
        };
        const Case cases[] = {
            {{samples + QStringLiteral("/box_in_scene.png")}, "encoding.channel_empty"},
            {{samples + QStringLiteral("/aloeR.jpg"), samples + QStringLiteral("/aloeL.jpg")},
             "encoding.frames_reversed"},
            {{samples + QStringLiteral("/left.jpg")}, "encoding.no_depth"},
        };
        for (const auto& c : cases) {
            auto* view = window.queryView();
            view->query(c.frames.value(0), c.frames.value(1));
            QVERIFY(window.waitUntilIdle(60000));
            QVERIFY2(view->outcome() != nullptr, qPrintable(view->lastError()));
            QStringList args{QStringLiteral("query"), db_};
            args << c.frames << QStringLiteral("--json");
            const CliRun cli = runSrs(args);
            QCOMPARE(cli.exitCode, 0);
            const auto json = nlohmann::json::parse(cli.out.toStdString());
            const auto* findings = view->whyPanel()->findingsTable();
            const QString differs = findingsDiffer(findings, json);
            QVERIFY2(differs.isEmpty(), qPrintable(differs));
            QVERIFY2(std::any_of(json["findings"].begin(), json["findings"].end(),
                                 [&](const auto& f) { return f["code"] == c.mustHave; }),
                     c.mustHave);
        }
    }

    // The stepper's Why panel: for baboon (a negative of the demo set), run 0, the cause and
    // the counterfactuals that `srs query --json` (seed 0) gives; a new D*_min re-explains.
    void stepperWhyPanelExplainsTheShownRun() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY2(window.prepareView(QStringLiteral("stepper"), QString(), manifest_),
                 qPrintable(window.lastError()));
        auto* stepper = window.stepper();
        QVERIFY(stepper->setCurrent(QStringLiteral("baboon")));
        const auto* why = stepper->whyPanel();
        const CliRun cli =
            runSrs({QStringLiteral("query"), db_,
                    srs::studio::opencvSamplesDirectory() + QStringLiteral("/baboon.jpg"),
                    QStringLiteral("--json")});
        QCOMPARE(cli.exitCode, 0);
        const auto json = nlohmann::json::parse(cli.out.toStdString());
        QVERIFY(json["cause"].is_string());
        const auto& findings = why->explanation().findings;
        QVERIFY(why->explanation().cause() != nullptr);
        QCOMPARE(why->explanation().cause()->code, json["cause"].get<std::string>());
        const auto& counterfactuals = why->explanation().counterfactuals;
        QCOMPARE(int(counterfactuals.size()), int(json["counterfactuals"].size()));
        for (std::size_t i = 0; i < counterfactuals.size(); ++i) {
            const auto& c = json["counterfactuals"][i];
            QCOMPARE(counterfactuals[i].parameter, c["parameter"].get<std::string>());
            QCOMPARE(counterfactuals[i].flipAt.has_value(), !c["flip_at"].is_null());
            if (counterfactuals[i].flipAt)
                QCOMPARE(*counterfactuals[i].flipAt, c["flip_at"].get<double>());
        }
        QCOMPARE(why->findingsTable()->rowCount(), int(findings.size()));
        saveShot(window, QStringLiteral("studio_stepper_why.png"));
        // lower D*_min below G_cand: accepted, so the cause of a reject is gone
        const double gCand = json["G_cand"].get<double>();
        stepper->setDecisionParameters([&] {
            auto p = stepper->decisionParameters();
            p.dMinAmbiguous = gCand / 2;
            p.dMin = gCand / 2;
            return p;
        }());
        QVERIFY(stepper->tests()[std::size_t(stepper->current())].trace.accepted());
        QVERIFY(why->explanation().cause() == nullptr ||
                why->explanation().cause()->code != json["cause"].get<std::string>());
    }

    // Issue 16: a test scene can be inspected, not only references: from the Query tab, from
    // a stepper row, and by File ▸ Inspect image(s)… (inspectImages). The Inspector's first
    // picture is then the test's own frame, pixel for pixel as OpenCV reads the file.
    void inspectorOpensTestScenes() {
        MainWindow window;
        window.setHeadless(true);
        window.resize(1280, 820);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        const QString samples = srs::studio::opencvSamplesDirectory();
        const auto firstPictureIs = [&](const QString& file) {
            const auto& pictures = window.inspector()->pictures();
            if (pictures.empty())
                return false;
            const QImage expected =
                srs::widgets::matToImage(cv::imread(file.toStdString(), cv::IMREAD_COLOR))
                    .convertToFormat(QImage::Format_RGB32);
            return pictures.front().image.convertToFormat(QImage::Format_RGB32) == expected;
        };
        // from the Query tab
        QVERIFY(window.showView(QStringLiteral("query")));
        auto* query = window.queryView();
        QVERIFY(!query->inspectTestButton()->isEnabled());
        query->query(samples + QStringLiteral("/baboon.jpg"));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(query->inspectTestButton()->isEnabled());
        query->inspectTestButton()->click();
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::InspectorTab));
        QVERIFY2(window.inspector()->lastError().isEmpty(),
                 qPrintable(window.inspector()->lastError()));
        QVERIFY(firstPictureIs(samples + QStringLiteral("/baboon.jpg")));
        QVERIFY(window.inspector()->sceneList()->selectedItems().isEmpty());
        QVERIFY(window.inspector()->showStage(QStringLiteral("S_dm")));
        // from a stepper row
        QVERIFY2(window.prepareView(QStringLiteral("stepper"), QString(), manifest_),
                 qPrintable(window.lastError()));
        QVERIFY(window.stepper()->setCurrent(QStringLiteral("box_in_scene")));
        window.stepper()->inspectTestButton()->click();
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(window.tabs()->currentIndex(), int(MainWindow::InspectorTab));
        QVERIFY(firstPictureIs(samples + QStringLiteral("/box_in_scene.png")));
        // File ▸ Inspect image(s)…: one frame or a pair, nothing else
        QVERIFY(window.inspectImages(
            {samples + QStringLiteral("/aloeL.jpg"), samples + QStringLiteral("/aloeR.jpg")}));
        QVERIFY(window.waitUntilIdle(60000));
        QVERIFY(firstPictureIs(samples + QStringLiteral("/aloeL.jpg")));
        QVERIFY(!window.inspectImages(
            {QStringLiteral("a.png"), QStringLiteral("b.png"), QStringLiteral("c.png")}));
        QVERIFY2(window.lastError().contains(QStringLiteral("3 chosen")),
                 qPrintable(window.lastError()));
        // headless: --view inspector --tests T --scene baboon inspects the test
        QVERIFY2(
            window.prepareView(QStringLiteral("inspector"), QStringLiteral("baboon"), manifest_),
            qPrintable(window.lastError()));
        QVERIFY(firstPictureIs(samples + QStringLiteral("/baboon.jpg")));
    }

    // Issue 16: the session's log collects every view's warnings and errors, named by the
    // view; the status bar's button counts them and opens the log, whose rows show them.
    void sessionLogCollectsTheWarnings() {
        MainWindow window;
        window.setHeadless(true);
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        auto* log = window.sessionLog();
        log->clear();
        QCOMPARE(window.logButton()->text(), QStringLiteral("Log"));
        const QString samples = srs::studio::opencvSamplesDirectory();
        window.queryView()->query(samples + QStringLiteral("/aloeR.jpg"),
                                  samples + QStringLiteral("/aloeL.jpg"));
        QVERIFY(window.waitUntilIdle(60000));
        const auto has = [&](srs::studio::SessionLog::Kind kind, const QString& text) {
            return int(
                std::count_if(log->entries().begin(), log->entries().end(), [&](const auto& e) {
                    return e.kind == kind && e.source == QLatin1String("Query") &&
                           e.message.contains(text);
                }));
        };
        using Kind = srs::studio::SessionLog::Kind;
        QVERIFY(has(Kind::Warning, QStringLiteral("frames in the other order")) >= 1);
        QVERIFY(has(Kind::Warning, QStringLiteral("aloeR.jpg")) >= 1);
        const QString missing = dir_.filePath(QStringLiteral("no_such_frame.png"));
        window.queryView()->query(missing);
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(has(Kind::Error, missing), 1);  // once, under the view's name
        QCOMPARE(window.logButton()->text(), QStringLiteral("Log: %1 ⚠, %2 ✖")
                                                 .arg(log->count(Kind::Warning))
                                                 .arg(log->count(Kind::Error)));
        // the button opens the log; its rows are the entries, a warning in its colour
        QVERIFY(!window.logDock()->isVisible());
        window.logButton()->click();
        QApplication::processEvents();
        QVERIFY(window.logDock()->isVisible());
        QCOMPARE(log->list()->count(), int(log->entries().size()));
        int warningRow = -1;
        for (int r = 0; r < int(log->entries().size()) && warningRow < 0; ++r)
            if (log->entries()[std::size_t(r)].kind == Kind::Warning)
                warningRow = r;
        QVERIFY(warningRow >= 0);
        auto* row = log->list()->item(warningRow);
        log->list()->scrollToItem(row);
        QApplication::processEvents();
        const QRect rect = log->list()->visualItemRect(row);
        const QColor seen =
            paintedAt(log->list()->viewport(), {rect.right() - 4, rect.center().y()});
        QVERIFY2(closeTo(seen, srs::studio::SessionLog::warningColour(), 12),
                 qPrintable(seen.name()));
        saveShot(window, QStringLiteral("studio_log.png"));
    }

    void stepperRedecidesFromTheCachedRows() {
        MainWindow window;
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY2(window.prepareView(QStringLiteral("stepper"), QString(), manifest_),
                 qPrintable(window.lastError()));
        auto* stepper = window.stepper();
        const auto manifest = srs::readRecognitionManifest(manifest_.toStdString());
        QCOMPARE(int(stepper->tests().size()), int(manifest.tests.size()));
        QCOMPARE(stepper->table()->rowCount(), int(manifest.tests.size()));
        saveShot(window, QStringLiteral("studio_stepper.png"));

        srs::Variant variant;
        auto check = [&](const srs::DecisionParameters& p, int& wrongOut) {
            wrongOut = -1;
            int pos = 0, neg = 0, okPos = 0, okNeg = 0;
            for (std::size_t i = 0; i < stepper->tests().size(); ++i) {
                const auto& t = stepper->tests()[i];
                QCOMPARE(QString::fromStdString(t.id),
                         QString::fromStdString(manifest.tests[i].id));
                QVERIFY2(t.error.empty(), t.error.c_str());
                QCOMPARE(int(t.pi.size()), int(window.database()->scenes.size()));
                const auto core = srs::decideScene(t.pi, p, variant);
                QCOMPARE(t.trace.decision, core.decision);
                // right/wrong from expect: a positive needs an accepted expected reference
                const auto* m = core.match();
                const bool positive = !manifest.tests[i].expect.empty();
                const bool right =
                    positive ? (m != nullptr && m->referenceId == manifest.tests[i].expect[0])
                             : !core.accepted();
                QCOMPARE(t.correct, right);
                QCOMPARE(stepper->table()->item(int(i), 6)->text(),
                         right ? QStringLiteral("right") : QStringLiteral("wrong"));
                (positive ? pos : neg) += 1;
                if (right)
                    (positive ? okPos : okNeg) += 1;
            }
            QCOMPARE(stepper->summary().pAcc, 100.0 * okPos / pos);
            QCOMPARE(stepper->summary().pRej, 100.0 * okNeg / neg);
            QCOMPARE(stepper->summary().pOverall, 100.0 * (okPos + okNeg) / (pos + neg));
            QVERIFY(stepper->summaryLabel()->text().contains(QStringLiteral("P_overall")));
            wrongOut = pos + neg - okPos - okNeg;
        };
        srs::DecisionParameters p = stepper->decisionParameters();
        QCOMPARE(p.dMinAmbiguous, srs::DecisionParameters{}.dMinAmbiguous);
        int wrong = -1, wrongAfter = -1, scratch = -1;
        check(p, wrong);
        if (QTest::currentTestFailed())
            return;
        // D*_min = 0 and D_min = 0: every ambiguous candidate is accepted, at once
        p.dMinAmbiguous = 0.0;
        p.dMin = 0.0;
        QElapsedTimer clock;
        clock.start();
        stepper->setDecisionParameters(p);
        QVERIFY(clock.elapsed() < 1000);  // no re-encoding, no re-matching
        QVERIFY(!stepper->busy());
        check(p, wrongAfter);
        if (QTest::currentTestFailed())
            return;
        // N_top / t_% changes decide again too
        p.tPercent = 50.0;
        stepper->setDecisionParameters(p);
        check(p, scratch);
        if (QTest::currentTestFailed())
            return;
        p = srs::DecisionParameters{};
        stepper->setDecisionParameters(p);
        check(p, scratch);
        if (QTest::currentTestFailed())
            return;
        QCOMPARE(scratch, wrong);
        // a decision-only variant: SimpSRS@10 (accept iff N%cand > 10)
        QVERIFY(!stepper->setVariant(QStringLiteral("bow")));  // not an SRS decision: not offered
        QVERIFY(stepper->setVariant(QStringLiteral("simp10")));
        QVERIFY(!stepper->busy());  // decision-only: decided again at once
        variant = srs::variantFromName("simp10");
        check(p, scratch);
        if (QTest::currentTestFailed())
            return;
        for (const auto& t : stepper->tests()) {
            const auto* m = t.trace.match();
            double best = 0;
            for (const auto& r : t.pi)
                best = std::max(best, r.nPercent);
            QCOMPARE(t.trace.accepted(), best > 10.0);  // by hand: the rule of sec 7.3
            if (m)
                QCOMPARE(m->nPercent, best);
        }
        QVERIFY(stepper->setVariant(QStringLiteral("srs")));
        variant = srs::Variant{};
        // the filter to the wrong decisions, and stepping through them
        stepper->setOnlyWrong(true);
        QCOMPARE(stepper->visibleRows(), wrong);
        stepper->setOnlyWrong(false);
        QCOMPARE(stepper->visibleRows(), int(manifest.tests.size()));
        stepper->setCurrent(0);
        stepper->next();
        QCOMPARE(stepper->current(), 1);
        stepper->previous();
        QCOMPARE(stepper->current(), 0);
        qInfo("wrong decisions: %d with the defaults, %d with D_min = D*_min = 0", wrong,
              wrongAfter);
    }

    /// d_ratio and N_iter re-match from the cached encodings; the channel
    /// variants are decided from the cached matching at once; no_roi re-encodes
    /// tests and references; every Π_s equals the core's on the same input, and
    /// P over the runs is counted by hand.
    // Issue 16: a database change (here: another database without "graffiti") makes the
    // stepper match its tests again, its rows greyed out until then; no Π_s row names a
    // scene the database no longer has.
    void stepperMatchesAgainWhenTheDatabaseChanges() {
        const QString fewer = dir_.filePath(QStringLiteral("fewer.srsdb"));
        QFile::remove(fewer);
        QVERIFY(QFile::copy(db_, fewer));
        {
            auto db = srs::ReferenceDatabase::open(fewer.toStdString());
            db.removeScene(*db.findScene("graffiti"));
        }
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY2(window.prepareView(QStringLiteral("stepper"), QString(), manifest_),
                 qPrintable(window.lastError()));
        auto* stepper = window.stepper();
        QVERIFY(stepper->table()->isEnabled());
        QCOMPARE(int(stepper->tests().front().pi.size()), srs::studio::demoSceneCount());
        QVERIFY(window.openDatabase(fewer, false));
        QVERIFY(stepper->busy());
        QVERIFY(!stepper->table()->isEnabled());  // stale until matched again
        QVERIFY(window.waitUntilIdle(120000));
        QVERIFY(stepper->table()->isEnabled());
        for (const auto& t : stepper->tests()) {
            QCOMPARE(int(t.pi.size()), srs::studio::demoSceneCount() - 1);
            for (const auto& row : t.pi)
                QVERIFY(row.referenceId != "graffiti");
        }
    }

    void stepperRematchesAndReencodes() {
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        QVERIFY2(window.prepareView(QStringLiteral("stepper"), QString(), manifest_),
                 qPrintable(window.lastError()));
        auto* stepper = window.stepper();
        QCOMPARE(stepper->encodingJobs(), 1);
        QCOMPARE(stepper->matchingJobs(), 0);
        const auto manifest = srs::readRecognitionManifest(manifest_.toStdString());
        const srs::Parameters encoding = window.database()->parameters(0);
        // The core on the same input: encode the test, query every reference.
        auto corePi = [&](std::size_t test, const std::vector<srs::ReferenceScene>& refs,
                          const srs::Variant& v, double dRatio, std::uint64_t seed) {
            const auto& t = manifest.tests[test];
            const auto capture = srs::loadSceneCapture(
                t.frames[0], t.frames.size() > 1 ? t.frames[1] : std::filesystem::path());
            const auto cell =
                srs::encodeScene(capture, encoding, srs::EncodingOptions::fromVariant(v)).cell;
            srs::Parameters p = encoding;
            p.features.dRatio = dRatio;
            return srs::queryScene(cell, refs, p, v, seed).trace.pi;
        };
        auto samePi = [](const std::vector<srs::MatchStatisticRow>& a,
                         const std::vector<srs::MatchStatisticRow>& b) {
            if (a.size() != b.size())
                return false;
            for (std::size_t i = 0; i < a.size(); ++i)
                if (a[i].referenceId != b[i].referenceId || a[i].matches != b[i].matches ||
                    a[i].nPercent != b[i].nPercent || a[i].gc != b[i].gc)
                    return false;
            return true;
        };
        // d_ratio: re-matched in the background, not re-encoded
        stepper->setDRatio(0.6);
        QVERIFY(stepper->busy());
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(stepper->encodingJobs(), 1);
        QCOMPARE(stepper->matchingJobs(), 1);
        const auto& refs = window.database()->references();
        for (std::size_t i = 0; i < manifest.tests.size(); ++i)
            QVERIFY2(samePi(stepper->tests()[i].pi, corePi(i, refs, srs::Variant{}, 0.6, 0)),
                     manifest.tests[i].id.c_str());
        // N_iter = 3: three runs per test, run k seeded with k; P over all runs
        stepper->setIterations(3);
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(stepper->matchingJobs(), 2);
        QCOMPARE(stepper->summary().runs, 3);
        int okPos = 0, okNeg = 0, pos = 0, neg = 0;
        const srs::DecisionParameters dp = stepper->decisionParameters();
        for (std::size_t i = 0; i < manifest.tests.size(); ++i) {
            const auto& t = stepper->tests()[i];
            QCOMPARE(int(t.runs.size()), 3);
            QVERIFY(samePi(t.runs[2], corePi(i, refs, srs::Variant{}, 0.6, 2)));
            const bool positive = !manifest.tests[i].expect.empty();
            (positive ? pos : neg) += 3;
            for (const auto& pi : t.runs) {
                const auto d = srs::decideScene(pi, dp);
                const auto* m = d.match();
                const bool right =
                    positive ? (m != nullptr && m->referenceId == manifest.tests[i].expect[0])
                             : !d.accepted();
                (positive ? okPos : okNeg) += right ? 1 : 0;
            }
        }
        QCOMPARE(stepper->summary().pAcc, 100.0 * okPos / pos);
        QCOMPARE(stepper->summary().pRej, 100.0 * okNeg / neg);
        QVERIFY(stepper->summaryLabel()->text().contains(QStringLiteral("3 run")));
        stepper->setShownRun(2);
        QVERIFY(samePi(stepper->tests()[0].pi, stepper->tests()[0].runs[2]));
        stepper->setIterations(1);
        QVERIFY(window.waitUntilIdle(120000));
        // channel variants: decided at once from the cached matching of every channel
        // (no job), each equal to the core matching those channels alone
        const int matchingJobsBefore = stepper->matchingJobs();
        for (const char* name : {"en_hue", "dis_gs", "en_sat"}) {
            QVERIFY(stepper->setVariant(QString::fromLatin1(name)));
            QVERIFY(!stepper->busy());
            QCOMPARE(stepper->encodingJobs(), 1);
            QCOMPARE(stepper->matchingJobs(), matchingJobsBefore);
            const auto channelVariant = srs::variantFromName(name);
            for (std::size_t i = 0; i < manifest.tests.size(); ++i)
                QVERIFY2(samePi(stepper->tests()[i].pi, corePi(i, refs, channelVariant, 0.6, 0)),
                         name);
        }
        // no_roi: tests and references re-encoded over the whole frame
        QVERIFY(stepper->setVariant(QStringLiteral("no_roi")));
        QVERIFY(stepper->busy());
        QVERIFY(window.waitUntilIdle(300000));
        QCOMPARE(stepper->encodingJobs(), 2);
        const auto cached = stepper->cachedEncodings();
        QCOMPARE(int(cached.size()), 2);
        const auto noRoi = srs::variantFromName("no_roi");
        std::vector<srs::ReferenceScene> noRoiRefs;
        for (const auto& scene : window.database()->scenes) {
            const auto capture = srs::loadSceneCapture(
                scene.framePaths[0], scene.framePaths.size() > 1 ? scene.framePaths[1] : "");
            noRoiRefs.push_back(
                {scene.name, scene.place,
                 srs::encodeScene(capture, encoding, srs::EncodingOptions::fromVariant(noRoi))
                     .cell});
        }
        for (std::size_t i = 0; i < manifest.tests.size(); ++i)
            QVERIFY(samePi(stepper->tests()[i].pi, corePi(i, noRoiRefs, noRoi, 0.6, 0)));
        // back to srs: the cached encoding is reused, only re-matched
        QVERIFY(stepper->setVariant(QStringLiteral("srs")));
        QVERIFY(window.waitUntilIdle(120000));
        QCOMPARE(stepper->encodingJobs(), 2);
        // cancel a re-match: the previous decisions stay, nothing is half-updated
        const auto before = stepper->tests();
        stepper->setDRatio(0.83);
        QVERIFY(stepper->busy());
        stepper->cancel();
        QVERIFY(!stepper->busy());
        QVERIFY(window.waitUntilIdle(60000));
        QCOMPARE(stepper->tests().size(), before.size());
        for (std::size_t i = 0; i < before.size(); ++i)
            QVERIFY(samePi(stepper->tests()[i].pi, before[i].pi));
    }

    /// File ▸ Recent lists what was opened, newest first, and reopens it.
    void recentFilesAreRememberedAndReopened() {
        {
            MainWindow window;
            window.setHeadless(true);
            QVERIFY(window.openDatabase(db_, false));
            QVERIFY(window.openTestSet(manifest_, false));
            QVERIFY(window.waitUntilIdle(120000));
            const auto actions = window.recentMenu()->actions();
            QVERIFY(actions.size() >= 2);
            QVERIFY(actions[0]->text().contains(QFileInfo(manifest_).fileName()));
            QVERIFY(actions[1]->text().contains(QFileInfo(db_).fileName()));
            QCOMPARE(actions[0]->data().toString(), QStringLiteral("tests:") + manifest_);
        }
        MainWindow window;  // a new window reads them back from the settings
        window.setHeadless(true);
        const auto actions = window.recentMenu()->actions();
        QVERIFY(actions.size() >= 2);
        QCOMPARE(actions[1]->data().toString(), QStringLiteral("database:") + db_);
        QVERIFY(!window.database());
        actions[1]->trigger();
        QVERIFY(window.database());
        QCOMPARE(window.database()->path, db_);
        // opening it again does not duplicate it: it moves to the top
        QVERIFY(window.openDatabase(db_, false));
        const auto again = window.recentMenu()->actions();
        QCOMPARE(again[0]->data().toString(), QStringLiteral("database:") + db_);
        int copies = 0;
        for (auto* a : again)
            copies += a->data().toString() == QStringLiteral("database:") + db_ ? 1 : 0;
        QCOMPARE(copies, 1);
    }

    void badInputIsReportedAndTheAppKeepsRunning() {
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(db_, false));
        // a missing database
        QVERIFY(!window.openDatabase(QStringLiteral("/nonexistent/x.srsdb"), false));
        QVERIFY(window.lastError().contains(QStringLiteral("/nonexistent/x.srsdb")));
        // a damaged database: garbage bytes
        const QString damaged = dir_.filePath(QStringLiteral("damaged.srsdb"));
        {
            QFile f(damaged);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(4096, '\x5a'));
        }
        QVERIFY(!window.openDatabase(damaged, false));
        QVERIFY(window.lastError().contains(damaged));
        QCOMPARE(window.database()->path, db_);     // the previous one stays open
        QCOMPARE(QFileInfo(damaged).size(), 4096);  // and the damaged file is untouched
        // a manifest that is not JSON, and one naming a missing frame
        const QString bad = dir_.filePath(QStringLiteral("bad.json"));
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{ \"kind\": \"recognition\", ");
        }
        QVERIFY(!window.openTestSet(bad, false));
        QVERIFY(window.lastError().contains(bad));
        const QString missing = dir_.filePath(QStringLiteral("missing.json"));
        {
            QFile f(missing);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(
                QStringLiteral(
                    R"({"kind": "recognition", "references": [{"id": "box", "frames": ["%1/box.png"]}],
                 "tests": [{"id": "t", "frames": ["/nonexistent/f.png"], "expect": null}]})")
                    .arg(srs::studio::opencvSamplesDirectory())
                    .toUtf8());
        }
        QVERIFY(!window.openTestSet(missing, false));
        QVERIFY(window.lastError().contains(QStringLiteral("missing.json")));
        QVERIFY(window.lastError().contains(QStringLiteral("/nonexistent/f.png")));
        QVERIFY(!window.stepper()->busy());
        // the inspector on a scene whose frames vanished: an encoding error, named
        QVERIFY(!window.prepareView(QStringLiteral("inspector"), QStringLiteral("no such scene"),
                                    QString()));
        QVERIFY(window.lastError().contains(QStringLiteral("no such scene")));
        QVERIFY(!window.showView(QStringLiteral("gallery")));
        // a database scene whose frame file has vanished: the inspector names it
        const QString frame = dir_.filePath(QStringLiteral("vanished.png"));
        QVERIFY(
            QFile::copy(srs::studio::opencvSamplesDirectory() + QStringLiteral("/box.png"), frame));
        const QString lonely = dir_.filePath(QStringLiteral("lonely.srsdb"));
        {
            auto db = srs::ReferenceDatabase::create(lonely.toStdString());
            srs::NewScene scene;
            scene.name = "vanished";
            scene.framePaths = {frame.toStdString()};
            (void)db.addScene(scene);
        }
        QVERIFY(QFile::remove(frame));
        QVERIFY(window.openDatabase(lonely, false));
        QVERIFY(!window.prepareView(QStringLiteral("inspector"), QStringLiteral("vanished"),
                                    QString()));
        QVERIFY2(window.lastError().contains(frame), qPrintable(window.lastError()));
        QVERIFY(window.openDatabase(db_, false));
        // still alive: a query works
        QVERIFY2(window.prepareView(QStringLiteral("query"), QStringLiteral("baboon"), manifest_),
                 qPrintable(window.lastError()));
        QCOMPARE(window.queryView()->decisionPanel()->table()->model()->rowCount(),
                 int(window.database()->scenes.size()));
    }

    // The studio reads a test frame with the image.* limits of the database's parameters,
    // as the CLI does: with image.min_side = 100 a 64x64 frame (which the default 32 takes)
    // is refused by name, and the message names the parameter.
    void queryReadsImagesWithTheDatabasesLimits() {
        srs::Parameters parameters;
        parameters.image.minSide = 100;
        const QString strict = dir_.filePath(QStringLiteral("strict.srsdb"));
        {
            auto db = srs::ReferenceDatabase::create(strict.toStdString());
            (void)db.addScene(srs::encodeNewScene(
                "box", "box",
                {(srs::studio::opencvSamplesDirectory() + QStringLiteral("/box.png"))
                     .toStdString()},
                {}, parameters));
        }
        const QString tiny = dir_.filePath(QStringLiteral("tiny.png"));
        cv::Mat box = cv::imread(
            (srs::studio::opencvSamplesDirectory() + QStringLiteral("/box.png")).toStdString());
        QVERIFY(!box.empty());
        QVERIFY(cv::imwrite(tiny.toStdString(), box(cv::Rect(0, 0, 64, 64)).clone()));
        MainWindow window;
        window.setHeadless(true);
        window.show();
        QVERIFY(window.openDatabase(strict, false));
        QVERIFY(window.showView(QStringLiteral("query")));
        window.queryView()->query(tiny);
        QVERIFY(window.waitUntilIdle(30000));
        const QString error = window.queryView()->lastError();
        QVERIFY2(error.contains(tiny) && error.contains(QStringLiteral("image.min_side")),
                 qPrintable(error));
    }

    void commandLineScreenshots() {
        const QString out = output(QStringLiteral("studio_cli_inspector.png"));
        QFile::remove(out);
        QProcess p;
        p.start(QStringLiteral(SRS_STUDIO_PATH),
                {QStringLiteral("--db"), db_, QStringLiteral("--view"), QStringLiteral("inspector"),
                 QStringLiteral("--scene"), QStringLiteral("box"), QStringLiteral("--screenshot"),
                 out});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QImage shot(out);
        QVERIFY(!shot.isNull());
        QVERIFY(srs::widgets::hasContent(shot));
        // the 3-D view and the curation view render headless too (the 3-D
        // view as its placeholder under offscreen), an unknown scene exits 2
        for (const QString& v : {QStringLiteral("scene3d"), QStringLiteral("curation")}) {
            const QString shotPath = output(QStringLiteral("studio_cli_%1.png").arg(v));
            QFile::remove(shotPath);
            QProcess s;
            s.start(
                QStringLiteral(SRS_STUDIO_PATH),
                {QStringLiteral("--db"), db_, QStringLiteral("--view"), v,
                 QStringLiteral("--scene"), QStringLiteral("aloe"), QStringLiteral("--candidate"),
                 QStringLiteral("stereo_pair"), QStringLiteral("--screenshot"), shotPath});
            QVERIFY(s.waitForFinished(60000));
            QVERIFY2(s.exitCode() == 0, s.readAllStandardError().constData());
            QVERIFY(srs::widgets::hasContent(QImage(shotPath)));
        }
        QProcess unknown;
        unknown.start(QStringLiteral(SRS_STUDIO_PATH),
                      {QStringLiteral("--db"), db_, QStringLiteral("--view"),
                       QStringLiteral("scene3d"), QStringLiteral("--scene"),
                       QStringLiteral("nowhere"), QStringLiteral("--screenshot"), out});
        QVERIFY(unknown.waitForFinished(60000));
        QCOMPARE(unknown.exitCode(), 2);
        QVERIFY(unknown.readAllStandardError().contains("nowhere"));
        // a damaged database: exit 2 and a message naming it
        const QString damaged = dir_.filePath(QStringLiteral("damaged2.srsdb"));
        {
            QFile f(damaged);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("SQLite format 3\0garbage garbage garbage");
        }
        QProcess q;
        q.start(QStringLiteral(SRS_STUDIO_PATH),
                {QStringLiteral("--db"), damaged, QStringLiteral("--view"), QStringLiteral("query"),
                 QStringLiteral("--screenshot"), out});
        QVERIFY(q.waitForFinished(60000));
        QCOMPARE(q.exitCode(), 2);
        QVERIFY(q.readAllStandardError().contains(damaged.toUtf8()));
        // an unknown test id: exit 2 and a message
        QProcess r;
        r.start(QStringLiteral(SRS_STUDIO_PATH),
                {QStringLiteral("--db"), db_, QStringLiteral("--tests"), manifest_,
                 QStringLiteral("--scene"), QStringLiteral("nope"), QStringLiteral("--view"),
                 QStringLiteral("query"), QStringLiteral("--screenshot"), out});
        QVERIFY(r.waitForFinished(60000));
        QCOMPARE(r.exitCode(), 2);
        QVERIFY(r.readAllStandardError().contains("nope"));
    }
};

QTEST_MAIN(StudioViewsTest)
#include "test_studio_views.moc"
