#include "widgets/panels/ActionValueTableModel.h"

#include "widgets/panels/TableViews.h"
#include "widgets/text/ValueText.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QLocale>
#include <QPixmap>

#include <algorithm>
#include <cmath>

namespace qnav {

ActionValueTableModel::ActionValueTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ActionValueTableModel::setSnapshot(const ActionValueSnapshot& snapshot) {
    const bool reshaped = snapshot.q.stateCount() != snapshot_.q.stateCount();
    const bool movedRow = reshaped || snapshot.currentState != snapshot_.currentState;
    if (reshaped)
        beginResetModel();
    snapshot_ = snapshot;
    scale_ = 1e-9;
    for (double v : snapshot_.q.values())
        scale_ = std::max(scale_, std::abs(v));
    if (reshaped)
        endResetModel();
    else
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    emit headerDataChanged(Qt::Vertical, 0, rowCount() - 1);
    if (movedRow && snapshot_.currentState >= 0)
        emit currentRowChanged(snapshot_.currentState);
}

int ActionValueTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : snapshot_.q.stateCount();
}

int ActionValueTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QColor ActionValueTableModel::heatColor(double value, double scale) {
    const double t = std::clamp(value / (scale > 0 ? scale : 1.0), -1.0, 1.0);
    // Diverging: red for punishment, white at zero, green for reward.
    const QColor zero(255, 255, 255), negative(230, 90, 80), positive(60, 170, 90);
    const QColor& end = t < 0 ? negative : positive;
    const double a = std::abs(t);
    return QColor::fromRgbF(static_cast<float>(zero.redF() + (end.redF() - zero.redF()) * a),
                            static_cast<float>(zero.greenF() + (end.greenF() - zero.greenF()) * a),
                            static_cast<float>(zero.blueF() + (end.blueF() - zero.blueF()) * a));
}

bool ActionValueTableModel::isGreedy(int row, int column) const {
    if (column < QLeft || column > QForward)
        return false;
    return isGreedyAction(snapshot_.q.row(row), static_cast<Action>(column));
}

QVariant ActionValueTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const int row = index.row(), column = index.column();
    const bool isQ = column <= QForward;
    const auto probability = [&] {
        // A model with no snapshot yet has rows but no probabilities (a view sizing itself).
        if (static_cast<std::size_t>(row) >= snapshot_.probabilities.size())
            return 0.0;
        return snapshot_
            .probabilities[static_cast<std::size_t>(row)][static_cast<std::size_t>(column - PLeft)];
    };
    switch (role) {
        case Qt::DisplayRole:
            if (isQ) {
                const double v = snapshot_.q.value(row, static_cast<Action>(column));
                return valueText(v) +
                       (isGreedy(row, column) ? QStringLiteral(" \u2605") : QString());
            }
            if (snapshot_.featureRows)
                return {};
            return QLocale().toString(probability(), 'f', 3);
        case Qt::BackgroundRole:
            if (isQ)
                return QBrush(
                    heatColor(snapshot_.q.value(row, static_cast<Action>(column)), scale_));
            if (row == snapshot_.currentState)
                return QBrush(QColor(255, 240, 170));
            return {};
        case Qt::FontRole: {
            QFont font;
            font.setBold((isQ && isGreedy(row, column)) || row == snapshot_.currentState);
            return font;
        }
        case Qt::TextAlignmentRole:
            return int(Qt::AlignRight | Qt::AlignVCenter);
        case Qt::ToolTipRole:
            if (isQ && snapshot_.featureRows)
                return tr("w(%1, %2) = %3")
                    .arg(snapshot_.stateLabels.value(row), QString("LRF")[column])
                    .arg(QLocale().toString(snapshot_.q.value(row, static_cast<Action>(column)),
                                            'g', 10));
            if (snapshot_.featureRows)
                return {};
            if (isQ)
                return tr("Q(%1, %2) = %3%4")
                    .arg(snapshot_.stateLabels.value(row), QString("LRF")[column])
                    .arg(QLocale().toString(snapshot_.q.value(row, static_cast<Action>(column)),
                                            'g', 10))
                    .arg(isGreedy(row, column) ? tr(" (greedy)") : QString());
            return tr("Probability of choosing %1 in state %2 at tau = %3")
                .arg(QString("LRF")[column - PLeft], snapshot_.stateLabels.value(row))
                .arg(QLocale().toString(snapshot_.tau, 'g', 4));
        default:
            return {};
    }
}

QVariant ActionValueTableModel::headerData(int section, Qt::Orientation orientation,
                                           int role) const {
    if (role == Qt::DisplayRole) {
        if (orientation == Qt::Horizontal) {
            static const char* names[] = {"Q L", "Q R", "Q F", "P(L)", "P(R)", "P(F)"};
            static const char* weightNames[] = {"w L", "w R", "w F", "", "", ""};
            return QString::fromLatin1((snapshot_.featureRows ? weightNames : names)[section]);
        }
        const QString label = snapshot_.stateLabels.value(section);
        return section == snapshot_.currentState ? QStringLiteral("\u25B6 ") + label : label;
    }
    if (role == Qt::DecorationRole && orientation == Qt::Vertical &&
        static_cast<std::size_t>(section) < snapshot_.rowSwatches.size()) {
        // A header shows an icon or a pixmap, not a colour: a small square of it.
        QPixmap swatch(12, 12);
        swatch.fill(snapshot_.rowSwatches[static_cast<std::size_t>(section)]);
        return swatch;
    }
    if (role == kHeaderHighlightRole && orientation == Qt::Vertical &&
        section == snapshot_.currentState)
        return QBrush(QColor(255, 220, 120));
    if (role == Qt::ToolTipRole && orientation == Qt::Vertical)
        return snapshot_.featureRows
                   ? tr("Feature %1: %2")
                         .arg(snapshot_.stateLabels.value(section), snapshot_.stateLegend)
                   : tr("State %1: %2")
                         .arg(snapshot_.stateLabels.value(section), snapshot_.stateLegend);
    return {};
}

}  // namespace qnav
