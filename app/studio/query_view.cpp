#include "query_view.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "scene_stages.hpp"
#include "srs/error.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/image/image_io.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/decision_report.hpp"
#include "srs/widgets/file_dialogs.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/match_statistics_model.hpp"
#include "srs/widgets/why_panel.hpp"

namespace srs::studio {

QueryView::QueryView(QWidget* parent)
    : StudioView(parent),
      f1_(new QLineEdit(this)),
      f2_(new QLineEdit(this)),
      run_(new QPushButton(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(this)),
      pairCaption_(new QLabel(this)),
      exportReport_(new QPushButton(this)),
      inspectTest_(new QPushButton(this)),
      panel_(new srs::widgets::DecisionPanel(this)),
      why_(new srs::widgets::WhyPanel(this)),
      pairView_(new srs::widgets::ImageView(this)),
      testLabel_(new QLabel(this)),
      browse1_(new QPushButton(QStringLiteral("…"), this)),
      browse2_(new QPushButton(QStringLiteral("…"), this)) {
    nameWidgets();
    layOut();
    connectSignals();
    retranslate();
}

void QueryView::nameWidgets() {
    setObjectName(QStringLiteral("queryView"));
    f1_->setObjectName(QStringLiteral("testFrame1"));
    f2_->setObjectName(QStringLiteral("testFrame2"));
    run_->setObjectName(QStringLiteral("queryButton"));
    progress_->setObjectName(QStringLiteral("queryProgress"));
    progress_->setRange(0, 0);
    progress_->setMaximumWidth(160);
    progress_->hide();
    cancel_->setObjectName(QStringLiteral("queryCancel"));
    cancel_->hide();
    panel_->setObjectName(QStringLiteral("queryDecision"));
    pairView_->setObjectName(QStringLiteral("correspondenceView"));
    pairCaption_->setObjectName(QStringLiteral("correspondenceCaption"));
    pairCaption_->setWordWrap(true);
    exportReport_->setObjectName(QStringLiteral("exportReport"));
    exportReport_->setEnabled(false);
    inspectTest_->setObjectName(QStringLiteral("inspectTest"));
    inspectTest_->setEnabled(false);
}

void QueryView::layOut() {
    auto* input = new QHBoxLayout;
    input->addWidget(testLabel_);
    input->addWidget(f1_, 2);
    input->addWidget(browse1_);
    input->addWidget(f2_, 2);
    input->addWidget(browse2_);
    input->addWidget(run_);
    input->addWidget(progress_);
    input->addWidget(cancel_);

    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    auto* toggles = new QHBoxLayout;
    toggles->addWidget(pairCaption_, 1);
    const char* names[3] = {"H", "S", "V"};
    for (int c = 0; c < 3; ++c) {
        channels_[c] = new QCheckBox(QLatin1String(names[c]), right);
        channels_[c]->setObjectName(QStringLiteral("channel%1").arg(QLatin1String(names[c])));
        channels_[c]->setChecked(true);
        toggles->addWidget(channels_[c]);
        connect(channels_[c], &QCheckBox::toggled, this, &QueryView::redraw);
    }
    toggles->addWidget(inspectTest_);
    toggles->addWidget(exportReport_);
    rightLayout->addLayout(toggles);
    rightLayout->addWidget(pairView_, 1);
    auto* left = new QSplitter(Qt::Vertical, this);  // the decision above, why below
    left->addWidget(panel_);
    left->addWidget(why_);
    left->setStretchFactor(0, 3);
    left->setStretchFactor(1, 2);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(left);
    splitter->addWidget(right);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(input);
    layout->addWidget(splitter, 1);
}

void QueryView::connectSignals() {
    auto pick = [this](QLineEdit* edit) {
        const QString path = srs::widgets::openFileName(
            this, tr("Test frame"), edit->text(),
            tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp);;All files (*)"));
        if (!path.isEmpty())
            edit->setText(path);
    };
    connect(browse1_, &QPushButton::clicked, this, [this, pick] { pick(f1_); });
    connect(browse2_, &QPushButton::clicked, this, [this, pick] { pick(f2_); });
    connect(run_, &QPushButton::clicked, this, [this] { query(f1_->text(), f2_->text()); });
    connect(cancel_, &QPushButton::clicked, this, &QueryView::cancel);
    connect(exportReport_, &QPushButton::clicked, this, &QueryView::exportReportInteractively);
    connect(inspectTest_, &QPushButton::clicked, this, [this] {
        if (!outcome_)
            return;
        QStringList frames{outcome_->f1};
        if (!outcome_->f2.isEmpty())
            frames << outcome_->f2;
        emit inspectRequested(frames, {}, {});
    });
    job_.attach(progress_, nullptr);  // Cancel drops the query's result (cancel())
    connect(panel_->table()->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (!current.isValid() || !outcome_ || !database_)
                    return;
                const auto* proxy =
                    qobject_cast<const QSortFilterProxyModel*>(panel_->table()->model());
                const int row = proxy ? proxy->mapToSource(current).row() : current.row();
                const auto& pi = outcome_->result.trace.pi;
                if (row < 0 || row >= int(pi.size()))
                    return;
                showReference(database_->indexOf(QString::fromStdString(pi[row].referenceId)));
            });
    connect(why_, &srs::widgets::WhyPanel::findingActivated, this, &QueryView::showFinding);
}

void QueryView::retranslate() {
    run_->setText(tr("&Query"));
    cancel_->setText(tr("Cancel"));
    exportReport_->setText(tr("Export report…"));
    inspectTest_->setText(tr("Inspect test"));
    inspectTest_->setToolTip(tr("Every stage of the test scene's encoding in the Inspector"));
    exportReport_->setToolTip(
        tr("A one-page report of this decision: the test frames, the correspondences shown, "
           "Π_s, Δ_s, Ξ_s, the explanation and the parameters (HTML or PDF)"));
    f1_->setPlaceholderText(tr("test frame f1"));
    f2_->setPlaceholderText(tr("f2 (optional: camera moved sideways)"));
    browse1_->setToolTip(tr("Choose the test frame f1"));
    browse2_->setToolTip(tr("Choose the test frame f2"));
    testLabel_->setText(tr("Test scene:"));
    if (outcome_)
        redraw();
    else if (database_ && !busy_ && lastError_.isEmpty())
        pairCaption_->setText(introText());
}

void QueryView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

QString QueryView::introText() const {
    return tr("Query a test scene against %1 (%2 references)")
        .arg(database_->path)
        .arg(database_->scenes.size());
}

void QueryView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    database_ = std::move(database);
    referenceFrames_.clear();
    outcome_.reset();
    why_->clear();
    exportReport_->setEnabled(false);
    inspectTest_->setEnabled(false);
    shownReference_ = -1;
    pairView_->setImage({});
    pairCaption_->setText(database_ ? introText() : QString());
}

