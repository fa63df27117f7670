// srs-studio's main window headless: menus, the About box, the demo decisions
// (thesis Appendix C) equal to the core's, bad input reported, screenshots.
#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "main_window.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/widgets/decision_panel.hpp"

class StudioTest : public QObject {
    Q_OBJECT
  private slots:
    void menusAndFrame() {
        srs::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QStringList menus;
        for (QAction* a : window.menuBar()->actions())
            menus << a->text().remove(QLatin1Char('&'));
        QCOMPARE(menus, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"),
                                     QStringLiteral("View"), QStringLiteral("Help")}));
        QVERIFY(window.windowTitle().contains(QStringLiteral("srs-studio")));
    }

    void aboutBoxOpens() {
        srs::studio::MainWindow window;
        window.show();
        QString seen;
        QTimer::singleShot(200, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                seen = box->text();
                box->accept();
            }
        });
        window.showAbout();
        QVERIFY(seen.contains(QStringLiteral("Scene Recognition Strategy")));
    }

    void demoDecisionsEqualTheCore() {
        srs::studio::MainWindow window;
        window.resize(1000, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        for (const char* name : {"c1", "c2", "c31"}) {
            QVERIFY(window.showDemo(QLatin1String(name)));
            QFile f(QStringLiteral(SRS_SOURCE_DIR "/resources/demo/appendix_%1.csv")
                        .arg(QLatin1String(name)));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const auto table = srs::parseMatchStatisticsCsv(f.readAll().toStdString(), name);
            const auto core = srs::decideScene(table.rows, srs::DecisionParameters{});
            auto* panel = window.decisionPanel();
            QCOMPARE(panel->table()->model()->rowCount(), int(table.rows.size()));
            QVERIFY(panel->decisionLabel()->text().startsWith(
                QString::fromLatin1(srs::toString(core.decision))));
        }
        QVERIFY(!window.showDemo(QStringLiteral("c9")));
    }

    void badTableIsReportedNotFatal() {
        srs::studio::MainWindow window;
        QVERIFY(!window.openTable(QStringLiteral("/nonexistent/pi.csv"), false));
        QVERIFY(window.lastError().contains(QStringLiteral("/nonexistent/pi.csv")));
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.csv"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z\nr,40,x,1,1,1,1,1\n");
        f.close();
        QVERIFY(!window.openTable(bad, false));
        QVERIFY(window.lastError().contains(QStringLiteral("bad.csv:2:3")));
        // the previous decision is still shown
        QVERIFY(!window.decisionPanel()->decisionLabel()->text().isEmpty());
    }

    void headlessScreenshotFromTheExecutable() {
        const QString out = qEnvironmentVariable("SRS_TEST_OUTPUT", QDir::tempPath()) +
                            QStringLiteral("/studio_c2.png");
        QFile::remove(out);
        QProcess p;
        p.start(QStringLiteral(SRS_STUDIO_PATH), {QStringLiteral("--demo"), QStringLiteral("c2"),
                                                  QStringLiteral("--screenshot"), out});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QImage shot(out);
        QVERIFY(!shot.isNull());
        QVERIFY(shot.width() > 600 && shot.height() > 400);
        // not blank: the red REJECT banner of C.2 is in the picture
        const QColor red = srs::widgets::DecisionPanel::rejectColour();
        int reds = 0;
        for (int y = 0; y < shot.height(); y += 2)
            for (int x = 0; x < shot.width(); x += 2)
                if (shot.pixelColor(x, y) == red)
                    ++reds;
        QVERIFY2(reds > 500, "REJECT banner not visible");
        // a bad table exits non-zero with a message in headless mode
        QProcess q;
        q.start(QStringLiteral(SRS_STUDIO_PATH),
                {QStringLiteral("--table"), QStringLiteral("/nonexistent.csv"),
                 QStringLiteral("--screenshot"), out});
        QVERIFY(q.waitForFinished(60000));
        QCOMPARE(q.exitCode(), 2);
        QVERIFY(q.readAllStandardError().contains("/nonexistent.csv"));
    }
};

QTEST_MAIN(StudioTest)
#include "test_studio.moc"
