#include "stepper_view.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "srs/decision/scene_decision.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/why_panel.hpp"

namespace srs::studio {

namespace {
QString percent(double x) {
    return std::isnan(x) ? QCoreApplication::translate("srs::studio::StepperView", "n/a")
                         : QString::number(x, 'f', 1) + QLatin1Char('%');
}
}  // namespace

struct StepperView::JobResult {
    std::shared_ptr<const StepperEncodings> encodings;
    bool encoded = false;  ///< this job made the encodings
    std::string matchingKey;
    std::vector<SteppedTest> tests;
};

StepperView::StepperView(QWidget* parent)
    : StudioView(parent),
      title_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(this)),
      tPercent_(new QDoubleSpinBox(this)),
      nTop_(new QSpinBox(this)),
      dMin_(new QDoubleSpinBox(this)),
      dMinAmbiguous_(new QDoubleSpinBox(this)),
      variant_(new QComboBox(this)),
      dRatio_(new QDoubleSpinBox(this)),
      iterations_(new QSpinBox(this)),
      shownRun_(new QSpinBox(this)),
      onlyWrong_(new QCheckBox(this)),
      previous_(new QPushButton(this)),
      next_(new QPushButton(this)),
      inspectTest_(new QPushButton(this)),
      summaryLabel_(new QLabel(this)),
      table_(new QTableWidget(this)),
      panel_(new srs::widgets::DecisionPanel(this)),
      why_(new srs::widgets::WhyPanel(this)) {
    setObjectName(QStringLiteral("stepperView"));
    title_->setObjectName(QStringLiteral("stepperTitle"));
    prepareProgress(progress_, cancel_, QStringLiteral("stepper"));
    prepareControls();
    auto* head = new QHBoxLayout;
    head->addWidget(title_, 1);
    head->addWidget(progress_);
    head->addWidget(cancel_);
    QHBoxLayout* controls = buildControlsRow();
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(table_, 1);
    leftLayout->addWidget(summaryLabel_);
    splitter->addWidget(left);
    auto* right = new QSplitter(Qt::Vertical, this);  // the decision above, why below
    right->addWidget(panel_);
    right->addWidget(why_);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    splitter->addWidget(right);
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
    connect(dRatio_, &QDoubleSpinBox::valueChanged, this, &StepperView::redecide);
    connect(iterations_, &QSpinBox::valueChanged, this, &StepperView::redecide);
    connect(shownRun_, &QSpinBox::valueChanged, this, [this] { decideAll(); });
    connect(onlyWrong_, &QCheckBox::toggled, this, &StepperView::setOnlyWrong);
    connect(previous_, &QPushButton::clicked, this, &StepperView::previous);
    connect(next_, &QPushButton::clicked, this, &StepperView::next);
    connect(inspectTest_, &QPushButton::clicked, this, [this] {
        if (current_ < 0 || current_ >= int(manifest_.tests.size()))
            return;
        const auto& test = manifest_.tests[std::size_t(current_)];
        QStringList frames;
        for (const auto& f : test.frames)
            frames << QString::fromStdString(f.string());
        emit inspectRequested(frames, tr("test %1").arg(QString::fromStdString(test.id)), {});
    });
    connect(cancel_, &QPushButton::clicked, this, &StepperView::cancel);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
        if (row >= 0 && row != current_) {
            current_ = row;
            showCurrent();
        }
    });
    job_.attach(progress_, nullptr, title_);  // Cancel: cancel() (the title says so)
    retranslate();
}

void StepperView::prepareControls() {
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
    for (const auto& name : allVariantNames()) {
        const Variant v = variantFromName(name);
        if (v.rule != DecisionRule::BagOfWords)
            variant_->addItem(QString::fromStdString(name));
    }
    const FeatureParameters featureDefaults;
    dRatio_->setObjectName(QStringLiteral("dRatio"));
    dRatio_->setRange(0.05, 1.0);
    dRatio_->setDecimals(2);
    dRatio_->setSingleStep(0.01);
    dRatio_->setValue(featureDefaults.dRatio);
    iterations_->setObjectName(QStringLiteral("iterations"));
    iterations_->setRange(1, 100);
    iterations_->setValue(1);
    shownRun_->setObjectName(QStringLiteral("shownRun"));
    shownRun_->setRange(1, 1);
    previous_->setObjectName(QStringLiteral("previousTest"));
    previous_->setShortcut(QKeySequence(Qt::Key_PageUp));
    next_->setObjectName(QStringLiteral("nextTest"));
    inspectTest_->setObjectName(QStringLiteral("stepperInspectTest"));
    next_->setShortcut(QKeySequence(Qt::Key_PageDown));
    summaryLabel_->setObjectName(QStringLiteral("stepperSummary"));
    summaryLabel_->setTextFormat(Qt::RichText);
    table_->setObjectName(QStringLiteral("stepperTable"));
    table_->setColumnCount(ColumnCount);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
}