void QueryView::query(const QString& f1, const QString& f2) {
    if (!database_) {
        lastError_ = tr("No database is open");
        emit failed(lastError_);
        return;
    }
    f1_->setText(f1);
    f2_->setText(f2);
    const auto database = database_;
    const Parameters parameters = database_->databaseParameters().parameters;
    busy_ = true;
    lastError_.clear();
    cancel_->show();
    run_->setEnabled(false);
    emit started(tr("Querying %1 against %2 references").arg(f1).arg(database_->scenes.size()));
    job_.start<QueryOutcome>(
        f1,
        [database, parameters, f1, f2](const JobStep&) {
            return queryTestScene(*database, parameters, f1, f2);
        },
        [this](QueryOutcome out) { done(std::make_shared<QueryOutcome>(std::move(out))); });
}

void QueryView::cancel() {
    if (!busy_)
        return;
    job_.drop();
    busy_ = false;
    cancel_->hide();
    run_->setEnabled(true);
    emit finished(tr("Query cancelled"));
}

void QueryView::done(std::shared_ptr<QueryOutcome> out) {
    busy_ = false;
    cancel_->hide();
    run_->setEnabled(true);
    if (!out->error.isEmpty()) {
        lastError_ = out->error;
        pairCaption_->setText(out->error);
        emit failed(out->error);
        return;
    }
    outcome_ = out;
    for (const auto& w : out->warnings)
        emit warned(tr("%1: %2").arg(QFileInfo(out->f1).fileName(), QString::fromStdString(w)));
    panel_->setTrace(out->result.trace, QString::fromStdString(out->parametersJson));
    why_->setExplanation(out->explanation);
    exportReport_->setEnabled(true);
    inspectTest_->setEnabled(true);
    const auto& trace = out->result.trace;
    int shown = 0;
    if (trace.candidate)
        shown = database_->indexOf(QString::fromStdString(trace.pi[*trace.candidate].referenceId));
    showReference(shown);
    emit finished(tr("%1 — encoded in %2 ms, queried in %3 ms")
                      .arg(srs::widgets::DecisionPanel::decisionText(trace.accepted()))
                      .arg(out->encodeMs, 0, 'f', 0)
                      .arg(out->result.milliseconds, 0, 'f', 0));
}

