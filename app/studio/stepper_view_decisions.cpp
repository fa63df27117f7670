// StepperView's decision controls (decision parameters, variant, d_ratio, iterations,
// the shown run), its table of tests and the navigation through them; the view's
// construction, manifest and background job are in stepper_view.cpp.
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <algorithm>
#include <cmath>

#include "srs/decision/scene_decision.hpp"
#include "srs/widgets/decision_panel.hpp"
#include "srs/widgets/why_panel.hpp"
#include "stepper_view.hpp"

namespace srs::studio {

namespace {
QString joined(const std::vector<std::string>& v) {
    QStringList out;
    for (const auto& s : v)
        out << QString::fromStdString(s);
    return out.isEmpty() ? QCoreApplication::translate("srs::studio::StepperView", "— (negative)")
                         : out.join(QStringLiteral(", "));
}
}  // namespace

DecisionParameters StepperView::decisionParameters() const {
    DecisionParameters p =
        database_ ? database_->databaseParameters().parameters.decision : DecisionParameters{};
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
    if (manifest_.tests.empty())
        return;
    if (matchingKey() != computedMatchingKey_) {
        startJob();  // d_ratio, N_iter or the channels changed: re-match (re-encode)
        return;
    }
    decideAll();
}

void StepperView::decideAll() {
    const DecisionParameters parameters = decisionParameters();
    const Variant v = variant();
    const int shown = shownRun();
    const std::size_t mask =
        (v.channels[0] ? 1U : 0U) | (v.channels[1] ? 2U : 0U) | (v.channels[2] ? 4U : 0U);
    for (auto& t : tests_) {
        t.runs = t.runsByChannels[mask];
        t.traces.clear();
        t.correctRuns = 0;
        for (const auto& pi : t.runs) {
            t.trace = decideScene(pi, parameters, v);
            t.pi = t.trace.pi;  // G_c over the variant's dimensions (eq 6.3)
            t.correctRuns += decisionIsCorrect(t) ? 1 : 0;
            t.traces.push_back(t.trace);
        }
        if (!t.runs.empty()) {
            const auto r = std::size_t(std::min(shown, int(t.runs.size()) - 1));
            t.trace = t.traces[r];
            t.pi = t.trace.pi;
        }
        t.correct = t.error.empty() && t.correctRuns == int(t.runs.size());
    }
    summary_ = summarise(tests_);
    updateSummary();
    refreshTable();
    showCurrent();
}

void StepperView::setDRatio(double dRatio) {
    dRatio_->setValue(dRatio);  // valueChanged → redecide
}

double StepperView::dRatio() const {
    return dRatio_->value();
}

void StepperView::setIterations(int iterations) {
    iterations_->setValue(iterations);
}

int StepperView::iterations() const {
    return iterations_->value();
}

void StepperView::setShownRun(int run) {
    shownRun_->setValue(run + 1);
}

int StepperView::shownRun() const {
    return shownRun_->value() - 1;
}

void StepperView::refreshTable() {
    const QSignalBlocker block(table_);
    table_->setRowCount(int(tests_.size()));
    for (int r = 0; r < int(tests_.size()); ++r) {
        const auto& t = tests_[r];
        const auto* match = t.trace.match();
        const QString decision = t.error.empty()
                                     ? srs::widgets::DecisionPanel::decisionText(t.trace.accepted())
                                     : tr("error");
        const QStringList cells{
            QString::fromStdString(t.id),
            joined(t.expect),
            decision,
            match ? QString::fromStdString(match->referenceId) : QString(),
            t.error.empty() ? QString::number(t.trace.gCand, 'f', 3) : QString(),
            t.error.empty() ? QString::number(t.trace.dT, 'f', 3) : QString(),
            t.runs.size() > 1 ? tr("%1 (%2/%3 runs)")
                                    .arg(t.correct ? tr("right") : tr("wrong"))
                                    .arg(t.correctRuns)
                                    .arg(t.runs.size())
                              : (t.correct ? tr("right") : tr("wrong"))};
        for (int c = 0; c < ColumnCount; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (!t.error.empty())
                item->setToolTip(QString::fromStdString(t.error));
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
    if (t.error.empty()) {
        panel_->setTrace(t.trace);
        why_->setExplanation(explanationOf(current_));
    } else {
        why_->clear();
    }
    const QSignalBlocker block(table_);
    table_->selectRow(current_);
    title_->setText(
        tr("%1 — test %2 of %3: <b>%4</b>%5")
            .arg(manifestPath_)
            .arg(current_ + 1)
            .arg(tests_.size())
            .arg(QString::fromStdString(t.id).toHtmlEscaped())
            .arg(t.error.empty()
                     ? QString()
                     : QStringLiteral(" — ") + QString::fromStdString(t.error).toHtmlEscaped()));
}

Explanation StepperView::explanationOf(int test) const {
    if (!database_ || test < 0 || test >= int(tests_.size()))
        return {};
    const auto it = encodings_.find(variant().encodingKey());
    if (it == encodings_.end() || std::size_t(test) >= it->second->tests.size() ||
        !it->second->tests[std::size_t(test)])
        return {};
    const StepperEncodings& encodings = *it->second;
    Parameters parameters = database_->databaseParameters().parameters;
    parameters.features.dRatio = dRatio_->value();
    parameters.decision = decisionParameters();
    try {
        return explainQuery(
            *encodings.tests[std::size_t(test)], nullptr,
            encodings.references.empty() ? database_->references() : encodings.references, nullptr,
            tests_[std::size_t(test)].trace, parameters);
    } catch (const std::exception&) {
        return {};  // a damaged reference: the matching already said so
    }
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
