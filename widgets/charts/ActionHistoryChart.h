#pragma once
// The paper's Fig. 9: the action switching history, the action code over steps as a step plot
// (y = 0 L, 1 R, 2 F, 3 Back).

#include "widgets/charts/HistoryChart.h"

#include <cstdint>
#include <vector>

namespace qnav {

class ActionHistoryChart : public HistoryChart {
    Q_OBJECT
  public:
    explicit ActionHistoryChart(QObject* parent = nullptr);

    /// The chart's title.
    static QString figureTitle();

    void update(const HistorySeries& series, const ValueRows& rows) override;
    int fullRedrawCount() const override;

  private:
    PlotLineLayer* layer_ = nullptr;    ///< owned by the chart
    std::vector<std::uint64_t> drawn_;  ///< the source revision the line last drew
};

}  // namespace qnav
