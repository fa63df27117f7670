#pragma once
// A decision at a glance: Π_s as a sortable table (candidate highlighted, Δ_s
// marked), Ξ_s, t_rank, D_t, the D_min used, ACCEPT/REJECT and the explanation;
// "Export tables…" writes pi.csv, delta.csv, xi.csv and decision.json.
#include <QString>
#include <QWidget>

#include "srs/decision/decision_trace.hpp"

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTableView;
class QSortFilterProxyModel;

namespace srs::widgets {

class MatchStatisticsModel;

class DecisionPanel : public QWidget {
    Q_OBJECT
  public:
    explicit DecisionPanel(QWidget* parent = nullptr);
    /// Shows `trace`; `parametersJson` (the Parameters of the run) is recorded
    /// in decision.json by exportTables (only the decision parameters when empty).
    void setTrace(const DecisionTrace& trace, const QString& parametersJson = {});
    /// Writes pi.csv, delta.csv, xi.csv and decision.json of the shown trace
    /// into `directory` (srs::writeDecisionTables). False with lastError()
    /// naming the file when there is no trace or a file cannot be written.
    bool exportTables(const QString& directory);
    /// Asks for a directory and exports there (a message names a failure).
    void exportTablesInteractively();

    [[nodiscard]] bool hasTrace() const { return hasTrace_; }
    [[nodiscard]] const DecisionTrace& trace() const { return trace_; }
    [[nodiscard]] QString lastError() const { return error_; }
    [[nodiscard]] QPushButton* exportButton() const { return export_; }

    [[nodiscard]] QTableView* table() const { return table_; }
    [[nodiscard]] MatchStatisticsModel* model() const { return model_; }
    [[nodiscard]] QLabel* decisionLabel() const { return decision_; }
    [[nodiscard]] QLabel* thresholdLabel() const { return thresholds_; }
    [[nodiscard]] QPlainTextEdit* explanationView() const { return explanation_; }

    /// "ACCEPT" / "REJECT" in the current language (the banner, the stepper's table).
    static QString decisionText(bool accepted);
    static QColor acceptColour() { return {30, 140, 60}; }
    static QColor rejectColour() { return {190, 40, 40}; }

  private:
    /// Re-sets the static texts and the shown trace's texts in the current
    /// language (QEvent::LanguageChange); the explanation is the core's (English).
    void retranslate();
    void changeEvent(QEvent* event) override;
    void showTraceTexts();

    MatchStatisticsModel* model_;
    QSortFilterProxyModel* proxy_;
    QTableView* table_;
    QLabel* decision_;
    QLabel* thresholds_;
    QPlainTextEdit* explanation_;
    QPushButton* export_;
    QLabel* heading_;
    DecisionTrace trace_;
    QString parametersJson_;
    bool hasTrace_ = false;
    QString error_;
};

}  // namespace srs::widgets
