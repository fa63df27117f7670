#pragma once
// A one-page decision report for a test scene: the test frames, the
// correspondences with a reference, Π_s, Δ_s, Ξ_s with t_rank, D_t and D_min,
// the decision and its explanation, and the parameters of the run. As a
// self-contained HTML file (images as base64 PNG data URIs), as a one-page
// A4 PDF (QPrinter) or as a picture of that page.
#include <QCoreApplication>
#include <QImage>
#include <QList>
#include <QPair>
#include <QString>
#include <memory>

#include "srs/decision/decision_trace.hpp"

class QPainter;
class QTextDocument;

namespace srs::widgets {

class DecisionReport {
    Q_DECLARE_TR_FUNCTIONS(DecisionReport)
  public:
    DecisionReport() = default;

    /// The test scene's name (its file or manifest id).
    void setTestName(const QString& name) { testName_ = name; }
    /// The test frames; f2 is optional (a single-frame test).
    void setFrames(const QImage& f1, const QImage& f2 = {});
    /// The test and a reference side by side with their correspondences, and
    /// what it shows (plain text).
    void setCorrespondences(const QImage& image, const QString& caption);
    void setTrace(const DecisionTrace& trace) { trace_ = trace; }
    /// The JSON of the Parameters the run used (recorded in every output).
    void setParametersJson(const QString& json) { parametersJson_ = json; }
    /// A line "key: value" under the title (database, seed, timings, ...).
    void addDetail(const QString& key, const QString& value);

    /// The report as HTML. embedImages: images as data:image/png;base64 URIs
    /// (a self-contained file); otherwise as the resource names the
    /// QTextDocument of writePdf/render is given ("srs-report:f1", ...).
    [[nodiscard]] QString html(bool embedImages = true) const;
    /// Writes html(true) as UTF-8. False with lastError() naming the file.
    bool writeHtml(const QString& path);
    /// An A4 PDF of exactly one page (images shrunk, then the whole page scaled
    /// so that everything fits). False with lastError() naming the file.
    bool writePdf(const QString& path);
    /// The page drawn into an image `width` pixels wide, A4 proportions,
    /// white background: what the PDF shows.
    [[nodiscard]] QImage render(int width = 1240) const;

    [[nodiscard]] QString lastError() const { return error_; }

  private:
    [[nodiscard]] QString buildHtml(bool embedImages, double imageScale) const;
    /// The Π_s table, Δ_s, and Ξ_s with the thresholds, as HTML.
    [[nodiscard]] static QString piHtml(const DecisionTrace& t);
    [[nodiscard]] static QString deltaHtml(const DecisionTrace& t);
    [[nodiscard]] static QString xiHtml(const DecisionTrace& t);
    [[nodiscard]] std::unique_ptr<QTextDocument> layOut(double pageAspect) const;
    void paintPage(QPainter& painter, const QSizeF& page) const;

    QString testName_;
    QImage f1_, f2_, correspondences_;
    QString correspondenceCaption_;
    DecisionTrace trace_;
    QString parametersJson_;
    QList<QPair<QString, QString>> details_;
    QString error_;
};

}  // namespace srs::widgets