QHBoxLayout* StepperView::buildControlsRow() {
    auto* controls = new QHBoxLayout;
    auto control = [&](const char* label, QWidget* box) {
        auto* l = new QLabel(this);
        l->setBuddy(box);
        labels_.push_back({l, label});
        controls->addWidget(l);
        controls->addWidget(box);
    };
    control(QT_TR_NOOP("t_%"), tPercent_);
    control(QT_TR_NOOP("N_top"), nTop_);
    control(QT_TR_NOOP("D_min"), dMin_);
    control(QT_TR_NOOP("D*_min"), dMinAmbiguous_);
    control(QT_TR_NOOP("variant"), variant_);
    control(QT_TR_NOOP("d_ratio"), dRatio_);
    control(QT_TR_NOOP("N_iter"), iterations_);
    control(QT_TR_NOOP("run"), shownRun_);
    controls->addSpacing(12);
    controls->addWidget(onlyWrong_);
    controls->addStretch(1);
    controls->addWidget(previous_);
    controls->addWidget(next_);
    controls->addWidget(inspectTest_);
    return controls;
}

void StepperView::retranslate() {
    cancel_->setText(tr("Cancel"));
    onlyWrong_->setText(tr("only wrong decisions"));
    previous_->setText(tr("◀ Previous"));
    next_->setText(tr("Next ▶"));
    inspectTest_->setText(tr("Inspect test"));
    inspectTest_->setToolTip(tr("Every stage of the shown test's encoding in the Inspector"));
    variant_->setToolTip(
        tr("The variants of sec 7.3 and the ablations: decision-only ones decide again at "
           "once, channel variants re-match, no_roi and no_depth_weight re-encode"));
    dRatio_->setToolTip(tr("d_ratio of the test-reference matching: re-matches every test"));
    iterations_->setToolTip(tr("N_iter: runs of every test, run k seeds RANSAC with k (sec 7.2)"));
    shownRun_->setToolTip(tr("The run whose Π_s and decision are shown"));
    table_->setHorizontalHeaderLabels({tr("test"), tr("expect"), tr("decision"), tr("matched"),
                                       tr("G_cand"), tr("D_t"), tr("verdict")});
    for (const auto& [label, text] : labels_)
        label->setText(tr(text));
    if (manifestPath_.isEmpty()) {
        title_->setText(tr("File ▸ Open test set… (a recognition manifest)"));
    } else if (!busy_ && !tests_.empty()) {
        updateSummary();
        refreshTable();
        showCurrent();
    }
}

void StepperView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void StepperView::updateSummary() {
    summaryLabel_->setText(
        tr("<b>P_acc</b> %1 (%2/%3) &nbsp; <b>P_rej</b> %4 (%5/%6) &nbsp; <b>P_overall</b> %7 "
           "&nbsp; over %n run(s)",
           nullptr, summary_.runs)
            .arg(percent(summary_.pAcc))
            .arg(summary_.correctPositives)
            .arg(summary_.positives * summary_.runs)
            .arg(percent(summary_.pRej))
            .arg(summary_.correctNegatives)
            .arg(summary_.negatives * summary_.runs)
            .arg(percent(summary_.pOverall)));
}

void StepperView::setDatabase(std::shared_ptr<const StudioDatabase> database) {
    if (busy_)
        cancel();
    database_ = std::move(database);
    encodings_.clear();  // the references changed
    computedMatchingKey_.clear();
    // The rows shown were decided against the old references (a scene renamed, deleted,
    // re-encoded, added): marked stale, and matched again against the new ones.
    if (!tests_.empty())
        setStale(true);
    if (database_ && !manifest_.tests.empty())
        startJob();
}

void StepperView::setStale(bool stale) {
    table_->setEnabled(!stale);
    panel_->setEnabled(!stale);
    why_->setEnabled(!stale);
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
    manifest_ = std::move(manifest);
    encodings_.clear();
    computedMatchingKey_.clear();
    lastError_.clear();
    tests_.clear();
    current_ = -1;
    refreshTable();
    startJob();
    return true;
}

std::string StepperView::matchingKey() const {
    // Not the channels: every channel is matched, each mask decided from that.
    return variant().encodingKey() + "|" + std::to_string(dRatio_->value()) + "|" +
           std::to_string(iterations_->value());
}

std::vector<std::string> StepperView::cachedEncodings() const {
    std::vector<std::string> keys;
    for (const auto& [key, e] : encodings_)
        keys.push_back(key);
    return keys;
}

QString StepperView::jobDescription(bool encoded, const Variant& v) const {
    const int nTests = int(manifest_.tests.size());
    const int runs = iterations_->value();
    if (encoded)
        return tr("matching %1 tests × %2 runs against %3 references (d_ratio %4, %5)…")
            .arg(nTests)
            .arg(runs)
            .arg(int(database_->scenes.size()))
            .arg(dRatio_->value())
            .arg(QString::fromStdString(v.name));
    return tr("encoding (%1) and matching %2 tests × %3 runs…")
        .arg(QString::fromStdString(v.encodingKey()))
        .arg(nTests)
        .arg(runs);
}

