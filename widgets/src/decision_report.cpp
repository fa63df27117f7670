#include "srs/widgets/decision_report.hpp"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPrinter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>
#include <algorithm>
#include <cmath>

#include "srs/version.hpp"

namespace srs::widgets {

namespace {

constexpr double kLayoutWidth = 900.0;  ///< text width of the laid-out page, in layout pixels
constexpr int kMaxStoredSide = 1600;    ///< longer images are stored (and embedded) scaled down
constexpr double kA4Aspect = 297.0 / 210.0;

const QString kF1 = QStringLiteral("srs-report:f1");
const QString kF2 = QStringLiteral("srs-report:f2");
const QString kPair = QStringLiteral("srs-report:correspondences");

QImage limited(const QImage& image) {
    if (image.isNull() || std::max(image.width(), image.height()) <= kMaxStoredSide)
        return image;
    return image.scaled(kMaxStoredSide, kMaxStoredSide, Qt::KeepAspectRatio,
                        Qt::SmoothTransformation);
}

QString number(double x, int decimals) {
    return std::isnan(x) ? QStringLiteral("n/a") : QString::number(x, 'f', decimals);
}

QString dataUri(const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return QStringLiteral("data:image/png;base64,") + QString::fromLatin1(bytes.toBase64());
}

/// An <img> of `image` shown `width` layout pixels wide (height by its aspect).
QString imageTag(const QImage& image, const QString& resource, bool embed, double width) {
    const int w = std::max(1, int(std::lround(width)));
    const int h = std::max(1, int(std::lround(width * image.height() / image.width())));
    return QStringLiteral("<img src=\"%1\" width=\"%2\" height=\"%3\" alt=\"%4\">")
        .arg(embed ? dataUri(image) : resource)
        .arg(w)
        .arg(h)
        .arg(resource.section(QLatin1Char(':'), 1));
}

/// JSON text on one line with exactly one space after every ',' and ':'
/// outside strings, so that it wraps in a paragraph; still the same JSON.
QString breakable(const QString& json) {
    QString out;
    out.reserve(json.size() + json.size() / 8);
    bool inString = false, escaped = false;
    for (const QChar c : json) {
        if (!inString && c.isSpace())
            continue;
        out += c;
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == QLatin1Char('\\'))
                escaped = true;
            else if (c == QLatin1Char('"'))
                inString = false;
        } else if (c == QLatin1Char('"')) {
            inString = true;
        } else if (c == QLatin1Char(',') || c == QLatin1Char(':')) {
            out += QLatin1Char(' ');
        }
    }
    return out;
}

QString cell(const QString& text, const QString& attributes = {}) {
    return QStringLiteral("<td%1>%2</td>")
        .arg(attributes.isEmpty() ? QString() : QLatin1Char(' ') + attributes, text);
}

QString headerRow(const QStringList& names) {
    QString row = QStringLiteral("<tr class=\"header\" bgcolor=\"#e4e4e4\">");
    for (const auto& n : names)
        row += QStringLiteral("<th>%1</th>").arg(n);
    return row + QStringLiteral("</tr>");
}

const char* const kPiColour = "#ffffff";
const char* const kCandidateColour = "#fff1a8";  // as the DecisionPanel: candidate yellow
const char* const kDeltaColour = "#d5e5ff";      // Δ_s blue

}  // namespace

void DecisionReport::setFrames(const QImage& f1, const QImage& f2) {
    f1_ = limited(f1);
    f2_ = limited(f2);
}

void DecisionReport::setCorrespondences(const QImage& image, const QString& caption) {
    correspondences_ = limited(image);
    correspondenceCaption_ = caption;
}

void DecisionReport::addDetail(const QString& key, const QString& value) {
    details_.append({key, value});
}

QString DecisionReport::html(bool embedImages) const {
    return buildHtml(embedImages, 1.0);
}

