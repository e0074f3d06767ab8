#pragma once
// The paper's figures as live charts, one object per figure (see HistoryChart): all 18 Q-values
// (Fig. 10, AllActionValuesChart), the Q-values of chosen states (Fig. 11, ChosenStatesChart),
// the action switching history (Fig. 9, ActionHistoryChart), the learning curve and tau with the
// reward. This is the set the window shows, refreshed together from one HistorySeries.

#include <QObject>
#include <QString>

#include <array>
#include <optional>
#include <utility>

class QChart;

namespace qnav {

class ActionHistoryChart;
class AllActionValuesChart;
class ChosenStatesChart;
class HistoryChart;
class HistorySeries;
class LearningCurveChart;
class ValueRows;
class TauRewardChart;

class HistoryCharts : public QObject {
    Q_OBJECT
  public:
    /// The figures, in the order of the window's chart tabs.
    enum class Figure { AllQValues, StateQValues, Actions, LearningCurve, TauReward };
    static constexpr int kFigureCount = 5;

    /// The five charts, owned by this object (their QCharts by the views that show them).
    explicit HistoryCharts(QObject* parent = nullptr);

    /// The chart object of `figure` (owned by this object), and its QChart (see
    /// HistoryChart::chart()).
    HistoryChart* figure(Figure figure) const;
    QChart* chart(Figure figure) const;
    /// The two figures with more to them than update(): Fig. 10's lines, Fig. 11's states.
    AllActionValuesChart* allActionValuesChart() const { return allActionValues_; }
    ChosenStatesChart* chosenStatesChart() const { return chosenStates_; }

    /// The chart's title, e.g. "All Q-values over steps (paper Fig. 10)".
    static QString figureTitle(Figure figure);
    /// A file-friendly name: "fig10_q_history" ...
    static QString figureFileName(Figure figure);

    /// A set of figures as bits: figureBit(f) for each.
    static constexpr unsigned kAllFigures = (1u << kFigureCount) - 1;
    static constexpr unsigned figureBit(Figure f) { return 1u << static_cast<unsigned>(f); }
    /// Re-reads the series into the charts selected by `figures` (bits of figureBit): at most
    /// two points per bucket per series, only for the series that changed. Hidden charts need
    /// not be updated; the Q-value figures' lines follow the state count all the same, so that
    /// their toggles and state pickers stay current.
    /// The replayed step's cursor line on every chart (step number 1-based, its episode), or
    /// none when live.
    void setCursor(std::optional<std::pair<double, int>> stepAndEpisode);
    void update(const HistorySeries& series, const ValueRows& rows, unsigned figures = kAllFigures);
    /// Larger fonts and lines for presentation mode (see HistoryChart::setPresentationScale).
    void setPresentationScale(double scale);
    /// How often the figure's lines were redrawn from scratch on screen (benchmark, tests).
    int fullRedrawCount(Figure figure) const;

  private:
    AllActionValuesChart* allActionValues_;
    ChosenStatesChart* chosenStates_;
    /// Every figure in Figure's order, children of this object.
    std::array<HistoryChart*, kFigureCount> figures_{};
};

}  // namespace qnav