void StepperView::startJob() {
    if (!database_ || manifest_.tests.empty())
        return;
    if (busy_)
        cancel();
    const Variant v = variant();
    const std::string key = v.encodingKey();
    const auto cached = encodings_.count(key) ? encodings_.at(key) : nullptr;
    const int runs = iterations_->value();
    const int nTests = int(manifest_.tests.size());
    const int nRefs = int(database_->scenes.size());
    const int encodeSteps = cached ? 0 : nTests + (key == "srs" ? 0 : nRefs);
    const int total = encodeSteps + nTests * runs;
    busy_ = true;
    cancel_->show();
    setStale(true);  // the rows shown are the previous matching's until this one ends
    const QString what = jobDescription(cached != nullptr, v);
    emit started(tr("%1: %2").arg(manifestPath_, what));
    const auto database = database_;
    const RecognitionManifest manifest = manifest_;
    Parameters parameters = database_->databaseParameters().parameters;
    parameters.features.dRatio = dRatio_->value();
    const Parameters encodingParameters = database_->databaseParameters().parameters;
    const std::string mKey = matchingKey();
    std::vector<StepperReference> sources;  // an ablation re-encodes the references' frames
    if (key != "srs")
        for (const auto& scene : database_->scenes)
            sources.push_back({{scene.name, scene.place, {}},
                               {scene.framePaths.begin(), scene.framePaths.end()}});
    const StepperEncoder encoder(database_->path.toStdString(), encodingParameters, v);
    const StepperMatcher matcher(parameters, runs);
    job_.setStepText([this, encodeSteps, runs](int done, int, const QString& name) {
        const QString text = done < encodeSteps ? tr("encoding %1").arg(name)
                                                : tr("matching %1 (run %2 of %3)")
                                                      .arg(name)
                                                      .arg((done - encodeSteps) % runs + 1)
                                                      .arg(runs);
        return tr("%1 — %2").arg(manifestPath_, text);
    });
    job_.start<std::shared_ptr<JobResult>>(
        tr("%1 — %2").arg(manifestPath_, what),
        [=](const JobStep& step) -> std::shared_ptr<JobResult> {
            auto result = std::make_shared<JobResult>();
            result->matchingKey = mKey;
            std::shared_ptr<const StepperEncodings> encodings = cached;
            if (!encodings) {
                try {
                    encodings = encoder.run(sources, manifest, step, 0, total);
                } catch (const std::exception& e) {  // a reference's frames: every test fails
                    auto failed = std::make_shared<StepperEncodings>();
                    failed->key = key;
                    for (std::size_t i = 0; i < manifest.tests.size(); ++i) {
                        failed->tests.emplace_back(std::nullopt);
                        failed->errors.emplace_back(e.what());
                    }
                    encodings = failed;
                }
                if (!encodings)
                    return nullptr;  // cancelled
                result->encoded = true;
            }
            result->encodings = encodings;
            auto tests = matcher.run(
                *encodings,
                encodings->references.empty() ? database->references() : encodings->references,
                manifest, step, encodeSteps, total);
            if (!tests)
                return nullptr;  // cancelled
            result->tests = std::move(*tests);
            return result;
        },
        [this](std::shared_ptr<JobResult> result) { done(std::move(result)); });
}

void StepperView::cancel() {
    if (!busy_)
        return;
    job_.drop();  // a result still on its way is dropped
    busy_ = false;
    cancel_->hide();
    // the previous rows are current again unless the references changed since
    setStale(computedMatchingKey_.empty() || computedMatchingKey_ != matchingKey());
    title_->setText(tr("%1 — cancelled").arg(manifestPath_));
    emit finished(tr("Test set cancelled"));
}

void StepperView::done(std::shared_ptr<JobResult> result) {
    busy_ = false;
    cancel_->hide();
    if (!result)
        return;  // cancelled
    encodings_[result->encodings->key] = result->encodings;
    (result->encoded ? encodingJobs_ : matchingJobs_) += 1;
    computedMatchingKey_ = result->matchingKey;
    tests_ = result->tests;
    for (const auto& t : tests_)
        if (!t.error.empty())
            emit warned(tr("test %1: %2")
                            .arg(QString::fromStdString(t.id), QString::fromStdString(t.error)));
    setStale(false);
    if (current_ < 0 || current_ >= int(tests_.size()))
        current_ = tests_.empty() ? -1 : 0;
    {
        const QSignalBlocker block(shownRun_);
        shownRun_->setRange(1, iterations_->value());
    }
    if (computedMatchingKey_ != matchingKey()) {  // the controls changed meanwhile
        startJob();
        return;
    }
    decideAll();
    emit finished(tr("Decided %1 tests × %2 runs: P_overall %3")
                      .arg(tests_.size())
                      .arg(summary_.runs)
                      .arg(percent(summary_.pOverall)));
}

}  // namespace srs::studio