QString DecisionReport::piHtml(const DecisionTrace& t) {
    QString h;
    // Π_s
    h += QStringLiteral("<h3>%1</h3>\n")
             .arg(tr("Match statistic matrix Π_s (candidate yellow, Δ_s blue)"));
    h += QStringLiteral("<table id=\"pi\" border=\"1\" cellspacing=\"0\">");
    h += headerRow({tr("row"), tr("reference"), QStringLiteral("N%"), QStringLiteral("Sρx"),
                    QStringLiteral("Sρy"), QStringLiteral("Sρz"), QStringLiteral("Kτx"),
                    QStringLiteral("Kτy"), QStringLiteral("Kτz"), QStringLiteral("G_c"),
                    QStringLiteral("Δ_s")});
    for (std::size_t i = 0; i < t.pi.size(); ++i) {
        const auto& r = t.pi[i];
        const auto inDelta = std::find(t.delta.begin(), t.delta.end(), i) != t.delta.end();
        const bool isCandidate = t.candidate && *t.candidate == i;
        const char* colour = isCandidate ? kCandidateColour : inDelta ? kDeltaColour : kPiColour;
        h += QStringLiteral("<tr class=\"ref\" bgcolor=\"%1\">").arg(QLatin1String(colour));
        h += cell(QString::number(i + 1));
        h += cell(QString::fromStdString(r.referenceId).toHtmlEscaped());
        h += cell(number(r.nPercent, 1));
        for (int k = 0; k < 3; ++k)
            h += cell(r.available[k] ? number(r.rho[k], 2) : tr("n/a"));
        for (int k = 0; k < 3; ++k)
            h += cell(r.available[k] ? number(r.tau[k], 2) : tr("n/a"));
        h += cell(number(r.gc, 3));
        h += cell(inDelta ? tr("yes") : QString());
        h += QStringLiteral("</tr>");
    }
    h += QStringLiteral("</table>\n");
    return h;
}

QString DecisionReport::deltaHtml(const DecisionTrace& t) {
    QString h;
    // Δ_s
    h += QStringLiteral("<h3>%1</h3>\n").arg(tr("Δ_s (N% > t_% among the N_top largest G_c)"));
    if (t.delta.empty()) {
        h += QStringLiteral("<p id=\"delta\">%1</p>\n")
                 .arg(tr("Δ_s is empty: the scene is ambiguous (sec 6.2.4)."));
    } else {
        h += QStringLiteral("<table id=\"delta\" border=\"1\" cellspacing=\"0\">");
        h += headerRow({tr("rank"), tr("Π_s row"), tr("reference"), QStringLiteral("N%"),
                        QStringLiteral("G_c")});
        for (std::size_t k = 0; k < t.delta.size(); ++k) {
            const auto& r = t.pi[t.delta[k]];
            h += QStringLiteral("<tr class=\"delta\">") + cell(QString::number(k + 1)) +
                 cell(QString::number(t.delta[k] + 1)) +
                 cell(QString::fromStdString(r.referenceId).toHtmlEscaped()) +
                 cell(number(r.nPercent, 1)) + cell(number(r.gc, 3)) + QStringLiteral("</tr>");
        }
        h += QStringLiteral("</table>\n");
    }
    return h;
}

