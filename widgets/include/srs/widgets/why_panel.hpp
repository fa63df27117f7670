#pragma once
// Why a decision came out as it did (issue 16), from the core's Explanation: the root
// cause on top, every finding of the test's encoding, the matching and the decision in
// order (causes highlighted, warnings marked), and the counterfactuals: for each
// decision parameter, the nearest value that flips the decision and what it becomes.
// Clicking a finding emits findingActivated, so that a view can show its evidence
// (the reference's correspondences in that channel, its Π_s row).
#include <QWidget>

#include "srs/scene/explanation.hpp"

class QLabel;
class QTableWidget;

namespace srs::widgets {

class WhyPanel : public QWidget {
    Q_OBJECT
  public:
    explicit WhyPanel(QWidget* parent = nullptr);

    void setExplanation(const Explanation& explanation);
    void clear();

    [[nodiscard]] const Explanation& explanation() const { return explanation_; }
    /// One row per finding, in the explanation's order; Qt::UserRole of column 0 holds
    /// the finding's code.
    [[nodiscard]] QTableWidget* findingsTable() const { return findings_; }
    /// One row per counterfactual: parameter, now, flips at, then.
    [[nodiscard]] QTableWidget* counterfactualsTable() const { return counterfactuals_; }
    [[nodiscard]] QLabel* causeLabel() const { return cause_; }

    /// The background of a cause's row.
    static QColor causeColour() { return {250, 215, 210}; }
    /// The background of a warning's row.
    static QColor warningColour() { return {252, 240, 200}; }

  signals:
    /// A finding was clicked: its index in explanation().findings.
    void findingActivated(int index);

  private:
    void retranslate();
    void changeEvent(QEvent* event) override;
    void fill();

    QLabel* cause_;
    QLabel* findingsHeading_;
    QLabel* counterfactualsHeading_;
    QTableWidget* findings_;
    QTableWidget* counterfactuals_;
    Explanation explanation_;
};

}  // namespace srs::widgets
