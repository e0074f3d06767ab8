#pragma once
// The chart tabs: one tab per figure of HistoryCharts, Fig. 10 with its ActionValueToggleGrid
// beside it, Fig. 11 with the two states it follows chosen above it. The charts over steps zoom
// into a dragged step range (StepRangeChartView); the learning curve, per episode, does not.

#include "widgets/charts/HistoryCharts.h"

#include <QTabWidget>

#include <array>
#include <functional>

class QChartView;

class QToolButton;

namespace qnav {

class ValueRows;

class ChartsPanel : public QTabWidget {
    Q_OBJECT
  public:
    /// The rows of the run's values as they are now (they change with the encoding and the
    /// learner): they label the Fig. 10 toggles and the Fig. 11 pickers.
    using RowsSource = std::function<ValueRows()>;

    /// The tabs of a new HistoryCharts (owned by the panel; each view owns its chart).
    explicit ChartsPanel(RowsSource rows, QWidget* parent = nullptr);

    HistoryCharts* charts() const { return charts_; }
    /// The view that shows `figure` (owned by the panel).
    QChartView* view(HistoryCharts::Figure figure) const;
    /// The figures on screen (bits of HistoryCharts::figureBit): the current tab's, none while
    /// the panel is hidden.
    unsigned visibleFigures() const;
    /// Says on the tab bar that the step charts show only steps [first, last] (a zoom), with a
    /// button back to the whole run; nothing when not zoomed.
    void showZoom(bool zoomed, qulonglong firstStep, qulonglong lastStep);
    QToolButton* zoomButton() const { return zoomButton_; }
    /// Brings the tab of `figure` to the front.
    void showFigure(HistoryCharts::Figure figure);
    /// The figure of the tab in front.
    HistoryCharts::Figure currentFigure() const;

  signals:
    /// Fig. 11's states were chosen above it (the charts show them from their next update).
    void chosenStatesChanged();
    /// The user dragged across steps [firstStep, lastStep] of a chart over steps.
    void stepRangeChosen(double firstStep, double lastStep);
    /// The user asked a chart over steps for the whole run again.
    void wholeRunRequested();

  private:
    /// Fig. 10 and its toggle grid.
    QWidget* allActionValuesPage(QChartView* view);
    /// Fig. 11 and its state pickers.
    QWidget* chosenStatesPage(QChartView* view);

    RowsSource rows_;
    HistoryCharts* charts_;
    std::array<QChartView*, HistoryCharts::kFigureCount> views_{};
    QToolButton* zoomButton_ = nullptr;
};

}  // namespace qnav