QString DecisionReport::xiHtml(const DecisionTrace& t) {
    QString h;
    // Ξ_s and the thresholds
    h += QStringLiteral("<h3>%1</h3>\n").arg(tr("Threshold vector Ξ_s and the decision metric"));
    h += QStringLiteral("<table id=\"xi\" border=\"1\" cellspacing=\"0\">");
    h += headerRow({QStringLiteral("N%Ξ"), QStringLiteral("SρxΞ"), QStringLiteral("SρyΞ"),
                    QStringLiteral("SρzΞ"), QStringLiteral("KτxΞ"), QStringLiteral("KτyΞ"),
                    QStringLiteral("KτzΞ")});
    h += QStringLiteral("<tr class=\"xi\">") + cell(number(t.xi.nPercent, 1));
    for (double v : t.xi.rho)
        h += cell(number(v, 2));
    for (double v : t.xi.tau)
        h += cell(number(v, 2));
    h += QStringLiteral("</tr></table>\n");
    h += QStringLiteral(
             "<p id=\"metric\">t_rank = %1 &nbsp; D_t = %2 &nbsp; D_min = %3 &nbsp; "
             "G_cand = %4%5</p>\n")
             .arg(number(t.tRank(), 3), number(t.dT, 3), number(t.dMinUsed, 3), number(t.gCand, 3),
                  t.ambiguous ? tr(" &nbsp; (ambiguous: D_min raised to D*_min)") : QString());
    return h;
}

QString DecisionReport::buildHtml(bool embed, double imageScale) const {
    const DecisionTrace& t = trace_;
    const QString title = tr("Decision report — %1").arg(testName_);
    QString h;
    h += QStringLiteral(
             "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%1</title>\n"
             "<style>body{font-family:sans-serif;font-size:9pt;} table{border-collapse:collapse;}"
             " td,th{padding:2px 5px;} th{text-align:left;} .small{font-size:7pt;}</style>\n"
             "</head><body>\n")
             .arg(title.toHtmlEscaped());
    h += QStringLiteral("<h2>%1</h2>\n").arg(title.toHtmlEscaped());

    // what was run
    QString details = tr("srs %1, variant %2, generated %3")
                          .arg(QString::fromLatin1(kVersion),
                               QString::fromStdString(t.variant.name).toHtmlEscaped(),
                               QDateTime::currentDateTime().toString(Qt::ISODate));
    for (const auto& [key, value] : details_)
        details += QStringLiteral("<br>%1: %2").arg(key.toHtmlEscaped(), value.toHtmlEscaped());
    h += QStringLiteral("<p class=\"small\">%1</p>\n").arg(details);

    // the decision
    const bool accepted = t.accepted();
    QString verdict = QString::fromLatin1(toString(t.decision));
    if (const auto* m = t.match())
        verdict += QStringLiteral(" — ") + QString::fromStdString(m->referenceId).toHtmlEscaped();
    h += QStringLiteral(
             "<table id=\"decision\" width=\"100%\" cellpadding=\"6\"><tr><td bgcolor=\"%1\">"
             "<font color=\"#ffffff\" size=\"+2\"><b>%2</b></font></td></tr></table>\n")
             .arg(QLatin1String(accepted ? "#1e8c3c" : "#be2828"), verdict);

    // frames and correspondences
    const double frameWidth = 430.0 * imageScale;
    if (!f1_.isNull()) {
        h += QStringLiteral("<h3>%1</h3>\n<table id=\"frames\" cellpadding=\"2\"><tr>")
                 .arg(tr("Test frames"));
        h += cell(imageTag(f1_, kF1, embed, frameWidth) +
                  QStringLiteral("<br>f1 (%1 × %2 px)").arg(f1_.width()).arg(f1_.height()));
        if (!f2_.isNull())
            h += cell(imageTag(f2_, kF2, embed, frameWidth) +
                      QStringLiteral("<br>f2 (%1 × %2 px)").arg(f2_.width()).arg(f2_.height()));
        h += QStringLiteral("</tr></table>\n");
    }
    if (!correspondences_.isNull()) {
        h += QStringLiteral("<h3>%1</h3>\n<p>%2<br>%3</p>\n")
                 .arg(tr("Correspondences"),
                      imageTag(correspondences_, kPair, embed, 880.0 * imageScale),
                      correspondenceCaption_.toHtmlEscaped());
    }

    h += piHtml(t);
    h += deltaHtml(t);
    h += xiHtml(t);

    // why
    h +=
        QStringLiteral("<h3>%1</h3>\n<p id=\"explanation\" style=\"white-space:pre-wrap\">%2</p>\n")
            .arg(tr("Explanation"), QString::fromStdString(t.explanation()).toHtmlEscaped());

    // the parameters of the run
    h += QStringLiteral(
             "<h3>%1</h3>\n<p id=\"parameters\" class=\"small\" "
             "style=\"font-size:7pt; white-space:pre-wrap\">%2</p>\n")
             .arg(tr("Parameters"), parametersJson_.isEmpty()
                                        ? tr("(not given)")
                                        : breakable(parametersJson_).toHtmlEscaped());
    h += QStringLiteral("</body></html>\n");
    return h;
}

