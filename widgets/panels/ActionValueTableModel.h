#pragma once
// The Q-table as a Qt table model: one row per state (the paper's vectors [1 2 3] ... [3 2 1]),
// columns Q(s,L), Q(s,R), Q(s,F) with heat-map colours and the greedy action in bold, then
// P(L|s), P(R|s), P(F|s) under the current policy and tau. The current state's row is marked.
// A plain value (ActionValueSnapshot) sits behind it, so the same data can feed a table or a chart.

#include "widgets/panels/ActionValueSnapshot.h"

#include <QAbstractTableModel>

namespace qnav {

class ActionValueTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { QLeft, QRight, QForward, PLeft, PRight, PForward, ColumnCount };
    explicit ActionValueTableModel(QObject* parent = nullptr);

    /// Shows `snapshot` (copied); a new state count resets the model.
    void setSnapshot(const ActionValueSnapshot& snapshot);
    const ActionValueSnapshot& snapshot() const { return snapshot_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// Heat-map colour of `value` when the table's largest magnitude is `scale`.
    static QColor heatColor(double value, double scale);
    /// Column of the greedy action of `row` (ties: every tied column is greedy).
    bool isGreedy(int row, int column) const;

  signals:
    /// The current state's row is another one (or the table has new rows): a view of a long
    /// table scrolls to it.
    void currentRowChanged(int row);

  private:
    ActionValueSnapshot snapshot_;
    double scale_ = 1.0;
};

}  // namespace qnav