const cv::Mat& QueryView::referenceFrame(int index) {
    auto it = referenceFrames_.find(index);
    if (it != referenceFrames_.end())
        return it->second;
    cv::Mat frame;
    const auto& paths = database_->scenes[index].framePaths;
    try {
        if (!paths.empty())
            frame = readImage(paths[0]).bgr;
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
    }
    return referenceFrames_[index] = frame;
}

void QueryView::showReference(int referenceIndex) {
    if (!outcome_ || !database_ || referenceIndex < 0 ||
        referenceIndex >= int(outcome_->comparisonOf.size()) ||
        outcome_->comparisonOf[std::size_t(referenceIndex)] < 0)
        return;
    shownReference_ = referenceIndex;
    redraw();
}

void QueryView::showFinding(int index) {
    if (!outcome_ || !database_ || index < 0 || index >= int(outcome_->explanation.findings.size()))
        return;
    const Finding& finding = outcome_->explanation.findings[std::size_t(index)];
    if (finding.stage == FindingStage::TestEncoding) {  // its stage map, in the Inspector
        QStringList frames{outcome_->f1};
        if (!outcome_->f2.isEmpty())
            frames << outcome_->f2;
        emit inspectRequested(frames, {}, stageTitleFor(finding));
        return;
    }
    const auto& trace = outcome_->result.trace;
    std::string reference = finding.reference;
    if (reference.empty() && finding.stage == FindingStage::Decision && trace.candidate)
        reference = trace.pi[*trace.candidate].referenceId;
    if (finding.channel >= 0 && finding.channel < 3)
        for (int c = 0; c < 3; ++c) {
            const QSignalBlocker quiet(channels_[c]);  // one redraw below, not three
            channels_[c]->setChecked(c == finding.channel);
        }
    if (reference.empty()) {
        redraw();
        return;
    }
    // its Π_s row, selected (which shows its correspondences, as a click on the row does)
    for (int row = 0; row < int(trace.pi.size()); ++row) {
        if (trace.pi[std::size_t(row)].referenceId != reference)
            continue;
        const auto* proxy = qobject_cast<const QSortFilterProxyModel*>(panel_->table()->model());
        const QModelIndex source = panel_->model()->index(row, 0);
        panel_->table()->setCurrentIndex(proxy ? proxy->mapFromSource(source) : source);
        break;
    }
    showReference(database_->indexOf(QString::fromStdString(reference)));
}

void QueryView::redraw() {
    if (!outcome_ || shownReference_ < 0)
        return;
    const auto& comparison =
        outcome_->result
            .comparisons[std::size_t(outcome_->comparisonOf[std::size_t(shownReference_)])];
    const cv::Mat& reference = referenceFrame(shownReference_);
    const QString name = QString::fromStdString(database_->scenes[shownReference_].name);
    std::vector<cv::Point2f> p1, p2;
    std::array<int, 3> perChannel{};
    for (const auto& m : comparison.matching.rows) {
        const int c = static_cast<int>(m.channel);
        ++perChannel[c];
        if (!channels_[c]->isChecked())
            continue;
        p1.emplace_back(float(m.x1), float(m.y1));
        p2.emplace_back(float(m.x2), float(m.y2));
    }
    shownLines_ = int(p1.size());
    for (int c = 0; c < 3; ++c)
        channels_[c]->setText(QStringLiteral("%1 (%2)")
                                  .arg(QLatin1String(c == 0   ? "H"
                                                     : c == 1 ? "S"
                                                              : "V"))
                                  .arg(perChannel[c]));
    const auto& row = comparison.row;
    if (reference.empty()) {
        pairView_->setImage(widgets::matToImage(outcome_->testFrame));
        pairCaption_->setText(
            tr("test | %1: reference frame unreadable (%2)").arg(name, lastError_));
        return;
    }
    pairView_->setImage(
        widgets::matToImage(drawCorrespondences(outcome_->testFrame, reference, p1, p2)));
    QString warnings;  // the test encoder's (frames in the other order, no depth, ...)
    for (const auto& w : outcome_->warnings)
        warnings += QStringLiteral("<br>⚠ ") + QString::fromStdString(w).toHtmlEscaped();
    pairCaption_->setText(
        tr("test (left) | <b>%1</b> (right): %2 verified matches shown, N% = %3, G_c = %4")
            .arg(name.toHtmlEscaped())
            .arg(shownLines_)
            .arg(row.nPercent, 0, 'f', 1)
            .arg(row.gc, 0, 'f', 3) +
        warnings);
}

}  // namespace srs::studio

