// Issue 33 part 5: a database remembers its parameters, so the studio and `srs query`
// (without --params) give the same answer on a database built with a profile. The
// database is built by the command line with resources/params/real_photos.json; every
// test of its manifest is queried by the studio's own Query view and by `srs query`, and
// the decision, the candidate, G_cand and the profile named must agree. With
// SRS_SAME_ANSWER_SETS="db1.srsdb=manifest1.json;..." the same comparison runs over
// databases built beforehand (the dev sets: docs/reliability.md).
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "../../app/studio/demo_database.hpp"
#include "../../app/studio/query_view.hpp"
#include "../../app/studio/studio_database.hpp"
#include "cli_runner.hpp"
#include "srs/evaluation/manifest.hpp"

namespace {

struct Tally {
    int same = 0;
    QStringList differ;
};

/// Every test of `manifest` through the studio's Query view on `db` and through srs query.
void compareEveryTest(const QString& db, const QString& manifestPath, Tally& tally,
                      const QString& wantProfile) {
    const auto manifest = srs::readRecognitionManifest(manifestPath.toStdString());
    srs::studio::QueryView view;
    view.setDatabase(srs::studio::loadStudioDatabase(db));
    for (const auto& test : manifest.tests) {
        const QString f1 = QString::fromStdString(test.frames[0].string());
        const QString f2 =
            test.frames.size() > 1 ? QString::fromStdString(test.frames[1].string()) : QString();
        view.query(f1, f2);
        QTRY_VERIFY_WITH_TIMEOUT(!view.busy(), 300000);
        QVERIFY2(view.outcome() != nullptr, qPrintable(view.lastError()));
        const auto& trace = view.outcome()->result.trace;
        QStringList args{QStringLiteral("query"), db, f1};
        if (!f2.isEmpty())
            args << f2;
        args << QStringLiteral("--json");
        const CliRun cli = runSrs(args);
        QVERIFY2(cli.exitCode == 0, cli.err.constData());
        const auto j = nlohmann::json::parse(cli.out.toStdString());
        const std::string candidate =
            trace.candidate ? trace.pi[*trace.candidate].referenceId : std::string();
        const bool same =
            j["decision"] == srs::toString(trace.decision) &&
            (j["candidate"].is_null() ? candidate.empty() : j["candidate"] == candidate) &&
            (j["G_cand"].is_null() ? !trace.candidate : j["G_cand"] == trace.gCand) &&
            j["parameters_profile"] == view.outcome()->explanation.parametersProfile;
        QVERIFY2(QString::fromStdString(j["parameters_profile"].get<std::string>())
                     .contains(wantProfile),
                 j["parameters_profile"].dump().c_str());
        if (same)
            ++tally.same;
        else
            tally.differ << QStringLiteral("%1 %2: studio %3 %4 %5, srs query %6")
                                .arg(db, QString::fromStdString(test.id),
                                     QLatin1String(srs::toString(trace.decision)),
                                     QString::fromStdString(candidate))
                                .arg(trace.gCand)
                                .arg(QString::fromStdString(j["decision"].dump() + " " +
                                                            j["candidate"].dump() + " " +
                                                            j["G_cand"].dump()));
    }
}

}  // namespace

class StudioSameAnswerTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theStudioAndTheCliAgreeOnADatabaseBuiltWithAProfile() {
        if (!QFileInfo::exists(srs::studio::opencvSamplesDirectory() +
                               QStringLiteral("/graf1.png")))
            QSKIP("opencv-doc samples absent");
        QTemporaryDir dir;
        const QString demo = dir.filePath(QStringLiteral("demo.srsdb"));
        QVERIFY(srs::studio::buildDemoDatabase(demo));  // writes the demo's manifest
        const QString manifest = srs::studio::demoManifestPath(demo);
        const QString db = dir.filePath(QStringLiteral("real.srsdb"));
        const QString profile = QStringLiteral(SRS_SOURCE_DIR "/resources/params/real_photos.json");
        QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("create"), db}).exitCode, 0);
        const CliRun add =
            runSrs({QStringLiteral("db"), QStringLiteral("add"), db, QStringLiteral("--manifest"),
                    manifest, QStringLiteral("--params"), profile});
        QVERIFY2(add.exitCode == 0, add.err.constData());
        // the database remembers the profile: srs db params names it
        const CliRun params = runSrs({QStringLiteral("db"), QStringLiteral("params"), db});
        QVERIFY2(params.out.contains("real_photos.json"), params.out.constData());
        QVERIFY(params.out.contains("\"working_long_side\": 640"));
        Tally tally;
        compareEveryTest(db, manifest, tally,
                         QStringLiteral("the database's own (real_photos.json"));
        QVERIFY2(tally.differ.isEmpty(), qPrintable(tally.differ.join(QLatin1Char('\n'))));
        QVERIFY(tally.same >= 3);
    }

    void theDevSetsGiveTheSameAnswer() {
        const QString sets = qEnvironmentVariable("SRS_SAME_ANSWER_SETS");
        if (sets.isEmpty())
            QSKIP("SRS_SAME_ANSWER_SETS is not set (db=manifest;...)");
        Tally tally;
        for (const QString& pair : sets.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
            const QStringList p = pair.split(QLatin1Char('='));
            QCOMPARE(p.size(), 2);
            const int before = tally.same + int(tally.differ.size());
            compareEveryTest(p[0], p[1], tally, QStringLiteral("the database's own"));
            qInfo("%s: %d tests compared", qPrintable(p[0]),
                  tally.same + int(tally.differ.size()) - before);
        }
        qInfo("same answer: %d, different: %d", tally.same, int(tally.differ.size()));
        QVERIFY2(tally.differ.isEmpty(), qPrintable(tally.differ.join(QLatin1Char('\n'))));
    }
};

QTEST_MAIN(StudioSameAnswerTest)
#include "test_studio_same_answer.moc"
