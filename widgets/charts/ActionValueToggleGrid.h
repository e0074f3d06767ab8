#pragma once
// The legend of Fig. 10 as a grid of check boxes, one row per state and one column per action,
// each in its line's colour: 18 entries fit beside a short chart, and a whole state or action can
// be shown alone with one click on its header.

#include <QWidget>

class QGridLayout;

namespace qnav {

class AllActionValuesChart;
class ValueRows;

class ActionValueToggleGrid : public QWidget {
    Q_OBJECT
  public:
    /// The toggles of `chart`'s lines (the chart must outlive the grid).
    explicit ActionValueToggleGrid(AllActionValuesChart* chart, QWidget* parent = nullptr);
    /// Rebuilds the grid for the chart's current lines, labelled by `rows`.
    void rebuild(const ValueRows& rows);

  private:
    AllActionValuesChart* chart_;
    QGridLayout* grid_;
};

}  // namespace qnav
