#pragma once
// The loaded classroom scenario, kept beside the maze while it runs (the Scenario dock): its
// title, what it shows and what to watch for, the same scenario on the command line, a button to
// the chart its text points at (shown by itself when the scenario loads), and the figures its
// claims are about, measured on the run as it goes (as core/experiments/RunAnalysis.h counts them,
// but step by step as the run grows): episodes escaped, collisions, backward moves up to step 150
// and after, L-R alternations, turns. The figures refresh with the charts
// (RunPresenter::chartsRefreshed), at the same moment.

#include "core/config/Scenarios.h"
#include "widgets/charts/HistoryCharts.h"

#include <QWidget>

#include <cstdint>
#include <functional>
#include <optional>

class QLabel;
class QPushButton;

namespace qnav {

class History;

class ScenarioPanel : public QWidget {
    Q_OBJECT
  public:
    /// The run whose figures the panel shows, as it is now.
    using HistorySource = std::function<const History&()>;
    explicit ScenarioPanel(HistorySource history, QWidget* parent = nullptr);

    /// Shows `scenario` and asks for its chart (chartRequested).
    void setScenario(const Scenario& scenario);
    /// No scenario (another maze was opened by hand): says how to choose one.
    void clearScenario();
    bool hasScenario() const { return name_.has_value(); }
    /// The chart of HistoryCharts that `chart` names.
    static HistoryCharts::Figure figureOf(WatchedChart chart);

    /// The figures of the run now (also what refresh() shows), one "name: value" per line.
    QStringList runFigures() const;
    /// Brings the figures up to date now.
    void refresh();
    /// The same when the panel is on screen (the window calls it whenever the charts refresh,
    /// so that both show one moment).
    void refreshIfShown();

  protected:
    void showEvent(QShowEvent* event) override;

  signals:
    /// Show this chart (the scenario loaded, or its button was pressed).
    void chartRequested(HistoryCharts::Figure figure);

  private:
    /// The figures' counts, taken from the steps recorded since the last time (a long run's old
    /// steps are never read again: they may be out of memory, see History::
    /// keepHistoryResidentWithin), and from the episodes finished since.
    struct Counts {
        std::uint64_t generation = 0;
        std::size_t steps = 0;             ///< steps counted
        std::size_t finishedEpisodes = 0;  ///< episodes counted (all finished)
        int escaped = 0, finishedCollisions = 0;
        int backwardBefore = 0, backwardAfter = 0, turns = 0;
        std::size_t pairs = 0, alternations = 0;
        Action lastAction = Action::Forward;
        std::size_t lastEpisode = 0;
    };
    void countNewSteps() const;

    HistorySource history_;
    mutable Counts counts_;
    std::optional<std::string> name_;
    HistoryCharts::Figure figure_ = HistoryCharts::Figure::Actions;
    QLabel* title_ = nullptr;
    QLabel* description_ = nullptr;
    QLabel* commandLine_ = nullptr;
    QPushButton* chartButton_ = nullptr;
    QLabel* figures_ = nullptr;
};

}  // namespace qnav
