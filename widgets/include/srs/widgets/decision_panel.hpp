#pragma once
// A decision at a glance: Π_s as a sortable table (candidate highlighted, Δ_s
// marked), Ξ_s, t_rank, D_t, the D_min used, ACCEPT/REJECT and the explanation.
#include <QWidget>

#include "srs/decision/decision_trace.hpp"

class QLabel;
class QPlainTextEdit;
class QTableView;
class QSortFilterProxyModel;

namespace srs::widgets {

class MatchStatisticsModel;

class DecisionPanel : public QWidget {
    Q_OBJECT
public:
    explicit DecisionPanel(QWidget* parent = nullptr);
    void setTrace(const DecisionTrace& trace);

    [[nodiscard]] QTableView* table() const { return table_; }
    [[nodiscard]] MatchStatisticsModel* model() const { return model_; }
    [[nodiscard]] QLabel* decisionLabel() const { return decision_; }
    [[nodiscard]] QLabel* thresholdLabel() const { return thresholds_; }
    [[nodiscard]] QPlainTextEdit* explanationView() const { return explanation_; }

    static QColor acceptColour() { return {30, 140, 60}; }
    static QColor rejectColour() { return {190, 40, 40}; }

private:
    MatchStatisticsModel* model_;
    QSortFilterProxyModel* proxy_;
    QTableView* table_;
    QLabel* decision_;
    QLabel* thresholds_;
    QPlainTextEdit* explanation_;
};

}  // namespace srs::widgets
