#pragma once
// Π_s (eq 6.8) of a DecisionTrace as a Qt table model: the candidate row is
// highlighted, the rows of Δ_s are marked, every column sorts numerically.
#include <QAbstractTableModel>
#include <QColor>

#include "srs/decision/decision_trace.hpp"

namespace srs::widgets {

class MatchStatisticsModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Id, NPercent, RhoX, RhoY, RhoZ, TauX, TauY, TauZ, Gc, InDelta, ColumnCount };
    static constexpr int SortRole = Qt::UserRole + 1;  ///< numbers for numeric sorting

    explicit MatchStatisticsModel(QObject* parent = nullptr);
    void setTrace(const DecisionTrace& trace);
    [[nodiscard]] const DecisionTrace& trace() const { return trace_; }

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

    /// The colour of the candidate row (yellow, as in thesis Fig 6.2) and of Δ_s rows.
    static QColor candidateColour() { return {255, 236, 110}; }
    static QColor deltaColour() { return {200, 225, 255}; }

    /// Headers and texts in the current language: emits headerDataChanged and
    /// dataChanged (also on QEvent::LanguageChange reaching the model).
    void retranslate();
    bool event(QEvent* event) override;

  private:
    [[nodiscard]] bool inDelta(int row) const;
    DecisionTrace trace_;
};

}  // namespace srs::widgets
