#include "widgets/panels/RewardTableModel.h"

#include "widgets/panels/ActionValueTableModel.h"

#include <QBrush>
#include <QFont>
#include <QLocale>

#include <cmath>

namespace qnav {

RewardTableModel::RewardTableModel(Kind kind, QObject* parent)
    : QAbstractTableModel(parent), kind_(kind) {}

void RewardTableModel::setTables(const RewardTables& tables) {
    tables_ = tables;
    emit dataChanged(index(0, 0), index(kRankStateCount - 1, kLearnedActionCount - 1));
}

int RewardTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kRankStateCount;
}
int RewardTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kLearnedActionCount;
}

QVariant RewardTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const double v =
        table()[static_cast<std::size_t>(index.row())][static_cast<std::size_t>(index.column())];
    const double paper =
        (kind_ == Kind::Health
             ? RewardTables::paper().health
             : RewardTables::paper().subHealth)[static_cast<std::size_t>(index.row())]
                                               [static_cast<std::size_t>(index.column())];
    switch (role) {
        case Qt::DisplayRole:
            return QLocale().toString(v, 'g', 6);  // "-0,5" in German
        case Qt::EditRole:
            return v;
        case Qt::BackgroundRole:
            return QBrush(ActionValueTableModel::heatColor(v, 5.0));
        case Qt::TextAlignmentRole:
            return int(Qt::AlignCenter);
        case Qt::ToolTipRole:
            return v == paper ? tr("The paper's value") : tr("Edited (the paper: %L1)").arg(paper);
        case Qt::FontRole: {
            QFont font;
            font.setItalic(v != paper);
            return font;
        }
        default:
            return {};
    }
}

bool RewardTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole)
        return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v) || std::abs(v) > 1e6)
        return false;
    double& cell =
        table()[static_cast<std::size_t>(index.row())][static_cast<std::size_t>(index.column())];
    if (cell == v)
        return true;
    cell = v;
    emit dataChanged(index, index);
    emit rewardsEdited(tables_);
    return true;
}

Qt::ItemFlags RewardTableModel::flags(const QModelIndex& index) const {
    return QAbstractTableModel::flags(index) | Qt::ItemIsEditable;
}

QVariant RewardTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Horizontal)
        return QString("LRF")[section];
    return QString::fromStdString(
        stateVectorText(std::string(kRankStateLabels[static_cast<std::size_t>(section)])));
}

}  // namespace qnav
