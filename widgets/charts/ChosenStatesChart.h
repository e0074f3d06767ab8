#pragma once
// The paper's Fig. 11: the Q-values of chosen states over steps, [2 3 1] and [2 1 3] unless
// others are chosen: three lines per state, one colour per action, the second state darker.

#include "widgets/charts/HistoryChart.h"

#include <cstdint>
#include <vector>

class QLineSeries;

namespace qnav {

class ChosenStatesChart : public HistoryChart {
    Q_OBJECT
  public:
    explicit ChosenStatesChart(QObject* parent = nullptr);

    /// The chart's title.
    static QString figureTitle();

    /// Which states to show (row indices); the next update shows them.
    void setChosenStates(std::vector<int> states);
    /// The states shown, or to be shown by the next update; those beyond the state count drop
    /// out there.
    const std::vector<int>& chosenStates() const { return chosen_; }

    /// Drops the chosen states the series' state count (the rows' before any step) does not
    /// have, and builds the lines, named from `rows`, when the states or their count changed;
    /// update() calls it.
    void buildLines(const HistorySeries& series, const ValueRows& rows);
    void update(const HistorySeries& series, const ValueRows& rows) override;
    void setPresentationScale(double scale) override;
    int fullRedrawCount() const override;

  private:
    void rebuild(const ValueRows& rows);

    PlotLineLayer* layer_ = nullptr;  ///< owned by the chart
    std::vector<QLineSeries*> lines_;
    std::vector<std::uint64_t> drawn_;  ///< source revisions each line last drew
    std::vector<int> chosen_;
    std::vector<int> builtChosen_;
    int builtStateCount_ = -1;
};

}  // namespace qnav
