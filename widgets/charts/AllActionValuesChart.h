#pragma once
// The paper's Fig. 10: every Q(s, a) over steps, 18 lines for the rank encoding. Each state has
// a hue, each action a shade of it; the GUI's legend is the ActionValueToggleGrid beside the
// chart, an exported figure shows the chart's own legend.

#include "widgets/charts/HistoryChart.h"

#include <QColor>

#include <cstdint>
#include <vector>

class QLineSeries;

namespace qnav {

class AllActionValuesChart : public HistoryChart {
    Q_OBJECT
  public:
    explicit AllActionValuesChart(QObject* parent = nullptr);

    /// The chart's title.
    static QString figureTitle();

    /// Builds the lines for the series' state count (the rows' before any step), named from
    /// `rows`, when it changed; update() calls it. Announced by linesRebuilt().
    void buildLines(const HistorySeries& series, const ValueRows& rows);
    void update(const HistorySeries& series, const ValueRows& rows) override;
    void setPresentationScale(double scale) override;
    int fullRedrawCount() const override;

    /// The series of Q(state, action), or null: its name, pen and visibility (the legend, the
    /// toggles); its points are drawn by layer(). Owned by the chart.
    QLineSeries* series(int state, int action) const;
    const PlotLineLayer* layer() const { return layer_; }
    /// The states the lines were built for (-1 before the first update).
    int stateCount() const { return builtStateCount_; }
    /// Shows the legend inside the chart (for exported figures) while it fits (12 states at
    /// most); the GUI uses its own grid of check boxes instead, since 18 entries do not fit
    /// beside a short chart.
    void setLegendVisible(bool on);

    /// The colour of the line Q(state, action): the state's hue, lighter for L, as is for R,
    /// darker for F. (Dashed pens would tell the actions apart too, but Qt's raster engine
    /// strokes a dashed 2000-point line some 50 times slower, which a live chart cannot afford.)
    static QColor lineColor(int state, int action, int stateCount);

  signals:
    /// The lines were rebuilt (a new state count, or new pens).
    void linesRebuilt();

  private:
    void rebuild(const ValueRows& rows, int stateCount);

    PlotLineLayer* layer_ = nullptr;  ///< owned by the chart
    std::vector<QLineSeries*> lines_;
    std::vector<std::uint64_t> drawn_;  ///< source revisions each line last drew
    int builtStateCount_ = -1;
    bool builtForStates_ = true;  ///< the lines were built for states (not features)
    bool legendVisible_ = false;
};

}  // namespace qnav
