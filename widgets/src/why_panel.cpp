#include "srs/widgets/why_panel.hpp"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "srs/decision/scene_decision.hpp"

namespace srs::widgets {

namespace {

QString stageText(FindingStage s) {
    switch (s) {
        case FindingStage::TestEncoding:
            return WhyPanel::tr("test encoding");
        case FindingStage::ReferenceEncoding:
            return WhyPanel::tr("reference encoding");
        case FindingStage::Matching:
            return WhyPanel::tr("matching");
        case FindingStage::Decision:
            return WhyPanel::tr("decision");
    }
    return {};
}

QString severityText(FindingSeverity s) {
    switch (s) {
        case FindingSeverity::Info:
            return WhyPanel::tr("info");
        case FindingSeverity::Warning:
            return WhyPanel::tr("warning");
        case FindingSeverity::Cause:
            return WhyPanel::tr("cause");
    }
    return {};
}

QString value(double x) {
    return std::isfinite(x) ? QString::number(x, 'g', 6) : QStringLiteral("—");
}

QTableWidgetItem* item(const QString& text) {
    auto* i = new QTableWidgetItem(text);
    i->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return i;
}

}  // namespace

WhyPanel::WhyPanel(QWidget* parent)
    : QWidget(parent),
      cause_(new QLabel(this)),
      findingsHeading_(new QLabel(this)),
      counterfactualsHeading_(new QLabel(this)),
      findings_(new QTableWidget(0, 3, this)),
      counterfactuals_(new QTableWidget(0, 4, this)) {
    setObjectName(QStringLiteral("whyPanel"));
    cause_->setObjectName(QStringLiteral("whyCause"));
    cause_->setWordWrap(true);
    cause_->setTextFormat(Qt::RichText);
    findings_->setObjectName(QStringLiteral("whyFindings"));
    counterfactuals_->setObjectName(QStringLiteral("whyCounterfactuals"));
    for (auto* t : {findings_, counterfactuals_}) {
        t->setSelectionBehavior(QAbstractItemView::SelectRows);
        t->setSelectionMode(QAbstractItemView::SingleSelection);
        t->setEditTriggers(QAbstractItemView::NoEditTriggers);
        t->verticalHeader()->hide();
        t->setWordWrap(true);
    }
    findings_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    findings_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    findings_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
    findings_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    counterfactuals_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    counterfactuals_->horizontalHeader()->setStretchLastSection(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(cause_);
    layout->addWidget(findingsHeading_);
    layout->addWidget(findings_, 3);
    layout->addWidget(counterfactualsHeading_);
    layout->addWidget(counterfactuals_, 1);
    // a click only: where the style activates on a single click, cellActivated would come
    // with it and show the evidence twice (for a test-encoding finding, encode twice)
    connect(findings_, &QTableWidget::cellClicked, this,
            [this](int row, int) { emit findingActivated(row); });
    retranslate();
}

void WhyPanel::retranslate() {
    findings_->setHorizontalHeaderLabels({tr("Severity"), tr("Stage"), tr("Finding")});
    counterfactuals_->setHorizontalHeaderLabels(
        {tr("Parameter"), tr("Now"), tr("Flips at"), tr("Then")});
    findingsHeading_->setText(tr("<b>Findings</b> (click one to see its evidence)"));
    counterfactualsHeading_->setText(
        tr("<b>What would flip it</b> (the same Π_s re-decided; no re-encoding)"));
    fill();
}

void WhyPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void WhyPanel::setExplanation(const Explanation& explanation) {
    explanation_ = explanation;
    fill();
}

void WhyPanel::clear() {
    explanation_ = {};
    fill();
}

void WhyPanel::fill() {
    const auto& f = explanation_.findings;
    findings_->setRowCount(int(f.size()));
    for (int r = 0; r < int(f.size()); ++r) {
        const Finding& x = f[std::size_t(r)];
        QTableWidgetItem* cells[3] = {item(severityText(x.severity)), item(stageText(x.stage)),
                                      item(QString::fromStdString(x.message))};  // English
        cells[0]->setData(Qt::UserRole, QString::fromStdString(x.code));
        QString tip = QString::fromStdString(x.code);
        for (const auto& [key, number] : x.data)
            tip += QStringLiteral("\n%1 = %2").arg(QString::fromStdString(key), value(number));
        for (int column = 0; column < 3; ++column) {
            QTableWidgetItem* i = cells[column];
            i->setToolTip(tip);
            if (x.severity == FindingSeverity::Cause) {
                i->setBackground(causeColour());
                QFont bold = i->font();
                bold.setBold(true);
                i->setFont(bold);
            } else if (x.severity == FindingSeverity::Warning) {
                i->setBackground(warningColour());
            }
            findings_->setItem(r, column, i);
        }
    }
    const auto& c = explanation_.counterfactuals;
    counterfactuals_->setRowCount(int(c.size()));
    for (int r = 0; r < int(c.size()); ++r) {
        const Counterfactual& x = c[std::size_t(r)];
        counterfactuals_->setItem(r, 0, item(QString::fromStdString(x.parameter)));
        counterfactuals_->setItem(r, 1, item(value(x.current)));
        counterfactuals_->setItem(r, 2, item(x.flipAt ? value(*x.flipAt) : tr("none in range")));
        QString then;
        if (x.flipAt) {
            then = x.decisionAfter == SceneDecision::Accept ? tr("ACCEPT") : tr("REJECT");
            if (!x.matchAfter.empty())
                then += QStringLiteral(" ") + QString::fromStdString(x.matchAfter);
        }
        counterfactuals_->setItem(r, 3, item(then));
    }
    if (const Finding* cause = explanation_.cause())
        cause_->setText(
            tr("<b>Cause:</b> %1").arg(QString::fromStdString(cause->message).toHtmlEscaped()));
    else if (f.empty())
        cause_->setText(tr("No decision shown yet."));
    else
        cause_->setText(
            tr("<b>No single cause:</b> the findings below say what the decision "
               "rests on."));
    if (!explanation_.parametersProfile.empty())
        cause_->setText(
            cause_->text() + QStringLiteral("<br>") +
            tr("<b>Parameters:</b> %1")
                .arg(QString::fromStdString(explanation_.parametersProfile).toHtmlEscaped()));
}

}  // namespace srs::widgets
