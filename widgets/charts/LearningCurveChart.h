#pragma once
// The learning curve: steps per episode, each episode marked as escaped or stopped at the step
// limit.

#include "widgets/charts/HistoryChart.h"

class QLineSeries;
class QScatterSeries;

namespace qnav {

class LearningCurveChart : public HistoryChart {
    Q_OBJECT
  public:
    explicit LearningCurveChart(QObject* parent = nullptr);

    /// The chart's title.
    static QString figureTitle();

    /// Redraws every episode (a run has few enough that a QLineSeries holds them).
    void update(const HistorySeries& series, const ValueRows& rows) override;
    double cursorX(double stepNumber, int episode) const override;

  private:
    // Owned by the chart.
    QLineSeries* curve_ = nullptr;
    QScatterSeries* escaped_ = nullptr;
    QScatterSeries* failed_ = nullptr;
};

}  // namespace qnav
