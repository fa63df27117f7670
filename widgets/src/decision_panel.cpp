#include "srs/widgets/decision_panel.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "srs/decision/decision_tables.hpp"
#include "srs/error.hpp"
#include "srs/widgets/file_dialogs.hpp"
#include "srs/widgets/match_statistics_model.hpp"

namespace srs::widgets {

namespace {
QString number(double x, int decimals) {
    return std::isnan(x) ? DecisionPanel::tr("n/a") : QString::number(x, 'f', decimals);
}
}  // namespace

DecisionPanel::DecisionPanel(QWidget* parent)
    : QWidget(parent),
      model_(new MatchStatisticsModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      table_(new QTableView(this)),
      decision_(new QLabel(this)),
      thresholds_(new QLabel(this)),
      explanation_(new QPlainTextEdit(this)),
      export_(new QPushButton(this)),
      heading_(new QLabel(this)) {
    export_->setObjectName(QStringLiteral("exportTables"));
    export_->setEnabled(false);
    connect(export_, &QPushButton::clicked, this, &DecisionPanel::exportTablesInteractively);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(MatchStatisticsModel::SortRole);
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setObjectName(QStringLiteral("piTable"));
    decision_->setObjectName(QStringLiteral("decisionLabel"));
    decision_->setAlignment(Qt::AlignCenter);
    QFont big = decision_->font();
    big.setPointSize(big.pointSize() + 6);
    big.setBold(true);
    decision_->setFont(big);
    decision_->setAutoFillBackground(true);
    decision_->setMinimumHeight(40);
    thresholds_->setObjectName(QStringLiteral("thresholdLabel"));
    thresholds_->setTextFormat(Qt::RichText);
    thresholds_->setWordWrap(true);
    explanation_->setObjectName(QStringLiteral("explanation"));
    explanation_->setReadOnly(true);

    auto* top = new QWidget(this);
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    auto* heading = new QHBoxLayout;
    heading->addWidget(heading_, 1);
    heading->addWidget(export_);
    topLayout->addLayout(heading);
    topLayout->addWidget(table_, 1);
    topLayout->addWidget(thresholds_);
    topLayout->addWidget(decision_);
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(top);
    splitter->addWidget(explanation_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);
    retranslate();
}

QString DecisionPanel::decisionText(bool accepted) {
    return accepted ? tr("ACCEPT") : tr("REJECT");
}

void DecisionPanel::retranslate() {
    export_->setText(tr("Export tables…"));
    export_->setToolTip(
        tr("Write Π_s, Δ_s and Ξ_s as pi.csv, delta.csv, xi.csv and all of "
           "them with the decision and the parameters as decision.json"));
    heading_->setText(tr("Match statistic matrix Π_s (candidate in yellow, Δ_s in blue)"));
    if (hasTrace_)
        showTraceTexts();
}

void DecisionPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();  // the model hears the event itself (it is a child)
    QWidget::changeEvent(event);
}

void DecisionPanel::setTrace(const DecisionTrace& trace, const QString& parametersJson) {
    trace_ = trace;
    parametersJson_ = parametersJson;
    hasTrace_ = true;
    export_->setEnabled(true);
    model_->setTrace(trace);
    table_->sortByColumn(MatchStatisticsModel::Gc, Qt::DescendingOrder);
    showTraceTexts();
}

void DecisionPanel::showTraceTexts() {
    const DecisionTrace& trace = trace_;
    const auto& xi = trace.xi;
    QString xiText = QStringLiteral("[%1").arg(number(xi.nPercent, 1));
    for (double v : xi.rho)
        xiText += QLatin1Char(' ') + number(v, 2);
    for (double v : xi.tau)
        xiText += QLatin1Char(' ') + number(v, 2);
    xiText += QLatin1Char(']');
    thresholds_->setText(
        tr("<b>Ξ_s</b> = %1 &nbsp; <b>t_rank</b> = %2 &nbsp; <b>D_t</b> = %3 "
           "&nbsp; <b>D_min</b> = %4 &nbsp; <b>G_cand</b> = %5%6")
            .arg(xiText, number(trace.tRank(), 3), number(trace.dT, 3), number(trace.dMinUsed, 3),
                 number(trace.gCand, 3),
                 trace.ambiguous ? tr(" &nbsp; (ambiguous: Δ_s empty)") : QString()));
    const bool accepted = trace.accepted();
    QString text = decisionText(accepted);
    if (const auto* m = trace.match())
        text += QStringLiteral("  —  ") + QString::fromStdString(m->referenceId);
    decision_->setText(text);
    QPalette palette = decision_->palette();
    palette.setColor(QPalette::Window, accepted ? acceptColour() : rejectColour());
    palette.setColor(QPalette::WindowText, Qt::white);
    decision_->setPalette(palette);
    explanation_->setPlainText(QString::fromStdString(trace.explanation()));
}

bool DecisionPanel::exportTables(const QString& directory) {
    error_.clear();
    if (!hasTrace_) {
        error_ = tr("No decision to export");
        return false;
    }
    try {
        (void)writeDecisionTables(trace_, directory.toStdString(), parametersJson_.toStdString());
    } catch (const std::exception& e) {
        error_ = QString::fromStdString(e.what());
        return false;
    }
    return true;
}

void DecisionPanel::exportTablesInteractively() {
    const QString directory = existingDirectory(this, tr("Export Π_s, Δ_s and Ξ_s into"));
    if (directory.isEmpty())
        return;
    if (!exportTables(directory))
        QMessageBox::warning(this, tr("Export tables"), error_);
}

}  // namespace srs::widgets