namespace srs::studio {

bool QueryView::exportReport(const QString& path) {
    lastError_.clear();
    if (!outcome_ || !database_) {
        lastError_ = tr("No query result to report");
        return false;
    }
    const auto& out = *outcome_;
    widgets::DecisionReport report;
    QString name = QFileInfo(out.f1).fileName();
    if (!out.f2.isEmpty())
        name += QStringLiteral(" → ") + QFileInfo(out.f2).fileName();
    report.setTestName(name);
    report.setFrames(widgets::matToImage(out.testFrame), widgets::matToImage(out.testFrame2));
    if (shownReference_ >= 0 && !pairView_->image().isNull()) {
        const auto& row =
            out.result.comparisons[std::size_t(out.comparisonOf[std::size_t(shownReference_)])].row;
        QStringList channels;
        for (const auto* toggle : channels_)
            if (toggle->isChecked())
                channels << toggle->text().section(QLatin1Char(' '), 0, 0);
        report.setCorrespondences(
            pairView_->image(),
            tr("test (left) | %1 (right): %2 verified matches shown (channels %3), N% = %4, "
               "G_c = %5")
                .arg(QString::fromStdString(database_->scenes[shownReference_].name))
                .arg(shownLines_)
                .arg(channels.isEmpty() ? tr("none") : channels.join(QLatin1Char(' ')))
                .arg(row.nPercent, 0, 'f', 1)
                .arg(row.gc, 0, 'f', 3));
    }
    report.setTrace(out.result.trace);
    report.setParametersJson(QString::fromStdString(out.parametersJson));
    report.addDetail(tr("test frames"),
                     out.f2.isEmpty() ? out.f1 : out.f1 + QStringLiteral(", ") + out.f2);
    report.addDetail(tr("database"),
                     tr("%1 (%2 references)").arg(database_->path).arg(database_->scenes.size()));
    report.addDetail(tr("RANSAC seed"), QStringLiteral("0"));
    report.addDetail(tr("timings"), tr("encoded in %1 ms, queried in %2 ms")
                                        .arg(out.encodeMs, 0, 'f', 0)
                                        .arg(out.result.milliseconds, 0, 'f', 0));
    const bool pdf = path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive);
    if (!(pdf ? report.writePdf(path) : report.writeHtml(path))) {
        lastError_ = report.lastError();
        return false;
    }
    return true;
}

bool QueryView::exportTables(const QString& directory) {
    lastError_.clear();
    if (!outcome_) {
        lastError_ = tr("No query result to export");
        return false;
    }
    if (!panel_->exportTables(directory)) {
        lastError_ = panel_->lastError();
        return false;
    }
    return true;
}

void QueryView::exportReportInteractively() {
    QString selected;
    QString path = srs::widgets::saveFileName(this, tr("Export decision report"), QString(),
                                              tr("HTML (*.html);;PDF (*.pdf)"), &selected);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += selected.contains(QLatin1String("pdf")) ? QStringLiteral(".pdf")
                                                        : QStringLiteral(".html");
    if (!exportReport(path)) {
        QMessageBox::warning(this, tr("Export report"), lastError_);
        return;
    }
    emit finished(tr("Report written to %1").arg(path));
}

}  // namespace srs::studio
