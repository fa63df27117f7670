// Reports and exports from a real query: the query view on the demo database
// (built here from the opencv-doc photos) writes the HTML and PDF report and
// the Π_s, Δ_s, Ξ_s tables; pi.csv read back equals the trace's Π_s, and
// `srs query --tables` writes the same Π_s.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.hpp"
#include "demo_database.hpp"
#include "query_view.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "studio_database.hpp"
#include "studio_test_support.hpp"

using srs::test::output;

namespace {

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void comparePi(const std::vector<srs::MatchStatisticRow>& read,
               const std::vector<srs::MatchStatisticRow>& trace) {
    QCOMPARE(read.size(), trace.size());
    for (std::size_t i = 0; i < trace.size(); ++i) {
        QCOMPARE(read[i].referenceId, trace[i].referenceId);
        // 10 significant digits in the file
        QVERIFY(std::abs(read[i].nPercent - trace[i].nPercent) < 1e-7);
        for (std::size_t k = 0; k < 3; ++k) {
            QCOMPARE(read[i].available[k], trace[i].available[k]);
            if (!trace[i].available[k])
                continue;
            QVERIFY(std::abs(read[i].rho[k] - trace[i].rho[k]) < 1e-9);
            QVERIFY(std::abs(read[i].tau[k] - trace[i].tau[k]) < 1e-9);
        }
        QVERIFY(std::abs(read[i].gc - trace[i].gc) < 1e-9);
    }
}

}  // namespace

class StudioReportTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString db_;
    QString testFrame_;

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        if (!QFileInfo::exists(srs::studio::opencvSamplesDirectory() +
                               QStringLiteral("/graf1.png")))
            QSKIP("opencv-doc samples absent");
        QVERIFY(dir_.isValid());
        db_ = dir_.filePath(QStringLiteral("demo.srsdb"));
        QVERIFY(srs::studio::buildDemoDatabase(db_));
        const auto manifest =
            srs::readRecognitionManifest(srs::studio::demoManifestPath(db_).toStdString());
        for (const auto& test : manifest.tests)
            if (test.id == "graffiti_view3")
                testFrame_ = QString::fromStdString(test.frames[0].string());
        QVERIFY(!testFrame_.isEmpty());
    }

    void queryViewExportsReportAndTables() {
        srs::studio::QueryView view;
        view.resize(1200, 700);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QVERIFY(!view.exportReportButton()->isEnabled());
        QVERIFY(!view.exportReport(dir_.filePath(QStringLiteral("early.html"))));  // no result
        view.setDatabase(srs::studio::loadStudioDatabase(db_));
        view.query(testFrame_);
        QTRY_VERIFY_WITH_TIMEOUT(!view.busy(), 120000);
        QVERIFY2(view.outcome() != nullptr, qPrintable(view.lastError()));
        QVERIFY(view.exportReportButton()->isEnabled());
        QVERIFY(view.decisionPanel()->exportButton()->isEnabled());
        const auto& trace = view.outcome()->result.trace;
        QVERIFY(trace.candidate.has_value());
        const QString decision = QString::fromLatin1(srs::toString(trace.decision));
        const QString candidate = QString::fromStdString(trace.pi[*trace.candidate].referenceId);

        // HTML: self-contained, the decision, every reference, the parameters
        const QString html = dir_.filePath(QStringLiteral("report.html"));
        QVERIFY2(view.exportReport(html), qPrintable(view.lastError()));
        const QString text = QString::fromUtf8(readAll(html));
        QVERIFY(text.contains(decision));
        QVERIFY(text.contains(candidate));
        QVERIFY(text.contains(QStringLiteral("graf3.png")));
        QVERIFY(text.contains(QStringLiteral("&quot;d_ratio&quot;")));
        QCOMPARE(int(text.count(QStringLiteral("<tr class=\"ref\""))), int(trace.pi.size()));
        QCOMPARE(int(text.count(QStringLiteral("src=\"data:image/png;base64,"))), 2);  // f1, pair
        QFile::remove(output(QStringLiteral("studio_report.html")));
        QVERIFY(QFile::copy(html, output(QStringLiteral("studio_report.html"))));

        // PDF: one A4 page
        const QString pdfPath = output(QStringLiteral("studio_report.pdf"));
        QVERIFY2(view.exportReport(pdfPath), qPrintable(view.lastError()));
        const QByteArray pdf = readAll(pdfPath);
        QVERIFY(pdf.startsWith("%PDF"));
        QCOMPARE(int(pdf.count("/Type /Page")) - int(pdf.count("/Type /Pages")), 1);

        // tables: pi.csv read back equals the trace's Π_s
        const QString tables = dir_.filePath(QStringLiteral("tables"));
        QVERIFY2(view.exportTables(tables), qPrintable(view.lastError()));
        const auto pi =
            srs::readMatchStatisticsCsv((tables + QStringLiteral("/pi.csv")).toStdString());
        comparePi(pi.rows, trace.pi);
        for (const char* name : {"delta.csv", "xi.csv", "decision.json"})
            QVERIFY2(QFileInfo::exists(tables + QLatin1Char('/') + QLatin1String(name)), name);
        const auto json =
            QJsonDocument::fromJson(readAll(tables + QStringLiteral("/decision.json")));
        QCOMPARE(json[QStringLiteral("decision")].toString(), decision);
        QCOMPARE(json[QStringLiteral("pi")].toArray().size(), qsizetype(trace.pi.size()));
        QCOMPARE(json[QStringLiteral("delta_rows")].toArray().size(),
                 qsizetype(trace.delta.size()));
        QVERIFY(json[QStringLiteral("parameters")].toObject().contains(QStringLiteral("saliency")));
        const QByteArray delta = readAll(tables + QStringLiteral("/delta.csv"));
        QCOMPARE(int(delta.count('\n')), int(trace.delta.size()) + 1);

        // unwritable targets are named, and the view keeps its result
        const QString badReport = QStringLiteral("/nonexistent/dir/report.pdf");
        QVERIFY(!view.exportReport(badReport));
        QVERIFY(view.lastError().contains(badReport));
        QVERIFY(!view.exportTables(html + QStringLiteral("/tables")));  // under a file
        QVERIFY(view.lastError().contains(html));
        QVERIFY(view.outcome() != nullptr);

        // the command line writes the same Π_s (same parameters, seed 0)
        const QString cliTables = dir_.filePath(QStringLiteral("cli-tables"));
        const auto run = runSrs(
            {QStringLiteral("query"), db_, testFrame_, QStringLiteral("--tables"), cliTables});
        QVERIFY2(run.exitCode == 0, run.err.constData());
        QCOMPARE(readAll(cliTables + QStringLiteral("/pi.csv")),
                 readAll(tables + QStringLiteral("/pi.csv")));
        QCOMPARE(readAll(cliTables + QStringLiteral("/xi.csv")),
                 readAll(tables + QStringLiteral("/xi.csv")));
        const auto cliJson =
            QJsonDocument::fromJson(readAll(cliTables + QStringLiteral("/decision.json")));
        QCOMPARE(cliJson[QStringLiteral("database")].toString(), db_);
        QCOMPARE(cliJson[QStringLiteral("test")].toArray().first().toString(), testFrame_);
        QCOMPARE(cliJson[QStringLiteral("decision")].toString(), decision);
        // an unwritable --tables directory: exit 2 naming it
        const auto bad = runSrs({QStringLiteral("query"), db_, testFrame_,
                                 QStringLiteral("--tables"), html + QStringLiteral("/x")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(QString::fromUtf8(bad.err).contains(html));
    }
};

QTEST_MAIN(StudioReportTest)
#include "test_studio_report.moc"