std::unique_ptr<QTextDocument> DecisionReport::layOut(double pageAspect) const {
    // shrink the images until the page's proportions hold everything; the
    // caller then scales the whole document onto the page
    std::unique_ptr<QTextDocument> doc;
    for (double scale = 1.0; scale > 0.15; scale -= 0.1) {
        doc = std::make_unique<QTextDocument>();
        if (!f1_.isNull())
            doc->addResource(QTextDocument::ImageResource, QUrl(kF1), f1_);
        if (!f2_.isNull())
            doc->addResource(QTextDocument::ImageResource, QUrl(kF2), f2_);
        if (!correspondences_.isNull())
            doc->addResource(QTextDocument::ImageResource, QUrl(kPair), correspondences_);
        QFont font = doc->defaultFont();
        font.setPointSizeF(9.0);
        doc->setDefaultFont(font);
        doc->setHtml(buildHtml(false, scale));
        doc->setTextWidth(kLayoutWidth);
        const QSizeF size = doc->size();
        if (size.height() <= size.width() * pageAspect)
            break;
    }
    return doc;
}

void DecisionReport::paintPage(QPainter& painter, const QSizeF& page) const {
    const auto doc = layOut(page.height() / page.width());
    const QSizeF size = doc->size();
    const double scale = std::min(page.width() / size.width(), page.height() / size.height());
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.scale(scale, scale);
    doc->drawContents(&painter, QRectF(QPointF(0, 0), size));
    painter.restore();
}

bool DecisionReport::writeHtml(const QString& path) {
    error_.clear();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        error_ = tr("%1: cannot write the report (%2)").arg(path, file.errorString());
        return false;
    }
    file.write(html(true).toUtf8());
    if (!file.commit()) {
        error_ = tr("%1: cannot write the report (%2)").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool DecisionReport::writePdf(const QString& path) {
    error_.clear();
    {
        // QPrinter does not say why it fails: try the file first
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly)) {
            error_ = tr("%1: cannot write the report (%2)").arg(path, probe.errorString());
            return false;
        }
    }
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setOutputFileName(path);
    printer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                      QMarginsF(12, 12, 12, 12), QPageLayout::Millimeter));
    printer.setCreator(QStringLiteral("srs %1").arg(QString::fromLatin1(kVersion)));
    printer.setDocName(tr("Decision report — %1").arg(testName_));
    QPainter painter;
    if (!painter.begin(&printer)) {
        error_ = tr("%1: cannot write the PDF").arg(path);
        return false;
    }
    paintPage(painter, printer.pageLayout().paintRectPixels(printer.resolution()).size());
    if (!painter.end() || QFileInfo(path).size() == 0) {
        error_ = tr("%1: cannot write the PDF").arg(path);
        return false;
    }
    return true;
}

QImage DecisionReport::render(int width) const {
    width = std::max(width, 100);
    QImage image(width, int(std::lround(width * kA4Aspect)), QImage::Format_RGB32);
    image.fill(Qt::white);
    const double margin = width * 12.0 / 210.0;  // as the PDF's 12 mm
    QPainter painter(&image);
    painter.translate(margin, margin);
    paintPage(painter, QSizeF(width - 2 * margin, image.height() - 2 * margin));
    return image;
}

}  // namespace srs::widgets
