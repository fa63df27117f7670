// The one-page decision report on thesis Appendix C.2 (REJECT, D_t = 0.054)
// with synthetic frames: the HTML, the one-page PDF, the rendered page; and
// ImageView saving its image at full resolution.
#include <QDir>
#include <QFile>
#include <QImageReader>
#include <QPainter>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/parameters.hpp"
#include "srs/widgets/decision_report.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"

namespace {

QString output(const QString& name) {
    return qEnvironmentVariable("SRS_TEST_OUTPUT", QDir::tempPath()) + QLatin1Char('/') + name;
}

srs::DecisionTrace appendixC2() {
    const auto table = srs::readMatchStatisticsCsv(std::string(SRS_SOURCE_DIR) +
                                                   "/resources/demo/appendix_c2.csv");
    return srs::decideScene(table.rows, srs::DecisionParameters{});
}

/// A frame with a gradient and a few shapes.
QImage frame(int w, int h, int shift) {
    QImage image(w, h, QImage::Format_RGB32);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.setPixel(x, y, qRgb((x * 255) / w, (y * 255) / h, 120));
    QPainter p(&image);
    p.setBrush(Qt::white);
    p.drawEllipse(QPoint(w / 3 + shift, h / 2), w / 8, h / 8);
    p.setBrush(Qt::black);
    p.drawRect(w / 2 + shift, h / 4, w / 6, h / 5);
    return image;
}

/// Two frames side by side with cyan lines, as drawCorrespondences draws them.
QImage pair(const QImage& a, const QImage& b) {
    QImage image(a.width() + b.width(), std::max(a.height(), b.height()), QImage::Format_RGB32);
    image.fill(Qt::black);
    QPainter p(&image);
    p.drawImage(0, 0, a);
    p.drawImage(a.width(), 0, b);
    p.setPen(QPen(QColor(0, 255, 255), 1));
    for (int k = 0; k < 12; ++k)
        p.drawLine(20 + k * 25, 30 + k * 15, a.width() + 28 + k * 25, 30 + k * 15);
    return image;
}

srs::widgets::DecisionReport report(const srs::DecisionTrace& trace) {
    srs::widgets::DecisionReport r;
    const QImage f1 = frame(640, 480, 0), f2 = frame(640, 480, 12);
    r.setTestName(QStringLiteral("appendix_c2"));
    r.setFrames(f1, f2);
    r.setCorrespondences(pair(f1, frame(640, 480, -20)),
                         QStringLiteral("test (left) | ref4 (right): 12 verified matches"));
    r.setTrace(trace);
    r.setParametersJson(QString::fromStdString(srs::toJson(srs::Parameters{}, -1)));
    r.addDetail(QStringLiteral("database"), QStringLiteral("thesis Appendix C.2"));
    return r;
}

QString between(const QString& text, const QString& from, const QString& to) {
    const int start = text.indexOf(from);
    if (start < 0)
        return {};
    const int end = text.indexOf(to, start);
    return end < 0 ? QString() : text.mid(start, end - start);
}

}  // namespace

class DecisionReportTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void htmlCarriesTheDecisionTablesAndExplanation() {
        const auto trace = appendixC2();
        QCOMPARE(trace.decision, srs::SceneDecision::Reject);  // the thesis decision
        const auto r = report(trace);
        const QString html = r.html(true);
        QVERIFY(html.contains(QStringLiteral("REJECT")));
        QVERIFY(html.contains(QStringLiteral("D_t = 0.054")));
        // Π_s: one row per reference, in table order
        const QString pi =
            between(html, QStringLiteral("<table id=\"pi\""), QStringLiteral("</table>"));
        QVERIFY(!pi.isEmpty());
        QCOMPARE(int(pi.count(QStringLiteral("<tr class=\"ref\""))), int(trace.pi.size()));
        QCOMPARE(int(pi.count(QStringLiteral("<tr"))), int(trace.pi.size()) + 1);  // + header
        QVERIFY(pi.indexOf(QStringLiteral("ref4")) < pi.indexOf(QStringLiteral("ref-second")));
        // Δ_s: both rows of App. C.2
        const QString delta =
            between(html, QStringLiteral("<table id=\"delta\""), QStringLiteral("</table>"));
        QCOMPARE(int(delta.count(QStringLiteral("<tr class=\"delta\""))), 2);
        // Ξ_s = [12.0 0.57 0.31 0.60 0.39 0.25 0.58]
        const QString xi =
            between(html, QStringLiteral("<tr class=\"xi\""), QStringLiteral("</tr>"));
        QStringList cells;
        const QRegularExpression td(QStringLiteral("<td>([^<]*)</td>"));
        for (auto it = td.globalMatch(xi); it.hasNext();)
            cells << it.next().captured(1);
        QCOMPARE(cells, QStringList({"12.0", "0.57", "0.31", "0.60", "0.39", "0.25", "0.58"}));
        // the explanation, verbatim (escaped)
        QVERIFY(html.contains(QString::fromStdString(trace.explanation()).toHtmlEscaped()));
        // the parameters of the run, and the images embedded (self-contained)
        QVERIFY(html.contains(QStringLiteral("&quot;d_ratio&quot;")));
        QCOMPARE(int(html.count(QStringLiteral("src=\"data:image/png;base64,"))), 3);
        QVERIFY(!html.contains(QStringLiteral("src=\"srs-report:")));
        // without embedding: resource names
        QCOMPARE(int(r.html(false).count(QStringLiteral("src=\"srs-report:"))), 3);
    }

    void htmlFileIsWrittenAndErrorsNameTheFile() {
        auto r = report(appendixC2());
        const QString path = dir_.filePath(QStringLiteral("report.html"));
        QVERIFY2(r.writeHtml(path), qPrintable(r.lastError()));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.startsWith(QStringLiteral("<!DOCTYPE html>")));
        QVERIFY(text.contains(QStringLiteral("REJECT")));
        QVERIFY(QFile::copy(path, output(QStringLiteral("decision_report.html"))) ||
                QFile::exists(output(QStringLiteral("decision_report.html"))));
        const QString bad = QStringLiteral("/nonexistent/dir/report.html");
        QVERIFY(!r.writeHtml(bad));
        QVERIFY(r.lastError().contains(bad));
        QVERIFY(!r.writePdf(QStringLiteral("/nonexistent/dir/report.pdf")));
        QVERIFY(r.lastError().contains(QStringLiteral("/nonexistent/dir/report.pdf")));
    }

    void pdfHasExactlyOnePage() {
        auto r = report(appendixC2());
        const QString path = output(QStringLiteral("decision_report.pdf"));
        QFile::remove(path);
        QVERIFY2(r.writePdf(path), qPrintable(r.lastError()));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray pdf = file.readAll();
        QVERIFY(pdf.startsWith("%PDF"));
        const int pages = int(pdf.count("/Type /Page")) - int(pdf.count("/Type /Pages"));
        QCOMPARE(pages, 1);
        QVERIFY(pdf.size() > 10000);  // the images are in it
    }

    void tallReportStillFitsOnePage() {
        // many references and tall frames: still one page (images shrunk, page scaled)
        std::vector<srs::MatchStatisticRow> rows;
        for (int i = 0; i < 40; ++i) {
            srs::MatchStatisticRow row;
            row.referenceId = "ref" + std::to_string(i);
            row.place = row.referenceId;
            row.nPercent = 5.0 + i;
            row.rho = {0.5, 0.4, 0.3};
            row.tau = {0.4, 0.3, 0.2};
            rows.push_back(row);
        }
        auto r = report(srs::decideScene(rows, srs::DecisionParameters{}));
        r.setFrames(frame(300, 1200, 0), frame(300, 1200, 5));
        const QString path = dir_.filePath(QStringLiteral("tall.pdf"));
        QVERIFY2(r.writePdf(path), qPrintable(r.lastError()));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray pdf = file.readAll();
        QCOMPARE(int(pdf.count("/Type /Page")) - int(pdf.count("/Type /Pages")), 1);
        QCOMPARE(int(r.html().count(QStringLiteral("<tr class=\"ref\""))), 40);
    }

    void renderedPageIsNotBlank() {
        const auto r = report(appendixC2());
        const QImage page = r.render(960);
        QCOMPARE(page.width(), 960);
        QCOMPARE(page.height(), int(std::lround(960 * 297.0 / 210.0)));
        QVERIFY(srs::widgets::hasContent(page));
        // the red REJECT banner and the cyan lines of the correspondences are drawn
        int red = 0, cyan = 0;
        for (int y = 0; y < page.height(); ++y)
            for (int x = 0; x < page.width(); ++x) {
                const QColor c = page.pixelColor(x, y);
                if (c == QColor(0xbe, 0x28, 0x28))
                    ++red;
                if (c.red() < 60 && c.green() > 200 && c.blue() > 200)
                    ++cyan;
            }
        QVERIFY2(red > 1000, "no REJECT banner");
        QVERIFY2(cyan > 10, "no correspondence lines");
        QVERIFY(page.save(output(QStringLiteral("decision_report.png"))));
    }

    void imageViewSavesTheFullResolutionImage() {
        srs::widgets::ImageView view;
        view.resize(300, 200);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QImage source = frame(1280, 720, 0);
        QVERIFY(!view.saveAction()->isEnabled());
        QVERIFY(!view.saveImage(dir_.filePath(QStringLiteral("none.png"))));  // no image yet
        view.setImage(source);
        QVERIFY(view.saveAction()->isEnabled());
        view.zoomBy(3.0, QPointF(10, 10));  // the viewport does not matter
        const QString path = dir_.filePath(QStringLiteral("saved.png"));
        QVERIFY(view.saveImage(path));
        QImageReader reader(path);
        QCOMPARE(reader.format(), QByteArray("png"));
        const QImage saved = reader.read();
        QCOMPARE(saved.size(), source.size());
        QCOMPARE(saved.convertToFormat(QImage::Format_RGB32).pixel(100, 50), source.pixel(100, 50));
        QVERIFY(!view.saveImage(QStringLiteral("/nonexistent/dir/x.png")));
    }
};

QTEST_MAIN(DecisionReportTest)
#include "test_decision_report.moc"
