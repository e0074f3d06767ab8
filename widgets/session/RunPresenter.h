#pragma once
// Shows the run in the window's views, all at the moment the RunTimeline says (live, or a
// replayed step): the robot, cones and trail in the maze view, the Q-table model, the "This
// step" text, the charts (refreshed at a bounded rate, with a cursor at a replayed step), the
// status line, the run indicator and the status bar's messages.

#include "widgets/charts/HistoryCharts.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/scene/PlaceMapItem.h"

#include <QElapsedTimer>

#include <QObject>
#include <QPointer>
#include <QTimer>
#include <functional>

class QLabel;
class QTextBrowser;

namespace qnav {

class MazeScene;
class Simulation;
class ActionValueTableModel;
class RunTimeline;
class SimulationController;

class RunPresenter : public QObject {
    Q_OBJECT
  public:
    struct Parts {
        SimulationController* controller = nullptr;
        /// The moment to show; made before the presenter, so that it hears of a reset first.
        RunTimeline* timeline = nullptr;
        MazeScene* scene = nullptr;
        ActionValueTableModel* actionValueModel = nullptr;
        QTextBrowser* decisionText = nullptr;
        HistoryCharts* charts = nullptr;
        QLabel* status = nullptr;
        /// "Running" / "Paused" / "Replaying", always in view (the status bar's left end).
        QLabel* runIndicator = nullptr;
        /// The last thing an action said ("Saved ...", "Cannot run: ..."), for kMessageMs.
        QLabel* message = nullptr;
        /// Which charts are on screen (bits of HistoryCharts::figureBit); only those refresh.
        std::function<unsigned()> visibleFigures;
    };
    static constexpr int kChartRefreshMs = 250;
    static constexpr int kMessageMs = 10000;

    RunPresenter(const Parts& parts, QObject* parent = nullptr);
    ~RunPresenter() override;

    /// The message shown now, empty when none.
    QString messageText() const;
    const HistorySeries& series() const { return series_; }
    void setShowTrail(bool on);
    /// The map of places over the maze (View menu): off, or coloured by state or by the greedy
    /// value, at the robot's heading of the moment shown or at a fixed one.
    struct PlaceMapSettings {
        bool on = false;
        PlaceMapItem::Colouring colouring = PlaceMapItem::Colouring::States;
        bool robotHeading = true;
        double headingDeg = 90.0;  ///< when not the robot's
        bool operator==(const PlaceMapSettings&) const = default;
    };
    void setPlaceMap(const PlaceMapSettings& settings);
    const PlaceMapSettings& placeMapSettings() const { return placeMap_; }
    /// Grid spacing of the map of places.
    static constexpr double kPlaceMapCellM = 0.1;
    /// The map is made again at most this often while the run goes on (it costs a scan a place).
    static constexpr int kPlaceMapRefreshMs = 300;
    /// Redraws everything now (charts included), e.g. before a screenshot.
    void refreshAll();
    /// Refreshes the charts now (e.g. when another chart tab comes into view).
    void refreshChartsNow() { refreshCharts(true); }

    /// The step charts show only steps [firstStep, lastStep], at full resolution for that range
    /// (a zoom); showWholeRun() goes back. A reset of the run shows the whole run again.
    void showStepRange(double firstStep, double lastStep);
    void showWholeRun();

  public slots:
    /// Shows `text` where the user looks (the status bar's message), for kMessageMs.
    void showMessage(const QString& text);

  signals:
    /// The step charts now show steps [firstStep, lastStep] (1-based), or the whole run.
    void stepWindowChanged(bool zoomed, qulonglong firstStep, qulonglong lastStep);
    /// The charts were brought up to the run (at most every kChartRefreshMs while it runs, at
    /// once when it stops): other whole-run summaries refresh with them, to show the same moment.
    void chartsRefreshed();

  private slots:
    void onFrame();
    void onStepped();
    void onReset();
    /// Draws the moment the timeline shows now.
    void showMoment();

  private:
    bool replaying() const;
    int shownStep() const;
    void updateRobot();
    void updateTrail();
    void updateTables();
    void updateStatus();
    void refreshCharts(bool force);
    void updateRunIndicator();
    /// The map of places for the moment shown, with `replayedValues` (the values after a
    /// replayed step; null live or for a network); while the run goes on at most every
    /// kPlaceMapRefreshMs.
    void updatePlaceMap(const QTable* replayedValues);
    /// "This step" for the replayed step, re-created whole from the run's journal.
    void showReplayedDecision();
    /// "This step" for the live run: its last decision, or "no decision yet" after a reset.
    void showLiveDecision();

    Parts parts_;
    HistorySeries series_;
    QElapsedTimer chartClock_;
    QTimer* chartTimer_ = nullptr;  ///< refreshes the charts as an event of its own
    QTimer* messageTimer_ = nullptr;
    std::size_t trailEpisode_ = static_cast<std::size_t>(-1);
    std::size_t trailSteps_ = 0;
    bool showTrail_ = true;
    PlaceMapSettings placeMap_;
    QElapsedTimer placeMapClock_;
};

}  // namespace qnav
