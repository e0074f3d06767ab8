#pragma once
// The temperature tau (left axis) and the reward (right axis) over steps.

#include "widgets/charts/HistoryChart.h"

#include <cstdint>
#include <vector>

namespace qnav {

class TauRewardChart : public HistoryChart {
    Q_OBJECT
  public:
    explicit TauRewardChart(QObject* parent = nullptr);

    /// The chart's title.
    static QString figureTitle();

    void update(const HistorySeries& series, const ValueRows& rows) override;
    /// Of both lines.
    int fullRedrawCount() const override;

  private:
    // Owned by the chart.
    PlotLineLayer* rewardLayer_ = nullptr;
    PlotLineLayer* tauLayer_ = nullptr;
    std::vector<std::uint64_t> tauDrawn_, rewardDrawn_;  ///< source revisions the lines drew
};

}  // namespace qnav
