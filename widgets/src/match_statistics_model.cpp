#include "srs/widgets/match_statistics_model.hpp"

#include <QEvent>
#include <QFont>
#include <algorithm>
#include <cmath>

namespace srs::widgets {

MatchStatisticsModel::MatchStatisticsModel(QObject* parent) : QAbstractTableModel(parent) {}

void MatchStatisticsModel::retranslate() {
    if (columnCount() > 0)
        emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
    if (rowCount() > 0 && columnCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

bool MatchStatisticsModel::event(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    return QAbstractTableModel::event(event);
}

void MatchStatisticsModel::setTrace(const DecisionTrace& trace) {
    beginResetModel();
    trace_ = trace;
    endResetModel();
}

int MatchStatisticsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(trace_.pi.size());
}

int MatchStatisticsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

bool MatchStatisticsModel::inDelta(int row) const {
    return std::find(trace_.delta.begin(), trace_.delta.end(), static_cast<std::size_t>(row)) !=
           trace_.delta.end();
}

QVariant MatchStatisticsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const auto& r = trace_.pi[static_cast<std::size_t>(index.row())];
    const bool isCandidate =
        trace_.candidate && *trace_.candidate == static_cast<std::size_t>(index.row());
    auto number = [&](int column) -> double {
        switch (column) {
            case NPercent:
                return r.nPercent;
            case RhoX:
            case RhoY:
            case RhoZ:
                return r.rho[static_cast<std::size_t>(column - RhoX)];
            case TauX:
            case TauY:
            case TauZ:
                return r.tau[static_cast<std::size_t>(column - TauX)];
            case Gc:
                return r.gc;
            default:
                return std::nan("");
        }
    };
    const int column = index.column();
    const bool dimensionColumn = (column >= RhoX && column <= TauZ);
    const bool unavailable =
        dimensionColumn && !r.available[static_cast<std::size_t>((column - RhoX) % 3)];
    switch (role) {
        case Qt::DisplayRole:
            if (column == Id)
                return QString::fromStdString(r.referenceId);
            if (column == InDelta)
                return inDelta(index.row()) ? tr("Δ_s") : QString();
            if (unavailable)
                return tr("n/a");
            return QString::number(number(column), 'f',
                                   column == NPercent ? 1
                                   : column == Gc     ? 3
                                                      : 2);
        case SortRole:
            if (column == Id)
                return QString::fromStdString(r.referenceId);
            if (column == InDelta)
                return inDelta(index.row()) ? 1 : 0;
            return unavailable ? -2.0 : number(column);
        case Qt::BackgroundRole:
            if (isCandidate)
                return candidateColour();
            if (inDelta(index.row()))
                return deltaColour();
            return {};
        case Qt::FontRole:
            if (isCandidate) {
                QFont f;
                f.setBold(true);
                return f;
            }
            return {};
        case Qt::TextAlignmentRole:
            return column == Id ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                : QVariant(Qt::AlignRight | Qt::AlignVCenter);
        case Qt::ToolTipRole:
            if (isCandidate)
                return tr("Candidate match G_cand (eq 6.9)");
            if (inDelta(index.row()))
                return tr("Row of the decision matrix Δ_s");
            return {};
        default:
            return {};
    }
}

QVariant MatchStatisticsModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
        case Id:
            return tr("Reference");
        case NPercent:
            return tr("N%");
        case RhoX:
            return QStringLiteral("Sρx");
        case RhoY:
            return QStringLiteral("Sρy");
        case RhoZ:
            return QStringLiteral("Sρz");
        case TauX:
            return QStringLiteral("Kτx");
        case TauY:
            return QStringLiteral("Kτy");
        case TauZ:
            return QStringLiteral("Kτz");
        case Gc:
            return QStringLiteral("G_c");
        case InDelta:
            return tr("Δ_s");
        default:
            return {};
    }
}

}  // namespace srs::widgets
