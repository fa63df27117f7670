#include "stepper_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>
#include <limits>

#include "srs/decision/scene_decision.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/widgets/decision_panel.hpp"

namespace srs::studio {

namespace {
enum Column { TestId, Expect, Decision, Matched, GCand, DT, Verdict, ColumnCount };

QString joined(const std::vector<std::string>& v) {
    QStringList out;
    for (const auto& s : v)
        out << QString::fromStdString(s);
    return out.isEmpty() ? QStringLiteral("— (negative)") : out.join(QStringLiteral(", "));
}

QString percent(double x) {
    return std::isnan(x) ? QStringLiteral("n/a") : QString::number(x, 'f', 1) + QLatin1Char('%');
}
}  // namespace

bool decisionIsCorrect(const SteppedTest& test) {
    if (!test.error.isEmpty())
        return false;
    const bool positive = !test.expect.empty();
    if (!positive)
        return !test.trace.accepted();
    const auto* match = test.trace.match();
    if (match == nullptr)
        return false;
    return std::find(test.expectedPlaces.begin(), test.expectedPlaces.end(), match->place) !=
               test.expectedPlaces.end() ||
           std::find(test.expect.begin(), test.expect.end(), match->referenceId) !=
               test.expect.end();
}

StepperSummary summarise(const std::vector<SteppedTest>& tests) {
    StepperSummary s;
    for (const auto& t : tests) {
        const bool positive = !t.expect.empty();
        (positive ? s.positives : s.negatives) += 1;
        if (t.correct)
            (positive ? s.correctPositives : s.correctNegatives) += 1;
        if (t.error.isEmpty())
            ++s.decided;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.pAcc = s.positives ? 100.0 * s.correctPositives / s.positives : nan;
    s.pRej = s.negatives ? 100.0 * s.correctNegatives / s.negatives : nan;
    const int n = s.positives + s.negatives;
    s.pOverall = n ? 100.0 * (s.correctPositives + s.correctNegatives) / n : nan;
    return s;
}

StepperView::StepperView(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      tPercent_(new QDoubleSpinBox(this)),
      nTop_(new QSpinBox(this)),
      dMin_(new QDoubleSpinBox(this)),
      dMinAmbiguous_(new QDoubleSpinBox(this)),
      variant_(new QComboBox(this)),
      onlyWrong_(new QCheckBox(tr("only wrong decisions"), this)),
      previous_(new QPushButton(tr("◀ Previous"), this)),
      next_(new QPushButton(tr("Next ▶"), this)),
      summaryLabel_(new QLabel(this)),
      table_(new QTableWidget(this)),
      panel_(new srs::widgets::DecisionPanel(this)) {
    setObjectName(QStringLiteral("stepperView"));
    title_->setObjectName(QStringLiteral("stepperTitle"));
    title_->setText(tr("File ▸ Open test set… (a recognition manifest)"));
    progress_->setObjectName(QStringLiteral("stepperProgress"));
    progress_->setMaximumWidth(220);
    progress_->hide();
    cancel_->setObjectName(QStringLiteral("stepperCancel"));
    cancel_->hide();
    const DecisionParameters defaults;
    tPercent_->setObjectName(QStringLiteral("tPercent"));
    tPercent_->setRange(0, 100);
    tPercent_->setDecimals(1);
    tPercent_->setValue(defaults.tPercent);
    nTop_->setObjectName(QStringLiteral("nTop"));
    nTop_->setRange(1, 100);
    nTop_->setValue(defaults.nTop);
    dMin_->setObjectName(QStringLiteral("dMin"));
    dMin_->setRange(0, 1);
    dMin_->setDecimals(3);
    dMin_->setSingleStep(0.005);
    dMin_->setValue(defaults.dMin);
    dMinAmbiguous_->setObjectName(QStringLiteral("dMinAmbiguous"));
    dMinAmbiguous_->setRange(0, 1);
    dMinAmbiguous_->setDecimals(3);
    dMinAmbiguous_->setSingleStep(0.005);
    dMinAmbiguous_->setValue(defaults.dMinAmbiguous);
    onlyWrong_->setObjectName(QStringLiteral("onlyWrong"));
    variant_->setObjectName(QStringLiteral("variant"));
    variant_->setToolTip(
        tr("Variants that change only the decision (sec 7.3); the channel and "
           "ablation variants need another encoding"));
    for (const auto& name : allVariantNames()) {
        const Variant v = variantFromName(name);
        if (!v.changesEncoding() && v.rule != DecisionRule::BagOfWords)
            variant_->addItem(QString::fromStdString(name));
    }
    previous_->setObjectName(QStringLiteral("previousTest"));
    previous_->setShortcut(QKeySequence(Qt::Key_PageUp));
    next_->setObjectName(QStringLiteral("nextTest"));
    next_->setShortcut(QKeySequence(Qt::Key_PageDown));
    summaryLabel_->setObjectName(QStringLiteral("stepperSummary"));
    summaryLabel_->setTextFormat(Qt::RichText);
    table_->setObjectName(QStringLiteral("stepperTable"));
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels({tr("test"), tr("expect"), tr("decision"), tr("matched"),
                                       tr("G_cand"), tr("D_t"), tr("verdict")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();

    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(progress_);
    head->addWidget(cancel_);
    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("t_%"), this));
    controls->addWidget(tPercent_);
    controls->addWidget(new QLabel(tr("N_top"), this));
    controls->addWidget(nTop_);
    controls->addWidget(new QLabel(tr("D_min"), this));
    controls->addWidget(dMin_);
    controls->addWidget(new QLabel(tr("D*_min"), this));
    controls->addWidget(dMinAmbiguous_);
    controls->addWidget(new QLabel(tr("variant"), this));
    controls->addWidget(variant_);
    controls->addSpacing(12);
    controls->addWidget(onlyWrong_);
    controls->addStretch(1);
    controls->addWidget(previous_);
    controls->addWidget(next_);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(table_, 1);
    leftLayout->addWidget(summaryLabel_);
    splitter->addWidget(left);
    splitter->addWidget(panel_);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    splitter->setSizes({540, 740});
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(head);
    layout->addLayout(controls);
    layout->addWidget(splitter, 1);

    for (auto* box : {tPercent_, dMin_, dMinAmbiguous_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &StepperView::redecide);
    connect(nTop_, &QSpinBox::valueChanged, this, &StepperView::redecide);
    connect(variant_, &QComboBox::currentIndexChanged, this, &StepperView::redecide);
    connect(onlyWrong_, &QCheckBox::toggled, this, &StepperView::setOnlyWrong);
    connect(previous_, &QPushButton::clicked, this, &StepperView::previous);
    connect(next_, &QPushButton::clicked, this, &StepperView::next);
    connect(cancel_, &QPushButton::clicked, this, &StepperView::cancel);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
        if (row >= 0 && row != current_) {
            current_ = row;
            showCurrent();
        }
    });
    using Watcher = QFutureWatcher<std::shared_ptr<std::vector<SteppedTest>>>;
    connect(&watcher_, &Watcher::finished, this, &StepperView::done);
    connect(&watcher_, &Watcher::progressValueChanged, progress_, &QProgressBar::setValue);
    connect(&watcher_, &Watcher::progressRangeChanged, progress_, &QProgressBar::setRange);
    connect(&watcher_, &Watcher::progressTextChanged, this, [this](const QString& text) {
        title_->setText(tr("%1 — %2").arg(manifestPath_, text));
    });
}

void StepperView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    database_ = std::move(database);
}

bool StepperView::openManifest(const QString& path) {
    if (!database_) {
        lastError_ = tr("%1: open a reference database first").arg(path);
        emit failed(lastError_);
        return false;
    }
    RecognitionManifest manifest;
    try {
        manifest = readRecognitionManifest(path.toStdString());
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        if (!lastError_.contains(path))
            lastError_ = path + QStringLiteral(": ") + lastError_;
        emit failed(lastError_);
        return false;
    }
    if (busy_)
        cancel();
    manifestPath_ = path;
    lastError_.clear();
    busy_ = true;
    tests_.clear();
    refreshTable();
    progress_->setRange(0, int(manifest.tests.size()));
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    title_->setText(tr("%1 — encoding %2 tests…").arg(path).arg(manifest.tests.size()));
    emit started(tr("Encoding and querying %1 tests of %2").arg(manifest.tests.size()).arg(path));
    const auto database = database_;
    const Parameters parameters = database_->parameters(0);
    using Result = std::shared_ptr<std::vector<SteppedTest>>;
    watcher_.setFuture(
        QtConcurrent::run([database, parameters, manifest](QPromise<Result>& promise) {
            auto tests = std::make_shared<std::vector<SteppedTest>>();
            promise.setProgressRange(0, int(manifest.tests.size()));
            for (std::size_t i = 0; i < manifest.tests.size(); ++i) {
                if (promise.isCanceled())
                    return;
                const auto& t = manifest.tests[i];
                promise.setProgressValueAndText(int(i), QString::fromStdString(t.id));
                SteppedTest s;
                s.id = t.id;
                s.expect = t.expect;
                s.expectedPlaces = manifest.expectedPlaces(t);
                try {
                    const SceneCapture capture = loadSceneCapture(
                        t.frames[0], t.frames.size() > 1 ? t.frames[1] : std::filesystem::path());
                    const SceneEncoding encoding = encodeScene(capture, parameters);
                    s.pi = queryScene(encoding.cell, database->references, parameters, Variant{}, 0)
                               .trace.pi;
                } catch (const std::exception& e) {
                    s.error = QString::fromStdString(e.what());
                }
                tests->push_back(std::move(s));
            }
            promise.setProgressValue(int(manifest.tests.size()));
            promise.addResult(tests);
        }));
    return true;
}

void StepperView::cancel() {
    if (!busy_)
        return;
    watcher_.cancel();
    busy_ = false;
    progress_->hide();
    cancel_->hide();
    title_->setText(tr("%1 — cancelled").arg(manifestPath_));
    emit finished(tr("Test set cancelled"));
}

void StepperView::done() {
    if (watcher_.isCanceled() || watcher_.future().resultCount() == 0)
        return;
    busy_ = false;
    progress_->hide();
    cancel_->hide();
    tests_ = *watcher_.result();
    title_->setText(tr("%1 — %2 tests").arg(manifestPath_).arg(tests_.size()));
    current_ = tests_.empty() ? -1 : 0;
    redecide();
    emit finished(
        tr("Decided %1 tests: P_overall %2").arg(tests_.size()).arg(percent(summary_.pOverall)));
}

DecisionParameters StepperView::decisionParameters() const {
    DecisionParameters p = database_ ? database_->parameters(0).decision : DecisionParameters{};
    p.tPercent = tPercent_->value();
    p.nTop = nTop_->value();
    p.dMin = dMin_->value();
    p.dMinAmbiguous = dMinAmbiguous_->value();
    return p;
}

void StepperView::setDecisionParameters(const DecisionParameters& p) {
    {
        const QSignalBlocker a(tPercent_), b(nTop_), c(dMin_), d(dMinAmbiguous_);
        tPercent_->setValue(p.tPercent);
        nTop_->setValue(p.nTop);
        dMin_->setValue(p.dMin);
        dMinAmbiguous_->setValue(p.dMinAmbiguous);
    }
    redecide();
}

bool StepperView::setVariant(const QString& name) {
    const int index = variant_->findText(name);
    if (index < 0)
        return false;
    variant_->setCurrentIndex(index);
    redecide();
    return true;
}

Variant StepperView::variant() const {
    return variantFromName(variant_->currentText().toStdString());
}

void StepperView::redecide() {
    const DecisionParameters parameters = decisionParameters();
    const Variant v = variant();
    for (auto& t : tests_) {
        if (t.error.isEmpty())
            t.trace = decideScene(t.pi, parameters, v);
        t.correct = decisionIsCorrect(t);
    }
    summary_ = summarise(tests_);
    summaryLabel_->setText(
        tr("<b>P_acc</b> %1 (%2/%3) &nbsp; <b>P_rej</b> %4 (%5/%6) &nbsp; <b>P_overall</b> %7")
            .arg(percent(summary_.pAcc))
            .arg(summary_.correctPositives)
            .arg(summary_.positives)
            .arg(percent(summary_.pRej))
            .arg(summary_.correctNegatives)
            .arg(summary_.negatives)
            .arg(percent(summary_.pOverall)));
    refreshTable();
    showCurrent();
}

void StepperView::refreshTable() {
    const QSignalBlocker block(table_);
    table_->setRowCount(int(tests_.size()));
    for (int r = 0; r < int(tests_.size()); ++r) {
        const auto& t = tests_[r];
        const auto* match = t.trace.match();
        const QString decision =
            t.error.isEmpty() ? QString::fromLatin1(toString(t.trace.decision)) : tr("error");
        const QStringList cells{
            QString::fromStdString(t.id),
            joined(t.expect),
            decision,
            match ? QString::fromStdString(match->referenceId) : QString(),
            t.error.isEmpty() ? QString::number(t.trace.gCand, 'f', 3) : QString(),
            t.error.isEmpty() ? QString::number(t.trace.dT, 'f', 3) : QString(),
            t.correct ? tr("right") : tr("wrong")};
        for (int c = 0; c < ColumnCount; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (!t.error.isEmpty())
                item->setToolTip(t.error);
            if (c == Verdict)
                item->setBackground(t.correct ? QColor(200, 240, 200) : QColor(250, 200, 200));
            table_->setItem(r, c, item);
        }
        table_->setRowHidden(r, onlyWrong_->isChecked() && t.correct);
    }
    if (current_ >= 0 && current_ < table_->rowCount())
        table_->selectRow(current_);
}

void StepperView::showCurrent() {
    if (current_ < 0 || current_ >= int(tests_.size()))
        return;
    const auto& t = tests_[current_];
    if (t.error.isEmpty())
        panel_->setTrace(t.trace);
    const QSignalBlocker block(table_);
    table_->selectRow(current_);
    title_->setText(
        tr("%1 — test %2 of %3: <b>%4</b>%5")
            .arg(manifestPath_)
            .arg(current_ + 1)
            .arg(tests_.size())
            .arg(QString::fromStdString(t.id).toHtmlEscaped())
            .arg(t.error.isEmpty() ? QString() : QStringLiteral(" — ") + t.error.toHtmlEscaped()));
}

void StepperView::setCurrent(int test) {
    if (test < 0 || test >= int(tests_.size()))
        return;
    current_ = test;
    showCurrent();
}

bool StepperView::setCurrent(const QString& testId) {
    for (int i = 0; i < int(tests_.size()); ++i)
        if (QString::fromStdString(tests_[i].id) == testId) {
            setCurrent(i);
            return true;
        }
    return false;
}

void StepperView::next() {
    for (int i = current_ + 1; i < int(tests_.size()); ++i)
        if (!table_->isRowHidden(i))
            return setCurrent(i);
}

void StepperView::previous() {
    for (int i = current_ - 1; i >= 0; --i)
        if (!table_->isRowHidden(i))
            return setCurrent(i);
}

void StepperView::setOnlyWrong(bool on) {
    if (onlyWrong_->isChecked() != on) {
        const QSignalBlocker block(onlyWrong_);
        onlyWrong_->setChecked(on);
    }
    refreshTable();
    if (on && current_ >= 0 && current_ < int(tests_.size()) && tests_[current_].correct) {
        for (int i = 0; i < int(tests_.size()); ++i)
            if (!tests_[i].correct)
                return setCurrent(i);
    }
}

int StepperView::visibleRows() const {
    int n = 0;
    for (int r = 0; r < table_->rowCount(); ++r)
        n += table_->isRowHidden(r) ? 0 : 1;
    return n;
}

}  // namespace srs::studio
