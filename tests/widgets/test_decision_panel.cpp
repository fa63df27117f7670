// DecisionPanel on thesis Appendix C.2: the Π_s model, the highlighted
// candidate, the Δ_s marks, the decision label, and a headless screenshot.
#include <QLabel>
#include <QPlainTextEdit>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QtTest>

#include "srs/decision/scene_decision.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/match_statistics_model.hpp"

namespace {

srs::MatchStatisticRow row(const char* id, double n, std::array<double, 3> rho,
                           std::array<double, 3> tau) {
    srs::MatchStatisticRow r;
    r.referenceId = id;
    r.nPercent = n;
    r.rho = rho;
    r.tau = tau;
    return r;
}

srs::DecisionTrace appendixC2() {
    // the two Δ_s rows of App. C.2 plus a third reference outside Δ_s (N% < t_%)
    return srs::decideScene({row("far", 4.0, {0.2, 0.1, 0.0}, {0.1, 0.1, 0.0}),
                             row("cand", 12.0, {0.57, 0.31, 0.11}, {0.39, 0.25, 0.10}),
                             row("other", 11.0, {-0.18, 0.19, 0.60}, {-0.19, 0.10, 0.58})},
                            srs::DecisionParameters{});
}

int countColour(const QImage& image, const QColor& colour, int tolerance) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) <= tolerance &&
                std::abs(c.green() - colour.green()) <= tolerance &&
                std::abs(c.blue() - colour.blue()) <= tolerance)
                ++n;
        }
    return n;
}

}  // namespace

class DecisionPanelTest : public QObject {
    Q_OBJECT
  private slots:
    void modelHoldsPiWithCandidateAndDelta() {
        srs::widgets::MatchStatisticsModel model;
        model.setTrace(appendixC2());
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.columnCount(), int(srs::widgets::MatchStatisticsModel::ColumnCount));
        // row 1 is the candidate (largest G_c): yellow; row 2 in Δ_s: blue; row 0 plain
        QCOMPARE(model.data(model.index(1, 0), Qt::BackgroundRole).value<QColor>(),
                 srs::widgets::MatchStatisticsModel::candidateColour());
        QCOMPARE(model.data(model.index(2, 0), Qt::BackgroundRole).value<QColor>(),
                 srs::widgets::MatchStatisticsModel::deltaColour());
        QVERIFY(!model.data(model.index(0, 0), Qt::BackgroundRole).isValid());
        QCOMPARE(
            model
                .data(model.index(1, srs::widgets::MatchStatisticsModel::NPercent), Qt::DisplayRole)
                .toString(),
            QStringLiteral("12.0"));
        // G_c of the candidate by eq 6.3: 12/200·(0.33 + 0.2467) = 0.0346
        QCOMPARE(model.data(model.index(1, srs::widgets::MatchStatisticsModel::Gc), Qt::DisplayRole)
                     .toString(),
                 QStringLiteral("0.035"));
    }

    void panelShowsDecisionAndSortsNumerically() {
        srs::widgets::DecisionPanel panel;
        panel.resize(900, 600);
        panel.setTrace(appendixC2());
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.decisionLabel()->text().startsWith(QStringLiteral("REJECT")));
        QVERIFY(panel.thresholdLabel()->text().contains(QStringLiteral("0.054")));
        QVERIFY(panel.explanationView()->toPlainText().contains(QStringLiteral("REJECT")));
        // sorted by G_c descending: the candidate first
        auto* proxy = panel.table()->model();
        QCOMPARE(proxy->rowCount(), 3);
        QCOMPARE(proxy->index(0, 0).data().toString(), QStringLiteral("cand"));
        // sort by N% ascending: "far" (4.0) first, numerically (not as text)
        panel.table()->sortByColumn(srs::widgets::MatchStatisticsModel::NPercent,
                                    Qt::AscendingOrder);
        QCOMPARE(proxy->index(0, 0).data().toString(), QStringLiteral("far"));
        QCOMPARE(proxy->index(2, 0).data().toString(), QStringLiteral("cand"));

        const QImage shot = panel.grab().toImage();
        const QString out = qEnvironmentVariable("SRS_TEST_OUTPUT", QDir::tempPath()) +
                            QStringLiteral("/decision_panel_c2.png");
        QVERIFY(shot.save(out));
        // the screenshot shows the red REJECT banner and the yellow candidate row
        QVERIFY2(countColour(shot, srs::widgets::DecisionPanel::rejectColour(), 8) > 2000,
                 "no REJECT banner in the screenshot");
        QVERIFY2(countColour(shot, srs::widgets::MatchStatisticsModel::candidateColour(), 8) > 200,
                 "no highlighted candidate row in the screenshot");
        QCOMPARE(countColour(shot, srs::widgets::DecisionPanel::acceptColour(), 8), 0);
    }

    void acceptedDecisionIsGreen() {
        srs::widgets::DecisionPanel panel;
        panel.resize(900, 600);
        panel.setTrace(srs::decideScene({row("Nat2_4", 45.0, {1.0, 1.0, 0.68}, {0.98, 0.98, 0.67})},
                                        srs::DecisionParameters{}));
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.decisionLabel()->text().contains(QStringLiteral("ACCEPT")));
        QVERIFY(panel.decisionLabel()->text().contains(QStringLiteral("Nat2_4")));
        const QImage shot = panel.grab().toImage();
        QVERIFY(countColour(shot, srs::widgets::DecisionPanel::acceptColour(), 8) > 2000);
    }
};

QTEST_MAIN(DecisionPanelTest)
#include "test_decision_panel.moc"
